#pragma once
// The fingertips' paths (fig. 6.18) as CSV: one row per frame with its number, time and each
// end effector's position. See formats/tip-path.md.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// `times` (s) and `p_W` ([frame][end effector], m, in the rig's world frame) one per frame,
// the end effectors named by `names`; frames are numbered from 1, as in the motion format.
// One end effector gives the columns x, y, z; several NAME.x, NAME.y, NAME.z each. Lengths
// that differ are an Error.
std::string format_tip_path(const std::vector<double>& times,
                            const std::vector<std::vector<Eigen::Vector3d>>& p_W,
                            const std::vector<std::string>& names);

}  // namespace sinew
