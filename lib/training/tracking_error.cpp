#include "lib/training/tracking_error.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"

namespace sinew {

std::vector<double> chain_bends(const VectorChain& chain) {
  std::vector<double> bends;
  for (std::size_t i = 1; i < chain.vectors.size(); ++i) {
    const Eigen::Vector3d& a = chain.vectors[i - 1].coords;
    const Eigen::Vector3d& b = chain.vectors[i].coords;
    bends.push_back(std::atan2(a.cross(b).norm(), a.dot(b)));
  }
  return bends;
}

namespace {

// The chain's end from its root point, in its local frame: its root frame where `space` says.
Eigen::Vector3d local_tip(const VectorChain& chain, PoseSpace space) {
  return to_local(chain_basis(chain, space), chain.endnode - chain.vectors.front().pos);
}

}  // namespace

TrackingError tracking_error(const Motion& captured,
                             const std::vector<std::vector<VectorChain>>& simulated) {
  if (simulated.size() != captured.frames.size() || captured.frames.size() < 2) {
    throw Error(
        "a tracking error needs the captured and simulated motions to have the same frames, at "
        "least two");
  }
  const double degrees = 180 / std::acos(-1.0);
  TrackingError error;
  std::vector<double> joint_sums;
  double tip_sum = 0, local_tip_sum = 0;
  std::vector<double> chain_tip_sums(simulated.front().size(), 0.0);
  for (std::size_t f = 0; f < simulated.size(); ++f) {
    if (simulated[f].size() != chain_tip_sums.size())
      throw Error("a tracking error needs the same chains in every frame");
    std::vector<double> a, b;
    double frame_tip_sum = 0, frame_local_tip_sum = 0;
    for (std::size_t c = 0; c < simulated[f].size(); ++c) {
      const VectorChain& capture = captured.frames[f].chains[c];
      const VectorChain& replay = simulated[f][c];
      const std::vector<double> bend_a = chain_bends(capture);
      const std::vector<double> bend_b = chain_bends(replay);
      a.insert(a.end(), bend_a.begin(), bend_a.end());
      b.insert(b.end(), bend_b.begin(), bend_b.end());
      const PoseSpace space =
          capture.R_WR && replay.R_WR ? PoseSpace::LocalRootFrame : PoseSpace::LocalRootVector;
      frame_tip_sum += (replay.endnode - capture.endnode).squaredNorm();
      frame_local_tip_sum += (local_tip(replay, space) - local_tip(capture, space)).squaredNorm();
      if (f > 0) chain_tip_sums[c] += (replay.endnode - capture.endnode).squaredNorm();
    }
    if (f == 0) {
      error.start_fingertip_mm =
          std::sqrt(frame_tip_sum / static_cast<double>(chain_tip_sums.size())) * 1000;
      for (std::size_t j = 0; j < a.size(); ++j) {
        error.start_bend_max_degrees =
            std::max(error.start_bend_max_degrees, std::abs(b[j] - a[j]) * degrees);
      }
      continue;
    }
    tip_sum += frame_tip_sum;
    local_tip_sum += frame_local_tip_sum;
    joint_sums.resize(a.size(), 0.0);
    for (std::size_t j = 0; j < a.size(); ++j) joint_sums[j] += (b[j] - a[j]) * (b[j] - a[j]);
  }
  const double frames = static_cast<double>(simulated.size() - 1);
  const double ends = frames * static_cast<double>(simulated.front().size());
  for (double sum : joint_sums)
    error.joint_rms_degrees.push_back(std::sqrt(sum / frames) * degrees);
  error.fingertip_rms_mm = std::sqrt(tip_sum / ends) * 1000;
  error.fingertip_local_rms_mm = std::sqrt(local_tip_sum / ends) * 1000;
  for (double sum : chain_tip_sums)
    error.chain_fingertip_rms_mm.push_back(std::sqrt(sum / frames) * 1000);
  return error;
}

ReachableError reachable_error(const Motion& captured, const Motion& fitted,
                               const std::vector<std::vector<VectorChain>>& simulated) {
  std::vector<std::vector<VectorChain>> fitted_chains;
  for (const MotionFrame& frame : fitted.frames) fitted_chains.push_back(frame.chains);
  const TrackingError unreached = tracking_error(captured, fitted_chains);
  ReachableError error;
  error.fingertip_rms_mm = unreached.fingertip_rms_mm;
  for (double bend : unreached.joint_rms_degrees)
    error.bend_max_rms_degrees = std::max(error.bend_max_rms_degrees, bend);
  error.replay_fingertip_rms_mm = tracking_error(fitted, simulated).fingertip_rms_mm;
  return error;
}

double mean_activation(const std::vector<Eigen::VectorXd>& activations, int power) {
  double sum = 0;
  Eigen::Index count = 0;
  for (const Eigen::VectorXd& a : activations) {
    sum += power == 2 ? a.squaredNorm() : a.sum();
    count += a.size();
  }
  return count > 0 ? sum / static_cast<double>(count) : 0;
}

}  // namespace sinew
