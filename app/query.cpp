#include "app/query.h"

#include "formats/numbers.h"
#include "formats/vec.h"
#include "lib/core/error.h"
#include "lib/motion/pose_search.h"

namespace sinew {
namespace {

Motion read_motion(const std::string& path, const WarningSink& warn) {
  VecFile file = read_vec_file(path);
  for (const std::string& warning : file.warnings) warn(warning);
  if (file.motion.frames.empty()) throw Error({path, 0}, "no frames");
  return std::move(file.motion);
}

// The frame numbered `number` (empty: the first) of `motion`, read from `path`.
const MotionFrame& pick_frame(const Motion& motion, std::optional<long long> number,
                              const std::string& path) {
  return motion.frames[number ? frame_index(motion, *number, path) : 0];
}

std::string space_name(PoseSpace space) {
  switch (space) {
    case PoseSpace::Global:
      break;
    case PoseSpace::LocalRootVector:
      return "local (root-vector basis)";
    case PoseSpace::LocalRootFrame:
      return "local (root frames)";
  }
  return "global";
}

// The angles of `frame` in `space`, for a comparison with `other` (a frame of the other file).
std::vector<Eigen::Vector3d> frame_angles(const MotionFrame& frame, const MotionFrame& other,
                                          PoseSpace space, const std::string& path,
                                          const std::string& other_path) {
  if (frame.chains.size() != other.chains.size()) {
    throw Error(path + " has " + std::to_string(frame.chains.size()) + " chains per frame, " +
                other_path + " " + std::to_string(other.chains.size()) +
                ": the poses do not correspond");
  }
  std::vector<Eigen::Vector3d> angles;
  append_frame_angles(frame, space, angles);
  return angles;
}

void check_lengths(std::size_t a, std::size_t b, const std::string& path_a,
                   const std::string& path_b) {
  if (a != b) {
    throw Error("chains of different lengths: " + path_a + " has " + std::to_string(a) +
                " vectors per frame, " + path_b + " " + std::to_string(b) +
                " (the pose differential pairs them one to one)");
  }
}

}  // namespace

std::string compare_report(const CompareRequest& request, const WarningSink& warn) {
  Motion a = read_motion(request.a, warn);
  Motion b = request.b == request.a ? a : read_motion(request.b, warn);  // one file warns once
  const MotionFrame& frame_a = pick_frame(a, request.frame_a, request.a);
  const MotionFrame& frame_b = pick_frame(b, request.frame_b, request.b);
  const PoseSpace space = request.space.value_or(local_space(a, b));
  std::vector<Eigen::Vector3d> angles_a =
      frame_angles(frame_a, frame_b, space, request.a, request.b);
  std::vector<Eigen::Vector3d> angles_b =
      frame_angles(frame_b, frame_a, space, request.b, request.a);
  check_lengths(angles_a.size(), angles_b.size(), request.a, request.b);
  double rms = rms_differential(angles_a, angles_b);
  std::string text;
  text += "A: " + request.a + " frame " + std::to_string(frame_a.number) + "\n";
  text += "B: " + request.b + " frame " + std::to_string(frame_b.number) + "\n";
  text += "space: " + space_name(space) + "\n";
  text += "vectors: " + std::to_string(angles_a.size()) + "\n";
  text += "RMS differential: " + format_double(rms) + "\n";
  text += "threshold: " + format_double(request.threshold) + "\n";
  text += std::string("verdict: ") +
          (same_pose(rms, request.threshold) ? "same pose" : "different poses") + "\n";
  return text;
}

std::string find_report(const FindRequest& request, const WarningSink& warn) {
  Motion db = read_motion(request.db, warn);
  Motion query_motion = request.query.empty() ? Motion() : read_motion(request.query, warn);
  const Motion& source = request.query.empty() ? db : query_motion;
  const std::string& source_path = request.query.empty() ? request.db : request.query;
  const std::optional<long long> query_number =
      request.query.empty() ? request.frame : request.query_frame;
  const MotionFrame& query = pick_frame(source, query_number, source_path);

  const PoseSpace space = request.space.value_or(local_space(db, source));
  std::vector<Eigen::Vector3d> query_angles =
      frame_angles(query, db.frames.front(), space, source_path, request.db);
  PoseTable table = make_pose_table(db, space);
  check_lengths(query_angles.size(), table.vectors_per_frame, source_path, request.db);
  std::vector<double> flat;
  for (const Eigen::Vector3d& a : query_angles) flat.insert(flat.end(), a.data(), a.data() + 3);
  std::vector<PoseMatch> matches = find_poses(table, flat.data(), request.threshold, request.top);

  const char* separator = request.csv ? "," : " ";
  std::string text = std::string("frame") + separator + "rms_differential\n";
  for (const PoseMatch& match : matches)
    text += std::to_string(match.frame) + separator + format_double(match.rms) + "\n";
  return text;
}

}  // namespace sinew
