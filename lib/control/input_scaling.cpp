#include "lib/control/input_scaling.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"

namespace sinew {

void standardize_inputs(Controller& controller, const std::vector<Motion>& clips,
                        double deviation_floor) {
  if (clips.empty()) throw Error("input scaling needs at least one clip");
  std::vector<ControllerFeatures> features;
  for (const Motion& clip : clips) features.push_back(controller_features(controller, clip));
  for (std::size_t p = 0; p < controller.parts.size(); ++p) {
    const Eigen::Index per_frame = features.front().captured[p].front().size();
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(per_frame),
                    squares = Eigen::VectorXd::Zero(per_frame);
    double frames = 0;
    for (const ControllerFeatures& clip : features) {
      for (const Eigen::VectorXd& x : clip.captured[p]) {
        sum += x;
        squares += x.cwiseAbs2();
        ++frames;
      }
    }
    const Eigen::VectorXd mean = sum / frames;
    const Eigen::VectorXd variance = (squares / frames - mean.cwiseAbs2()).cwiseMax(0.0);
    ControllerPart& part = controller.parts[p];
    Network& network = part.network;
    const int slots = part.input.window + (part.input.state_feedback ? 1 : 0);
    network.input_weights().setOnes();
    network.input_thresholds().setZero();
    for (int slot = 0; slot < slots; ++slot) {
      for (Eigen::Index i = 0; i < per_frame; ++i) {
        const double w = 1 / std::max(std::sqrt(variance[i]), deviation_floor);
        network.input_weights()[slot * per_frame + i] = w;
        network.input_thresholds()[slot * per_frame + i] = mean[i] * w;
      }
    }
  }
}

}  // namespace sinew
