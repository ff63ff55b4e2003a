#pragma once
// Computed muscle control (after OpenSim's CMC, Thelen & Anderson 2006), in sinew's own
// physics: at every frame, the accelerations that take the simulated joints towards the
// captured ones,
//   q̈* = q̈_c + Kp·(q_c − q) + Kd·(q̇_c − q̇)          (q_c and its derivatives: a smoothing spline)
// and the least-effort activations that give the torques those need (static_optimization.h).
// What the muscles cannot give is reported frame by frame, never hidden.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lib/control/inverse_kinematics.h"
#include "lib/control/object_grip.h"
#include "lib/control/static_optimization.h"
#include "lib/motion/smoothing_spline.h"
#include "lib/muscle/activation_source.h"

namespace sinew {

struct TrackerSettings {
  // The gains (1/s², 1/s): critically damped (Kd = 2·√Kp), the error closing in about
  // 1/√Kp = 25 ms. On the sample forefinger's clip (30 frames/s) lower gains track it less
  // closely and 6400 (√Kp·frame time past 2) is unstable (docs/decisions/teacher-pose-vectors.md
  // has the figures). Activations are held over a frame, so the gain the frame rate allows grows
  // with it.
  double kp = 1600;
  double kd = 80;
  double torque_weight = default_torque_weight;  // static_optimization.h's w
  double cutoff_hz = 8;  // the smoothing spline's cutoff on the captured coordinates
  // With a grasp's object (follow_object): what the muscles give for its contacts
  // (lib/control/object_grip.h).
  ContactTerm contact_term = ContactTerm::None;
  GripSettings grip;
};

// The captured joint coordinates (joint_coordinates(rig) order) as smoothing splines over the
// capture's frames, frame f at f·frame_time.
std::vector<SmoothingSpline> captured_coordinate_curves(const Rig& rig,
                                                        const std::vector<IkFrame>& fit,
                                                        double frame_time, double cutoff_hz);

class MuscleTracker final : public ActivationSource {
 public:
  // `curves`: captured_coordinate_curves of the clip, at its `frame_time`; `model`: the muscle
  // model the replay drives (its forces make G).
  MuscleTracker(const Rig& rig, std::vector<SmoothingSpline> curves, double frame_time,
                MuscleModel model, const TrackerSettings& settings);
  // The captured path of a grasp's object (its frame's origin per frame of the clip), for the
  // grip contact term.
  void follow_object(const std::vector<Eigen::Vector3d>& captured_W);
  void start(PhysicsWorld& world, const MuscleDrive& drive) override;
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override;
  // Every frame tracked so far, in order.
  const std::vector<TrackedFrame>& frames() const { return frames_; }
  // q̈* of the last frame (joint_positions() order): what a network of acceleration outputs
  // is taught.
  const Eigen::VectorXd& desired_accelerations() const { return qacc_; }

 private:
  StaticOptimization muscles_;
  std::vector<SmoothingSpline> curves_;
  double frame_time_;
  TrackerSettings settings_;
  std::vector<TrackedFrame> frames_;
  Eigen::VectorXd qacc_;
  std::optional<ObjectGrip> grip_;
};

}  // namespace sinew
