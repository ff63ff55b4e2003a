#pragma once
// How the muscles move the bones, as the replay and the tracker see them, whichever muscle model
// it is (../DESIGN "MyoHand's own muscles"): each step the muscles are driven, and at any state
// the tracker asks what torque a unit of each muscle's activation gives. sinew's own models
// (thesis, via-point, straight, wrapped) compute point forces from the bodies' poses and the
// tensions a·F; the native model hands each muscle's excitation to the physics engine, which
// computes the MJCF muscle's path, activation dynamics and force.

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lib/muscle/muscle_drive.h"
#include "lib/muscle/muscle_forces.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/rig.h"

namespace sinew {

class MuscleActuation {
 public:
  virtual ~MuscleActuation() = default;
  // Drives the muscles for the next physics step of `world`, the bodies at X_WB: `a` the
  // activations the muscles get (for the native model the excitations), `tension` their
  // tensions a·F (N; sinew's models pull with these).
  virtual void actuate(PhysicsWorld& world, const std::vector<Eigen::Isometry3d>& X_WB,
                       const Eigen::VectorXd& a, const Eigen::VectorXd& tension) = 0;
  // At the current state of `world`: column m of `per_activation` the generalised forces
  // (joint_positions() order) of muscle m at activation 1 (a tension of full[m] for sinew's
  // models), for the muscles `pulling` marks (the others: 0); `passive` what the muscles give at
  // activation 0.
  virtual void torques(const PhysicsWorld& world, const std::vector<Eigen::Isometry3d>& X_WB,
                       const Eigen::VectorXd& full, const std::vector<bool>& pulling,
                       Eigen::MatrixXd& per_activation, Eigen::VectorXd& passive) const = 0;
  // The activations (Rig::muscles order) each muscle can have on average over the next `steps`
  // steps from the state of `world`, from `lower` to `upper`: [0, 1] where activation follows
  // the drive at once, narrower under activation dynamics (a muscle cannot let go at once).
  virtual void activation_range(const PhysicsWorld& world, int steps, Eigen::VectorXd& lower,
                                Eigen::VectorXd& upper) const = 0;
  // What the muscles are to be driven with over the next `steps` steps to have activations `a`
  // (in place): `a` itself where activation follows the drive at once (sinew's models), the
  // excitations through the inverted activation dynamics for the native model.
  virtual void drive_for(const PhysicsWorld& world, int steps, Eigen::VectorXd& a) const = 0;
};

// The physics options of a world that `model` drives: `physics` with the rig's MJCF muscles as
// the engine's actuators for the native model (PhysicsOptions::model_muscles), without for the
// others.
PhysicsOptions physics_for_model(PhysicsOptions physics, MuscleModel model);

// The actuation of `model` on `rig`. The native model on a rig without MJCF muscles
// (Muscle::model) is an Error.
std::unique_ptr<MuscleActuation> make_muscle_actuation(const Rig& rig, MuscleModel model);

// An Error unless every muscle of `rig` is an MJCF muscle (Muscle::model), which the native model
// needs: the message says what the rig has instead.
void check_model_muscles(const Rig& rig);

// An Error where `drive` changes the muscles' forces (--force, --force-scale, force scale
// curves), which the native model cannot: it pulls with the MJCF muscles' own forces (rig-import
// mjcf --force and --force-scale set them in the rig).
void check_native_drive(const MuscleDriveSettings& drive, bool force_scale_curves);

}  // namespace sinew
