#pragma once
// The line each bench prints per ratio, beside its own tables, for `make bench`'s one table
// (scripts/bench collects them into docs/benchmarks.md):
//   ratio<TAB>what<TAB>value<TAB>unit<TAB>baseline<TAB>target
// `value` is the measured quantity against `baseline`, timed in the same run (medians);
// `target` is the goal it is held to (issue 29), or empty.

#include <cstdio>
#include <string>

namespace sinew::bench {

inline void print_ratio(const std::string& what, double value, const char* unit,
                        const std::string& baseline, const char* target = "") {
  std::printf("ratio\t%s\t%.6g\t%s\t%s\t%s\n", what.c_str(), value, unit, baseline.c_str(), target);
}

}  // namespace sinew::bench
