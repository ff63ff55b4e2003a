// rig-to-bvh: a test helper (not installed) that writes joint angles as an animator's export
// of the rig's skeleton would: a BVH of the rig moved by a .mot table, in centimetres, with
// the root turned by a constant rotation that every joint below it undoes (as an exporter
// writes a model whose root bone stands turned in the scene: the same motion, other joint
// frames), and the rotation channels in any order.
//
//   rig-to-bvh RIG MOT OUT.bvh [--turn x|y|z DEGREES] [--order XZY]

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "formats/bvh.h"
#include "formats/mot.h"
#include "formats/rig_file.h"
#include "formats/text_file.h"
#include "lib/core/error.h"
#include "lib/simulation/replay_motion.h"

namespace {

// The clip with its roots turned by R0 and every other joint's offset and turn expressed in
// its turned parent: world positions unchanged, every joint's world orientation R·R0.
sinew::SkeletonClip turn_root(sinew::SkeletonClip clip, const Eigen::Quaterniond& R0) {
  for (std::vector<sinew::JointPose>& frame : clip.frames) {
    for (std::size_t j = 0; j < clip.joints.size(); ++j) {
      sinew::JointPose& pose = frame[j];
      if (clip.joints[j].parent < 0) {
        pose.rotation = pose.rotation * R0;
      } else {
        pose.translation = R0.conjugate() * pose.translation;
        pose.rotation = R0.conjugate() * pose.rotation * R0;
      }
    }
  }
  return clip;
}

int run(int argc, char** argv) {
  std::vector<std::string> positional;
  Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
  std::string order = "ZXY";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--turn" && i + 2 < argc) {
      const int axis = argv[i + 1][0] - 'x';
      const double degrees = std::stod(argv[i + 2]);
      turn = Eigen::AngleAxisd(degrees * std::acos(-1.0) / 180, Eigen::Vector3d::Unit(axis));
      i += 2;
    } else if (arg == "--order" && i + 1 < argc) {
      order = argv[++i];
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 3) {
    std::cerr << "usage: rig-to-bvh RIG MOT OUT.bvh [--turn x|y|z DEGREES] [--order XZY]\n";
    return 2;
  }
  const sinew::Rig rig = sinew::read_rig_file(positional[0]);
  const sinew::CoordinateTable table = sinew::read_mot_file(positional[1]).table;
  const sinew::CoordinateColumns columns = sinew::match_coordinate_columns(rig, table.columns);
  sinew::Replay replay;
  replay.frame_rate = 1 / (table.times.at(1) - table.times.at(0));
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    replay.times.push_back(table.times[k]);
    replay.X_WB.push_back(sinew::forward_kinematics(rig,
                                                    sinew::coordinates_at(rig, table, columns, k),
                                                    sinew::root_pose_at(rig, table, columns, k))
                              .X_WB);
  }
  sinew::write_file_atomically(
      positional[2],
      sinew::format_bvh(turn_root(sinew::replay_skeleton(rig, replay), turn), order));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "rig-to-bvh: " << e.what() << "\n";
    return 1;
  }
}
