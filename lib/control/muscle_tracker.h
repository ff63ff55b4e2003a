#pragma once
// Computed muscle control (after OpenSim's CMC, Thelen & Anderson 2006), in sinew's own
// physics: at every frame, the accelerations that take the simulated joints towards the
// captured ones, the joint torques those need (inverse dynamics of the rig's world), and the
// activations whose tendon forces give those torques at the least effort:
//   q̈* = q̈_c + Kp·(q_c − q) + Kd·(q̇_c − q̇)          (q_c and its derivatives: a smoothing spline)
//   τ* = inverse_dynamics(q̈*)                         (gravity, springs, damping, limits)
//   a  = argmin Σ a_m² + w·‖G·a − τ*‖²,  0 ≤ a ≤ 1     (G: each muscle's generalised force at a =
//   1)
// G's columns are the muscle model's own forces at unit activation mapped to the joints, so
// they are its moment arms times F (∂l/∂q·F for the via-point models) at the current pose.
// What the muscles cannot give is reported frame by frame, never hidden.

#include <vector>

#include <Eigen/Core>

#include "lib/control/inverse_kinematics.h"
#include "lib/motion/smoothing_spline.h"
#include "lib/muscle/activation_source.h"
#include "lib/muscle/muscle_forces.h"
#include "lib/muscle/muscle_paths.h"

namespace sinew {

struct TrackerSettings {
  // The gains (1/s², 1/s): critically damped (Kd = 2·√Kp), the error closing in about
  // 1/√Kp = 25 ms. Measured on the sample forefinger's clip (30 frames/s; bench-track): Kp 100,
  // 400, 1600 track its fingertip to 4.5, 0.87, 0.18 mm; 6400 (√Kp·frame time past 2) is
  // unstable. Activations are held over a frame, so the gain the frame rate allows grows
  // with it.
  double kp = 1600;
  double kd = 80;
  double torque_weight = 1e8;  // w, 1/(N·m)²: the torque's miss against the effort Σ a²
  double cutoff_hz = 8;        // the smoothing spline's cutoff on the captured coordinates
};

// The captured joint coordinates (joint_coordinates(rig) order) as smoothing splines over the
// capture's frames, frame f at f·frame_time.
std::vector<SmoothingSpline> captured_coordinate_curves(const Rig& rig,
                                                        const std::vector<IkFrame>& fit,
                                                        double frame_time, double cutoff_hz);

// One frame of tracking.
struct TrackedFrame {
  double needed_torque = 0;  // ‖τ*‖, N·m
  double unmet_torque = 0;   // ‖G·a − τ*‖, N·m: what the muscles could not give
  int saturated = 0;         // muscles at activation 1
  int idle = 0;              // muscles at activation 0
};

class MuscleTracker final : public ActivationSource {
 public:
  // `curves`: captured_coordinate_curves of the clip, at its `frame_time`; `model`: the muscle
  // model the replay drives (its forces make G).
  MuscleTracker(const Rig& rig, std::vector<SmoothingSpline> curves, double frame_time,
                MuscleModel model, const TrackerSettings& settings);
  void start(PhysicsWorld& world, const MuscleDrive& drive) override;
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override;
  // Every frame tracked so far, in order.
  const std::vector<TrackedFrame>& frames() const { return frames_; }

 private:
  MusclePaths paths_;
  std::vector<SmoothingSpline> curves_;
  double frame_time_;
  MuscleModel model_;
  TrackerSettings settings_;
  PhysicsWorld* world_ = nullptr;
  const MuscleDrive* drive_ = nullptr;
  std::vector<TrackedFrame> frames_;
};

}  // namespace sinew
