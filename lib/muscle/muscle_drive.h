#pragma once
// From the activations a source gives to the tensions the muscles pull with: Gaussian noise
// on the activations and disconnected muscles (§6.4.1.2, fig. 6.17–6.18), then force scaling
// (eq. 5.40) with a magnitude F per muscle, a constant scale per muscle and scale curves
// over time (non-uniform force scaling, retiming, §6.4.1.2).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "lib/core/random.h"
#include "lib/muscle/muscle_forces.h"
#include "lib/muscle/time_curve.h"
#include "lib/rig/rig.h"

namespace sinew {

struct MuscleDriveSettings {
  // How activations become forces (muscle_forces.h): the one place a replay, a training or a
  // tracker is told its muscle model.
  MuscleModel model = MuscleModel::ViaPoint;
  // F for every muscle, N; when unset each muscle's own (Muscle::max_force).
  std::optional<double> force;
  // F per muscle, by name, in place of the above.
  std::vector<std::pair<std::string, double>> forces;
  // K for every muscle (F becomes K·F, K ≥ 0), and K per muscle by name on top of it.
  double force_scale = 1;
  std::vector<std::pair<std::string, double>> force_scales;
  // K(t) per muscle, by name, multiplying F on top of the constant scale.
  std::vector<std::pair<std::string, TimeCurve>> force_scale_curves;
  // Disconnected muscles: their activation is 0 whatever the source says.
  std::vector<std::string> disabled;
  // Standard deviation of the Gaussian noise added to every activation each frame, then
  // clamped to [0, 1]; 0: none. The noise sequence is fixed by `seed`.
  double noise = 0;
  std::uint64_t seed = 1;
  // Where the lists above came from (an option, a file), for messages.
  SourceLocation forces_source, force_scales_source, force_scale_curves_source, disabled_source;
};

class MuscleDrive {
 public:
  // Unknown muscle names, negative scales or noise, and an enabled muscle whose F is not
  // positive are Errors naming the muscle (at the list's source).
  MuscleDrive(const Rig& rig, const MuscleDriveSettings& settings);

  // The activations muscles really get, in place: noise added and clamped to [0, 1] (one
  // draw per muscle and call, in muscle order), then disabled muscles set to 0. Call once
  // per frame.
  void shape(Eigen::VectorXd& a);
  // Tension a·K·K(t)·F of every muscle at `time` (s), N (eq. 5.40).
  void tensions(const Eigen::VectorXd& a, double time, Eigen::VectorXd& tension) const;
  // Whether tensions change within a frame: force scale curves (else they follow the
  // activations alone).
  bool varies_in_time() const;
  // Starts the noise sequence again, as at construction.
  void restart_noise();

  // F·K of every muscle, N.
  const Eigen::VectorXd& force_magnitudes() const { return force_; }
  bool disabled(int muscle) const { return disabled_[static_cast<std::size_t>(muscle)]; }

 private:
  Eigen::VectorXd force_;  // F·K per muscle
  std::vector<std::optional<TimeCurve>> curves_;
  std::vector<bool> disabled_;
  double noise_;
  std::uint64_t seed_;
  Random random_;
};

}  // namespace sinew
