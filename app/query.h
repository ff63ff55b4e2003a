#pragma once
// pose-query's two commands as calls: read the vector files, compare or search, and return
// the text the tool prints (its manual page, docs/man/pose-query.h2m, describes it).

#include <cstddef>
#include <functional>
#include <string>

namespace sinew {

// Receives each warning of reading a file ("file:line: warning: ...").
using WarningSink = std::function<void(const std::string&)>;

struct CompareRequest {
  std::string a, b;                    // vector files
  long long frame_a = 0, frame_b = 0;  // frame numbers; 0: each file's first frame
  double threshold = 0.15;             // δ, rad (table 5.3)
  bool local = false;                  // compare in the chains' root frames (§5.4.3.5)
};

// "RMS differential: ..." and the verdict, with what was compared.
std::string compare_report(const CompareRequest& request, const WarningSink& warn);

struct FindRequest {
  std::string db;             // vector file to search
  std::string query;          // vector file of the query pose; empty: a frame of db
  long long query_frame = 0;  // in `query`; 0: its first frame
  long long frame = 0;        // in `db`, where `query` is empty
  double threshold = 0.015;   // δ, rad (table 5.5)
  std::size_t top = 0;        // at most this many; 0: all
  bool local = false;
  bool csv = false;
};

// One line per matching frame: its number and RMS differential, best first.
std::string find_report(const FindRequest& request, const WarningSink& warn);

}  // namespace sinew
