#pragma once
// The simulation loop: a rig's world driven by muscles over the frames of a clip. Per frame
// it records the state, asks the activation source for the frame's activations, and steps
// the world options().substeps times with the muscle forces recomputed at every step.

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "lib/core/frame_rate.h"
#include "lib/muscle/activation_source.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/muscle/muscle_forces.h"
#include "lib/physics/physics_world.h"

namespace sinew {

// When a simulation has blown up (numerically): beyond these, or at a NaN, the loop stops
// with an Error naming the frame.
struct BlowUpLimits {
  double max_speed = 1000;            // rad/s (m/s) of any joint coordinate
  double max_limit_violation = 0.35;  // rad (m) past a joint limit, about 20°
};

// A force on a body for a while (simulate --push): `force_W` (N, in W) at the centre of mass of
// rig body `body`, or of the object where `body` is kObjectBody, over the steps that begin in
// [time, time + duration) s after the replay's start.
constexpr int kObjectBody = -1;
struct Push {
  int body = kObjectBody;
  double time = 0, duration = 0;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();
};

struct ReplayOptions {
  int frames = 1;  // frames to record, ≥ 1: frame 0 is the start state, then one per 1/frame_rate s
  MuscleModel model = MuscleModel::ViaPoint;
  // X_WB of the kinematic root at every frame (interpolated between frames at each step);
  // empty: the base stays where it is.
  std::vector<Eigen::Isometry3d> base_poses;
  BlowUpLimits limits;
  // The object of a world that has one: where it starts, at rest (nullopt: where it is).
  std::optional<Eigen::Isometry3d> object_start;
  std::vector<Push> pushes;
  // Joints held to a prescribed motion (simulate --hold-capture: a grasp's captured pose held
  // rigidly): before every step, held_joints(elapsed, q, v) gives the joint coordinates and
  // rates (joint_positions() order) at the step's start, `elapsed` s after the replay's, which
  // the world is put at (PhysicsWorld::set_joint_state); the muscles still pull and the object
  // moves as ever. Empty: the joints move by the physics alone.
  std::function<void(double elapsed, Eigen::VectorXd& q, Eigen::VectorXd& v)> held_joints;
  // Called after each frame is recorded with its index and the frame count (a tool's progress
  // line); empty: nothing.
  std::function<void(int frame, int frames)> on_frame;
};

// What a replay recorded, frame by frame (frame f at time `times[f]`).
struct Replay {
  double frame_rate = kDefaultFrameRate;
  std::vector<double> times;  // s: the world's time at the start + frame/frame_rate
  std::vector<std::vector<Eigen::Isometry3d>> X_WB;  // [frame][body]
  std::vector<Eigen::VectorXd> joint_positions;      // [frame], joint_coordinates() order
  std::vector<std::vector<Eigen::Vector3d>>
      tip_W;  // [frame][end effector] in W, Rig::end_effectors order
  std::vector<Eigen::VectorXd>
      activations;                        // [frame] what the muscles got (after noise, disabling)
  std::vector<Eigen::VectorXd> tensions;  // [frame] N, at the frame's start
  std::vector<Eigen::Isometry3d> object_X_WO;  // [frame] the object's pose, where there is one
};

// Runs the world from its current state. The source's activations are shaped by `drive`
// (noise, disabled muscles) and held over each frame; tensions follow at every step (force
// scale curves). A non-finite state, a joint faster than the limit or past its limit by more
// than the bound is an Error naming the frame (from 1); nothing of such a run is returned.
Replay replay(PhysicsWorld& world, ActivationSource& source, MuscleDrive& drive,
              const ReplayOptions& options);

// How far any joint coordinate of `rig` went past its limit over `replay`, at worst (rad or
// m; 0 when every coordinate stayed within its limits, or has none).
double worst_limit_violation(const Rig& rig, const Replay& replay);

// The check replay() makes at every frame, for callers that step a world themselves: an
// Error naming `frame` (numbered from 1, as the outputs number frames) when the world's
// state is not finite or beyond `limits`.
void check_blow_up(const PhysicsWorld& world, const BlowUpLimits& limits, int frame);

}  // namespace sinew
