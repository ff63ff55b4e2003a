#pragma once
// The fingertip's path (fig. 6.18) as CSV: one row per frame with its number, time and the
// end effector's position. See formats/tip-path.md.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// `times` (s) and `p_W` (m, in the rig's world frame) one per frame; frames are numbered
// from 1, as in the motion format. Different lengths are an Error.
std::string format_tip_path(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& p_W);

}  // namespace sinew
