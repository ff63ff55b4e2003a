#include "lib/simulation/replay.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lib/muscle/muscle_actuation.h"

namespace sinew {
namespace {

// X_WB at fraction s ∈ [0, 1] from a to b: translations linearly, rotations by slerp.
Eigen::Isometry3d interpolate_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                                   double s) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = qa.slerp(s, qb).toRotationMatrix();
  X.translation() = (1 - s) * a.translation() + s * b.translation();
  return X;
}

[[noreturn]] void blew_up(int frame, double time, const std::string& what) {
  std::ostringstream text;
  text << "the simulation blew up at frame " << frame << " (t = " << time << " s): " << what;
  throw Error(text.str());
}

// The pushes acting over the step that begins `elapsed` s after the replay's start.
void apply_pushes(PhysicsWorld& world, const std::vector<Push>& pushes, double elapsed,
                  const std::vector<Eigen::Isometry3d>& X_WB) {
  for (const Push& push : pushes) {
    if (elapsed < push.time || elapsed >= push.time + push.duration) continue;
    if (push.body == kObjectBody) {
      const Eigen::Vector3d p_W = world.object_pose() * world.rig().object->mass.center_of_mass;
      world.apply_object_force(push.force_W, p_W);
    } else {
      world.apply_force(push.body, push.force_W, X_WB[push.body].translation());
    }
  }
}

}  // namespace

double worst_limit_violation(const Rig& rig, const Replay& replay) {
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  double worst = 0;
  for (const Eigen::VectorXd& q : replay.joint_positions) {
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
      const JointAxis& axis = rig.joints[coordinates[i].joint].axes[coordinates[i].axis];
      if (axis.limited) worst = std::max({worst, axis.lower - q[i], q[i] - axis.upper});
    }
  }
  return worst;
}

void check_blow_up(const PhysicsWorld& world, const BlowUpLimits& limits, int frame) {
  const Rig& rig = world.rig();
  const Eigen::VectorXd q = world.joint_positions();
  const Eigen::VectorXd v = world.joint_velocities();
  Eigen::Index i = 0;
  for (int j = 0; j < static_cast<int>(rig.joints.size()); ++j) {
    for (int k = 0; k < static_cast<int>(rig.joints[j].axes.size()); ++k) {
      const JointAxis& axis = rig.joints[j].axes[k];
      const double past = axis.limited ? std::max(axis.lower - q[i], q[i] - axis.upper) : 0.0;
      const bool finite = std::isfinite(q[i]) && std::isfinite(v[i]);
      if (finite && std::abs(v[i]) <= limits.max_speed && past <= limits.max_limit_violation) {
        ++i;
        continue;
      }
      std::ostringstream what;
      what << coordinate_name(rig, {j, k});
      if (!finite) {
        what << " is not a number";
      } else if (std::abs(v[i]) > limits.max_speed) {
        what << " moves at " << std::abs(v[i]) << " per second, beyond the bound "
             << limits.max_speed;
      } else {
        what << " is " << past << " past its limit [" << axis.lower << ", " << axis.upper
             << "], beyond the bound " << limits.max_limit_violation;
      }
      blew_up(frame, world.time(), what.str());
    }
  }
}

Replay replay(PhysicsWorld& world, ActivationSource& source, MuscleDrive& drive,
              const ReplayOptions& options) {
  const Rig& rig = world.rig();
  if (options.frames < 1) throw Error("a replay needs at least one frame");
  if (!options.base_poses.empty() &&
      static_cast<int>(options.base_poses.size()) != options.frames) {
    throw Error("the base motion has " + std::to_string(options.base_poses.size()) +
                " frames, the replay " + std::to_string(options.frames));
  }
  const std::unique_ptr<MuscleActuation> muscles = make_muscle_actuation(rig, options.model);
  const int body_count = static_cast<int>(rig.bodies.size());
  std::vector<int> tip_bodies;  // per end effector
  for (const EndEffector& end : rig.end_effectors) {
    tip_bodies.push_back(rig.body_index(end.body));
    if (tip_bodies.back() < 0)
      throw Error("end effector " + end.name + " lies on body " + end.body +
                  ", which the rig lacks");
  }
  const int substeps = world.options().substeps;
  const double dt = world.options().time_step();
  const bool scales_vary = drive.varies_in_time();

  Replay out;
  out.frame_rate = world.options().rate();
  std::vector<Eigen::Isometry3d> X_WB(body_count);
  Eigen::VectorXd a(static_cast<Eigen::Index>(rig.muscles.size()));
  Eigen::VectorXd tension;
  if (!options.base_poses.empty()) world.set_base_pose(options.base_poses[0]);
  if (options.object_start) world.set_object_pose(*options.object_start);
  for (const Push& push : options.pushes) {
    if (push.body == kObjectBody ? !world.has_object() : push.body >= body_count)
      throw Error("a push on a body the world lacks");
  }
  source.start(world, drive);

  Eigen::VectorXd held_q, held_v;
  const double start = world.time();
  for (int frame = 0; frame < options.frames; ++frame) {
    const double t = start + frame / out.frame_rate;  // exact, not the sum of the steps
    world.body_poses(X_WB);
    out.times.push_back(t);
    out.X_WB.push_back(X_WB);
    out.joint_positions.push_back(world.joint_positions());
    if (world.has_object()) out.object_X_WO.push_back(world.object_pose());
    std::vector<Eigen::Vector3d>& tips = out.tip_W.emplace_back();
    for (std::size_t e = 0; e < tip_bodies.size(); ++e)
      tips.push_back(X_WB[tip_bodies[e]] * rig.end_effectors[e].p_BE_B);

    a.setZero();
    source.activations(frame, t, X_WB, a);
    for (Eigen::Index m = 0; m < a.size(); ++m) {
      if (!(a[m] >= 0 && a[m] <= 1)) {
        std::ostringstream text;
        text << "frame " << frame + 1 << ": the activation of muscle " << rig.muscles[m].name
             << " is " << a[m] << ", outside [0, 1]";
        throw Error(text.str());
      }
    }
    drive.shape(a);
    drive.tensions(a, t, tension);
    out.activations.push_back(a);
    out.tensions.push_back(tension);
    if (options.on_frame) options.on_frame(frame, options.frames);
    if (frame + 1 == options.frames) break;

    // A base that stands still over the frame stays where the frame began (no interpolation).
    const bool base_moves =
        !options.base_poses.empty() &&
        options.base_poses[frame].matrix() != options.base_poses[frame + 1].matrix();
    for (int step = 0; step < substeps; ++step) {
      if (base_moves) {
        const double s = static_cast<double>(step + 1) / substeps;
        world.set_base_pose(
            interpolate_pose(options.base_poses[frame], options.base_poses[frame + 1], s),
            PhysicsWorld::BaseMove::Drive);
      }
      if (options.held_joints) {
        options.held_joints(t - start + step * dt, held_q, held_v);
        world.set_joint_state(held_q, held_v);
      }
      if (step > 0 || base_moves || options.held_joints) world.body_poses(X_WB);
      if (scales_vary) drive.tensions(a, t + step * dt, tension);
      muscles->actuate(world, X_WB, a, tension);
      apply_pushes(world, options.pushes, t - start + step * dt, X_WB);
      try {
        world.step();
      } catch (const Error& e) {  // the engine's own check (MuJoCo resets such a state)
        blew_up(frame + 2, t + (step + 1) * dt, e.what());
      }
    }
    // Once a frame: a blown-up state stays blown up (and MuJoCo's own check of bad numbers
    // runs at every step).
    check_blow_up(world, options.limits, frame + 2);
  }
  return out;
}

}  // namespace sinew
