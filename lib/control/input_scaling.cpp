#include "lib/control/input_scaling.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"

namespace sinew {

namespace {

// The mean and standard deviation of each number over a set of per-frame vectors.
class Moments {
 public:
  explicit Moments(Eigen::Index size)
      : sum_(Eigen::VectorXd::Zero(size)), squares_(Eigen::VectorXd::Zero(size)) {}
  void add(const Eigen::VectorXd& x) {
    sum_ += x;
    squares_ += x.cwiseAbs2();
    ++count_;
  }
  // Writes w = 1/max(σ, floor) and θ = μ·w (or 0, not `centred`) for each number to the
  // input layer from `at` on.
  void scale(Network& network, Eigen::Index at, double floor, bool centred = true) const {
    const Eigen::VectorXd mean = sum_ / std::max(count_, 1.0);
    const Eigen::VectorXd variance =
        (squares_ / std::max(count_, 1.0) - mean.cwiseAbs2()).cwiseMax(0.0);
    for (Eigen::Index i = 0; i < mean.size(); ++i) {
      const double w = 1 / std::max(std::sqrt(variance[i]), floor);
      network.input_weights()[at + i] = w;
      network.input_thresholds()[at + i] = centred ? mean[i] * w : 0.0;
    }
  }

 private:
  Eigen::VectorXd sum_, squares_;
  double count_ = 0;
};

}  // namespace

void standardize_inputs(Controller& controller, const std::vector<Motion>& clips, const Rig& rig,
                        const std::vector<std::vector<Eigen::Isometry3d>>& root_poses,
                        double deviation_floor) {
  if (clips.empty()) throw Error("input scaling needs at least one clip");
  std::vector<ControllerFeatures> features;
  for (std::size_t c = 0; c < clips.size(); ++c) {
    features.push_back(
        controller_features(controller, clips[c], rig,
                            root_poses.empty() ? std::vector<Eigen::Isometry3d>{} : root_poses[c]));
  }
  standardize_inputs(controller, features, deviation_floor);
}

void standardize_inputs(Controller& controller, const std::vector<ControllerFeatures>& features,
                        double deviation_floor) {
  if (features.empty()) throw Error("input scaling needs at least one clip");
  for (std::size_t p = 0; p < controller.parts.size(); ++p) {
    const Eigen::Index per_frame = features.front().captured[p].front().size();
    Moments pose(per_frame), change(per_frame);
    for (const ControllerFeatures& clip : features) {
      const std::vector<Eigen::VectorXd>& frames = clip.captured[p];
      for (std::size_t f = 0; f < frames.size(); ++f) {
        pose.add(frames[f]);
        if (f > 0) change.add(frames[f] - frames[f - 1]);
      }
    }
    ControllerPart& part = controller.parts[p];
    Network& network = part.network;
    network.input_weights().setOnes();
    network.input_thresholds().setZero();
    const double change_floor = deviation_floor / 10;
    Eigen::Index at = 0;
    for (int slot = 0; slot < part.input.window; ++slot, at += per_frame) {
      if (part.input.relative_window)
        change.scale(network, at, change_floor, false);
      else
        pose.scale(network, at, deviation_floor);
    }
    if (part.input.state_feedback) {
      pose.scale(network, at, deviation_floor);
      at += per_frame;
    }
    if (part.input.velocity_feedback) change.scale(network, at, change_floor);
  }
}

}  // namespace sinew
