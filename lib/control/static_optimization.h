#pragma once
// Static optimisation (the muscle redundancy step of OpenSim's CMC): the joint torques that
// given accelerations need at the current state (inverse dynamics of the rig's world), and
// the activations whose tendon forces give those torques at the least effort:
//   τ* = inverse_dynamics(q̈*)                 (gravity, springs, damping; no limits)
//   a  = argmin Σ a_m² + w·‖G·a − τ*‖²,  0 ≤ a ≤ 1
// A joint at a limit that q̈* would press further into it is held there by the limit: its
// q̈* is 0, and its torque a bound rather than a target (the muscles may press it into the
// limit as hard as they like; only a torque that pulls it away is a miss). Without that, the
// limit's reaction to the joint's penetration (near-hard: large) would be asked of the
// muscles, and every other joint they cross would pay for it.
// G's columns are each muscle's generalised force at activation 1: the muscle model's own
// forces mapped to the joints, so its moment arms times F (∂l/∂q·F for the via-point models)
// at the current pose; for the native model MuJoCo's moment arms times the muscle's
// force-length-velocity gain at its length and velocity now, its passive force moved to τ*'s
// side (muscle_actuation.h). The tracker (muscle_tracker.h) gives it the accelerations that follow
// a capture; a controller network of acceleration outputs (controller.h) its own.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lib/control/bounded_linear_least_squares.h"
#include "lib/muscle/muscle_actuation.h"
#include "lib/rig/rig.h"

namespace sinew {

class MuscleDrive;
class PhysicsWorld;

// w, 1/(N·m)²: the torque's miss weighed against the effort Σ a².
constexpr double default_torque_weight = 1e8;

// One frame of it.
struct TrackedFrame {
  double needed_torque = 0;  // ‖τ*‖, N·m
  double unmet_torque = 0;   // ‖G·a − τ*‖, N·m: what the muscles could not give
  int saturated = 0;         // muscles at activation 1
  int idle = 0;              // muscles at activation 0
  int object_contacts = 0;   // the hand's contacts with a grasp's object (the tracker's)
};

class StaticOptimization {
 public:
  // `model`: the muscle model the replay drives (its forces make G).
  StaticOptimization(const Rig& rig, MuscleModel model, double torque_weight);
  // The world the replay runs in and the drive whose tensions the muscles pull with; a replay
  // starts here.
  void start(PhysicsWorld& world, const MuscleDrive& drive);
  bool started() const { return world_ != nullptr; }
  const PhysicsWorld& world() const;
  // The activations (`a`, sized: one per rig muscle) for the joint accelerations `qacc`
  // (joint_positions() order) at `time` with the bodies at X_WB. Only the muscles `pulls`
  // marks (#muscles; all where empty) and the drive has not disabled take part; the others
  // get 0. For a model with activation dynamics (native) `a` is then the excitations that reach
  // those activations over the frame (MuscleActuation::drive_for). The solve starts from the
  // previous frame's activations (a replay's first: from 0), which only saves steps
  // (bounded_linear_least_squares.h): the minimum is one point. `extra` (joint_positions()
  // order; empty: none) is torque the muscles give besides what the accelerations need (a grip).
  TrackedFrame solve(const Eigen::VectorXd& qacc, double time,
                     const std::vector<Eigen::Isometry3d>& X_WB, const std::vector<bool>& pulls,
                     Eigen::VectorXd& a, const Eigen::VectorXd& extra = {});

 private:
  std::unique_ptr<MuscleActuation> actuation_;
  Eigen::VectorXd lower_, upper_;  // per joint coordinate, its limits (±infinity for none)
  double torque_weight_;
  PhysicsWorld* world_ = nullptr;
  const MuscleDrive* drive_ = nullptr;
  Eigen::VectorXd previous_;  // the last frame's activations (none at a replay's start)
  // The workspace of solve(), kept from frame to frame so that a frame allocates nothing once
  // the first frames have sized it (a training solves it every frame of every replay).
  struct Workspace {
    Eigen::VectorXd held_qacc, held, ones, full, passive, needed, miss, b, reach_low, reach_high,
        lower, upper, x;
    std::vector<Eigen::Index> held_rows;  // the coordinates held, in order
    std::vector<bool> pulling;
    Eigen::MatrixXd G, A;
    BoundedLinearLeastSquares solver;
  } work_;
};

}  // namespace sinew
