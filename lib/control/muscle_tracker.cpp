#include "lib/control/muscle_tracker.h"

#include "lib/core/error.h"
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
    : muscles_(rig, model, settings.torque_weight),
      curves_(std::move(curves)),
      frame_time_(frame_time),
      settings_(settings) {
  if (curves_.size() != joint_coordinates(rig).size())
    throw Error("the tracker needs a curve per joint coordinate");
}

void MuscleTracker::follow_object(const std::vector<Eigen::Vector3d>& captured_W) {
  grip_.emplace(captured_W, frame_time_, settings_.cutoff_hz, settings_.grip);
}

void MuscleTracker::start(PhysicsWorld& world, const MuscleDrive& drive) {
  muscles_.start(world, drive);
  frames_.clear();
}

void MuscleTracker::activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                                Eigen::VectorXd& a) {
  if (!muscles_.started()) throw Error("the tracker was not started with the replay's world");
  const PhysicsWorld& world = muscles_.world();
  const Eigen::VectorXd q = world.joint_positions(), v = world.joint_velocities();
  // The errors now, against the captured state at this frame's time; the captured
  // acceleration over the frame the activations are held for, at its middle. (Errors against
  // the state one frame ahead, as CMC's look-ahead, would make the replay lead by a frame.)
  const double t = frame * frame_time_, middle = t + frame_time_ / 2;
  qacc_.resize(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const SmoothingSpline& c = curves_[static_cast<std::size_t>(i)];
    qacc_[i] = c.acceleration(middle) + settings_.kp * (c.value(t) - q[i]) +
               settings_.kd * (c.rate(t) - v[i]);
  }
  Eigen::VectorXd extra;
  if (settings_.contact_term == ContactTerm::Reaction) extra = -world.contact_forces();
  if (settings_.contact_term == ContactTerm::Grip && grip_) extra = grip_->torques(world, middle);
  frames_.push_back(muscles_.solve(qacc_, time, X_WB, {}, a, extra));
  frames_.back().object_contacts = static_cast<int>(world.object_contacts().size());
}

}  // namespace sinew
