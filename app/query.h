#pragma once
// pose-query's two commands as calls: read the vector files, compare or search, and return
// the text the tool prints (its manual page, docs/man/pose-query.h2m, describes it).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "lib/motion/pose_differential.h"

namespace sinew {

// Receives each warning of reading a file ("file:line: warning: ...").
using WarningSink = std::function<void(const std::string&)>;

struct CompareRequest {
  std::string a, b;  // vector files
  // Frame numbers, from 1, as the files number them (<frame=N>); empty: each file's first.
  std::optional<long long> frame_a, frame_b;
  double threshold = 0.15;  // δ, rad (table 5.3)
  // Where the chains are compared (§5.4.3.5); empty: in their root frames where both files carry
  // them, else in their root vectors' bases (local_space).
  std::optional<PoseSpace> space = PoseSpace::Global;
};

// "RMS differential: ..." and the verdict, with what was compared.
std::string compare_report(const CompareRequest& request, const WarningSink& warn);

struct FindRequest {
  std::string db;                        // vector file to search
  std::string query;                     // vector file of the query pose; empty: a frame of db
  std::optional<long long> query_frame;  // in `query`, from 1; empty: its first frame
  std::optional<long long> frame;        // in `db`, from 1, where `query` is empty
  double threshold = 0.015;              // δ, rad (table 5.5)
  std::size_t top = 0;                   // at most this many; 0: all
  std::optional<PoseSpace> space = PoseSpace::Global;  // as CompareRequest's
  bool csv = false;
};

// One line per matching frame: its number and RMS differential, best first.
std::string find_report(const FindRequest& request, const WarningSink& warn);

}  // namespace sinew
