#pragma once
// The physics engine as the muscle model, the simulation loop and the trainer see it: the
// few high-level calls the thesis used of PhysX (§4.2): build a world from a rig, read body
// poses and joint coordinates, move kinematic bodies, apply a force at a point, step, cast a
// ray. One backend implements it (MuJoCo, lib/physics/mujoco_world.cpp); nothing outside the
// backend's files sees the engine, so a second engine can be added behind this interface.
//
// Frames and units: SI (m, kg, s, rad, N). W is the rig's world frame (the frame of its rest
// pose); X_WB is the pose of body B in W. Bodies are numbered as in Rig::bodies.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/core/frame_rate.h"
#include "lib/physics/point_force.h"
#include "lib/rig/rig.h"

namespace sinew {

enum class Integrator {
  Euler,     // semi-implicit Euler; joint damping integrated implicitly
  Implicit,  // implicit in velocity (damping and velocity-dependent forces)
};

// How the engine holds joint limits (and any other constraint).
enum class Constraints {
  // sinew's: near-hard limits (lib/physics/mjcf.h, kLimitSoftness) solved by projected
  // Gauss-Seidel, so that a light phalanx pulled by a tendon stays within its limits.
  Sinew,
  // MuJoCo's own defaults, as a model that sets none has them (MyoHand): Newton's solver, soft
  // limits (solref 0.02 1, solimp 0.9 0.95 0.001).
  MuJoCo,
};

// "sinew" or "mujoco", as options spell them, and back (false for another name).
std::string constraints_name(Constraints constraints);
bool parse_constraints(const std::string& text, Constraints& constraints);
std::vector<std::string> constraints_names();  // every name, for an option's choices

// The defaults are tuned on the forefinger sample: 8 steps of 4.2 ms per frame of a 30 fps
// clip hold its joint limits under full muscle force, fast enough to train on
// (docs/decisions/physics-defaults.md has what was measured).
struct PhysicsOptions {
  // Motion frames per second; empty: the motion's, where the caller has one (simulate), else
  // kDefaultFrameRate (rate()).
  std::optional<double> frame_rate;
  int substeps = 8;     // physics steps per motion frame
  bool gravity = true;  // Rig::gravity, or none
  // Contacts between the bones of a finger that are not joined to each other (a distal
  // phalanx folding onto the metacarpal, fig. 6.21). Bones joined by a joint never collide.
  bool collisions = false;
  Integrator integrator = Integrator::Euler;
  // Added to the inertia of every joint coordinate, kg·m² (rotations) or kg (translations).
  // A phalanx weighs a few grams (about 4e-7 kg·m² about the DIP); at a 4 ms step its joint
  // damping, which the engine integrates implicitly, would otherwise swamp the limit
  // constraints (they hold only while damping·step ≪ inertia). Motion stays damping-
  // dominated: the added inertial lag, armature/damping, is 15 ms at the rig defaults.
  double armature = 3e-4;
  // The rig's MJCF muscles (Muscle::model) as the engine's own actuators: the native muscle
  // model, where the engine computes their paths, activation dynamics and forces, and the
  // muscles are driven by excitations (set_excitations). Off: the world has no actuators.
  bool model_muscles = false;
  // The rig's contact shapes (Rig::contacts: the model's skin, the object's parts, the table)
  // colliding as the model has them (contype, conaffinity, friction, solref, solimp), and its
  // object (Rig::object) a free body in the world. Off: neither is in the world.
  bool model_contacts = false;
  Constraints constraints = Constraints::Sinew;

  double rate() const { return frame_rate.value_or(kDefaultFrameRate); }  // frames per second
  double time_step() const { return 1.0 / (rate() * substeps); }          // s
};

// The options a world may be built with: a non-positive frame rate or substep count, or a
// negative armature, is an Error naming the option.
void check_physics_options(const PhysicsOptions& options);

// One degree of freedom of the rig, in the order joint_positions() lists them: the rig's
// joints in order, each joint's axes in order, fixed joints contributing none.
struct JointCoordinate {
  int joint = 0;  // index into Rig::joints
  int axis = 0;   // index into Joint::axes
};
std::vector<JointCoordinate> joint_coordinates(const Rig& rig);
// The same over any list of joints (Rig::base_joints: `joint` indexes that list).
std::vector<JointCoordinate> axis_coordinates(const std::vector<Joint>& joints);
// "MCPJnt.flexion": the joint's name, a dot, the axis's name.
std::string coordinate_name(const Rig& rig, const JointCoordinate& coordinate);

struct RayHit {
  int body = -1;            // the body hit, Rig::bodies index
  double distance = 0;      // m along the (unit) direction
  Eigen::Vector3d point_W;  // where, in W
};

// A contact between a rig body and the object (PhysicsWorld::object_contacts).
struct ObjectContact {
  int body = 0;                                         // the rig body, Rig::bodies index
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();        // the contact point, in W
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  // unit, from the body into the object
};

// The full dynamic state of a world, to return to it later (the trainer starts every
// individual from the same state). Opaque: only the world that saved it reads it.
struct WorldState {
  std::vector<double> values;
};

class PhysicsWorld {
 public:
  virtual ~PhysicsWorld() = default;

  const Rig& rig() const { return rig_; }
  const PhysicsOptions& options() const { return options_; }

  // Time since the world was built (or of the restored state), s.
  virtual double time() const = 0;

  // X_WB of body `body` at the current state.
  virtual Eigen::Isometry3d body_pose(int body) const = 0;
  // X_WB of every body, in Rig::bodies order, into `X_WB` (sized to the body count).
  virtual void body_poses(std::vector<Eigen::Isometry3d>& X_WB) const = 0;
  // Joint coordinates (rad or m, 0 at the rest pose) and their rates (rad/s or m/s), one per
  // joint_coordinates(rig()) entry, in that order.
  virtual Eigen::VectorXd joint_positions() const = 0;
  virtual Eigen::VectorXd joint_velocities() const = 0;
  // Kinetic energy plus the potential energy of gravity and of the joint springs, J.
  virtual double mechanical_energy() const = 0;

  // Puts the joint coordinates (joint_positions() order) at `q`, every rate at 0: the world
  // at rest in that pose. A `q` of another size is an Error.
  virtual void set_joint_positions(const Eigen::VectorXd& q) = 0;
  // Puts the joint coordinates at `q` and their rates at `v` (joint_positions() order), the
  // rest of the state (the base, the object, the muscles' activations) as it is: a joint held
  // to a prescribed motion. Sizes other than the coordinates' are an Error.
  virtual void set_joint_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) = 0;

  // Moves the kinematic base: the root body, when kinematic, to X_WB (the bodies welded to
  // it follow), at once: body_pose() sees it, and so does the next step. A root that is not
  // kinematic is an Error. In a world with model contacts the base is a body welded to where it
  // is put (a stiff weld constraint to a mocap target: a mocap body has no velocity, so its
  // contacts have no friction to carry an object with): BaseMove::Drive then only moves the
  // target, which the base reaches over the next steps, moving as a body does.
  enum class BaseMove { Place, Drive };
  virtual void set_base_pose(const Eigen::Isometry3d& X_WB, BaseMove move = BaseMove::Place) = 0;

  // Applies `force_W` (N, in W) at the point `p_W` (m, in W) of body `body` during the next
  // step only; forces on one body add up. Kinematic bodies ignore forces.
  virtual void apply_force(int body, const Eigen::Vector3d& force_W,
                           const Eigen::Vector3d& p_W) = 0;
  // apply_force for each of `forces`, in one call (the muscle models give dozens per step).
  virtual void apply_forces(const std::vector<PointForce>& forces) = 0;

  // Advances time by options().time_step(), then forgets the applied forces.
  virtual void step() = 0;

  // The generalised forces (N·m or N, joint_positions() order) that `forces` would exert on
  // the joint coordinates at the current state, without applying them.
  virtual Eigen::VectorXd generalized_forces(const std::vector<PointForce>& forces) const = 0;
  // Inverse dynamics at the current state (positions, rates, the base where it is): the
  // generalised forces (joint_positions() order) the joints need for the accelerations
  // `qacc`, given gravity, the springs, damping and armature, and the constraint forces of
  // the couplings that those accelerations call for (MuJoCo's mj_inverse), as if the joints
  // had no limits: at a limit, what the limit holds is the caller's to judge (a joint pressed
  // into it needs no torque to stay, whatever its penetration). A `qacc` of another size is
  // an Error.
  virtual Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& qacc) const = 0;

  // The nearest body surface (a body's hull, Body::hull, at its current pose) along the ray
  // from `origin_W` in the unit direction `direction_W`, ignoring body `exclude_body` (−1:
  // none); nullopt when nothing is hit. The rig's own geometry, not the engine's: a world whose
  // bones collide with nothing need not give the engine their shapes.
  std::optional<RayHit> cast_ray(const Eigen::Vector3d& origin_W,
                                 const Eigen::Vector3d& direction_W, int exclude_body = -1) const;

  // The rig's MJCF muscles, in a world built with PhysicsOptions::model_muscles (else a muscle
  // has none of this: its excitation is ignored, its activation and forces are 0). Vectors are
  // in Rig::muscles order.
  // Every muscle's excitation (MuJoCo's ctrl, in [0, 1]), held until set again.
  virtual void set_excitations(const Eigen::VectorXd& u) = 0;
  // Every muscle's activation (MuJoCo's act), which follows its excitation through the
  // first-order activation dynamics.
  virtual Eigen::VectorXd muscle_activations() const = 0;
  // At the current state: the generalised forces (joint_positions() order) of each muscle per
  // unit activation (a column each: its moment arms times its force-length-velocity gain at
  // its length and velocity now), and of all the muscles at activation 0 (the passive force).
  virtual void muscle_torques(Eigen::MatrixXd& per_activation, Eigen::VectorXd& passive) const = 0;
  // The least and the most activation each muscle can have on average over the next `steps`
  // physics steps (its excitation held at 0, or at 1, from its activation now); [0, 1] for a
  // muscle without activation dynamics.
  virtual void activation_range(int steps, Eigen::VectorXd& lower,
                                Eigen::VectorXd& upper) const = 0;
  // The excitations which, held over the next `steps` physics steps, give each muscle the
  // activation `a` on average over those steps (the activation dynamics inverted, as OpenSim's
  // CMC does), each the nearest in [0, 1] where `a` is out of reach.
  virtual Eigen::VectorXd excitations_for(const Eigen::VectorXd& a, int steps) const = 0;

  // The rig's object (Rig::object), in a world built with PhysicsOptions::model_contacts (else
  // there is none: has_object() is false and the others are an Error).
  virtual bool has_object() const = 0;
  // X_WO of the object's frame O now, and its linear velocity (m/s, of O's origin, in W).
  virtual Eigen::Isometry3d object_pose() const = 0;
  virtual Eigen::Vector3d object_velocity() const = 0;
  // Puts the object at X_WO, at rest.
  virtual void set_object_pose(const Eigen::Isometry3d& X_WO) = 0;
  // apply_force on the object: `force_W` at the point `p_W`, during the next step only.
  virtual void apply_object_force(const Eigen::Vector3d& force_W, const Eigen::Vector3d& p_W) = 0;
  // The contacts between the rig's bodies and the object at the current state (MuJoCo's, within
  // the geoms' margins); none without an object.
  virtual std::vector<ObjectContact> object_contacts() const = 0;
  // The generalised forces (joint_positions() order) the contacts exerted on the joint
  // coordinates in the last step (0 before the first, or without model contacts).
  virtual Eigen::VectorXd contact_forces() const = 0;

  virtual WorldState save_state() const = 0;
  virtual void restore_state(const WorldState& state) = 0;

 protected:
  PhysicsWorld(const Rig& rig, const PhysicsOptions& options) : rig_(rig), options_(options) {}

 private:
  Rig rig_;
  PhysicsOptions options_;
};

// A world for `rig` on the default (and at present only) backend, MuJoCo, at the rig's rest
// pose and at rest. Throws Error when the engine rejects the rig or the options are invalid.
std::unique_ptr<PhysicsWorld> make_physics_world(const Rig& rig, const PhysicsOptions& options);

}  // namespace sinew
