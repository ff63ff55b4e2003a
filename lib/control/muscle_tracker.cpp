#include "lib/control/muscle_tracker.h"

#include "lib/control/bounded_least_squares.h"
#include "lib/core/error.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/physics/physics_world.h"

namespace sinew {

std::vector<SmoothingSpline> captured_coordinate_curves(const Rig& rig,
                                                        const std::vector<IkFrame>& fit,
                                                        double frame_time, double cutoff_hz) {
  if (fit.size() < 2) throw Error("tracking needs a capture of at least two frames");
  std::vector<SmoothingSpline> curves;
  for (const JointCoordinate& c : joint_coordinates(rig)) {
    std::vector<double> values;
    for (const IkFrame& frame : fit) values.push_back(frame.q[c.joint][c.axis]);
    curves.emplace_back(values, frame_time, cutoff_hz);
  }
  return curves;
}

MuscleTracker::MuscleTracker(const Rig& rig, std::vector<SmoothingSpline> curves, double frame_time,
                             MuscleModel model, const TrackerSettings& settings)
    : paths_(muscle_paths(rig)),
      curves_(std::move(curves)),
      frame_time_(frame_time),
      model_(model),
      settings_(settings) {
  if (curves_.size() != joint_coordinates(rig).size())
    throw Error("the tracker needs a curve per joint coordinate");
}

void MuscleTracker::start(PhysicsWorld& world, const MuscleDrive& drive) {
  world_ = &world;
  drive_ = &drive;
  frames_.clear();
}

void MuscleTracker::activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                                Eigen::VectorXd& a) {
  if (!world_) throw Error("the tracker was not started with the replay's world");
  const Eigen::VectorXd q = world_->joint_positions(), v = world_->joint_velocities();
  // The errors now, against the captured state at this frame's time; the captured
  // acceleration over the frame the activations are held for, at its middle. (Errors against
  // the state one frame ahead, as CMC's look-ahead, would make the replay lead by a frame.)
  const double t = frame * frame_time_, middle = t + frame_time_ / 2;
  Eigen::VectorXd qacc(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const SmoothingSpline& c = curves_[static_cast<std::size_t>(i)];
    qacc[i] = c.acceleration(middle) + settings_.kp * (c.value(t) - q[i]) +
              settings_.kd * (c.rate(t) - v[i]);
  }
  const Eigen::VectorXd needed = world_->inverse_dynamics(qacc);

  // G: each muscle's generalised force at activation 1 (a disabled muscle's: none).
  const Eigen::Index muscles = a.size();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(q.size(), muscles);
  Eigen::VectorXd tension = Eigen::VectorXd::Zero(muscles), full;
  drive_->tensions(Eigen::VectorXd::Ones(muscles), time, full);
  std::vector<PointForce> forces;
  for (Eigen::Index m = 0; m < muscles; ++m) {
    if (drive_->disabled(static_cast<int>(m))) continue;
    tension.setZero();
    tension[m] = full[m];
    muscle_forces(paths_, model_, X_WB, tension, forces);
    G.col(m) = world_->generalized_forces(forces);
  }
  const double w = std::sqrt(settings_.torque_weight);
  const Residual residual = [&G, &needed, w](const Eigen::VectorXd& x) {
    Eigen::VectorXd r(x.size() + needed.size());
    r << x, w * (G * x - needed);
    return r;
  };
  a = bounded_least_squares(residual, Eigen::VectorXd::Zero(muscles),
                            Eigen::VectorXd::Zero(muscles), Eigen::VectorXd::Ones(muscles));
  TrackedFrame tracked;
  tracked.needed_torque = needed.norm();
  tracked.unmet_torque = (G * a - needed).norm();
  for (Eigen::Index m = 0; m < muscles; ++m) {
    tracked.saturated += a[m] >= 1;
    tracked.idle += a[m] <= 0;
  }
  frames_.push_back(tracked);
}

}  // namespace sinew
