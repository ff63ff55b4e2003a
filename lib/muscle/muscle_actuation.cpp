#include "lib/muscle/muscle_actuation.h"

#include "lib/core/error.h"

namespace sinew {
namespace {

// sinew's own models: point forces along the rig's muscle paths.
class PathActuation final : public MuscleActuation {
 public:
  PathActuation(const Rig& rig, MuscleModel model)
      : paths_(model_muscle_paths(rig, model)), model_(model) {}

  void actuate(PhysicsWorld& world, const std::vector<Eigen::Isometry3d>& X_WB,
               const Eigen::VectorXd& /*a*/, const Eigen::VectorXd& tension) override {
    muscle_forces(paths_, model_, X_WB, tension, forces_);
    world.apply_forces(forces_);
  }

  void torques(const PhysicsWorld& world, const std::vector<Eigen::Isometry3d>& X_WB,
               const Eigen::VectorXd& full, const std::vector<bool>& pulling,
               Eigen::MatrixXd& per_activation, Eigen::VectorXd& passive) const override {
    const Eigen::Index muscles = full.size();
    const Eigen::Index coordinates = static_cast<Eigen::Index>(world.joint_positions().size());
    per_activation.setZero(coordinates, muscles);
    passive.setZero(coordinates);
    Eigen::VectorXd tension = Eigen::VectorXd::Zero(muscles);
    std::vector<PointForce> forces;
    for (Eigen::Index m = 0; m < muscles; ++m) {
      if (!pulling[static_cast<std::size_t>(m)]) continue;
      tension.setZero();
      tension[m] = full[m];
      muscle_forces(paths_, model_, X_WB, tension, forces);
      per_activation.col(m) = world.generalized_forces(forces);
    }
  }

  void activation_range(const PhysicsWorld& world, int /*steps*/, Eigen::VectorXd& lower,
                        Eigen::VectorXd& upper) const override {
    lower.setZero(static_cast<Eigen::Index>(world.rig().muscles.size()));
    upper.setOnes(lower.size());
  }

  void drive_for(const PhysicsWorld& /*world*/, int /*steps*/,
                 Eigen::VectorXd& /*a*/) const override {}

 private:
  MusclePaths paths_;
  MuscleModel model_;
  std::vector<PointForce> forces_;
};

// A world without the rig's MJCF muscles would take the excitations and move nothing.
void check_engine_muscles(const PhysicsWorld& world) {
  if (!world.options().model_muscles)
    throw Error(
        "the native muscle model needs a world built with the rig's MJCF muscles "
        "(PhysicsOptions::model_muscles)");
}

// The native model: the engine's own muscles, driven by excitations.
class EngineActuation final : public MuscleActuation {
 public:
  void actuate(PhysicsWorld& world, const std::vector<Eigen::Isometry3d>& /*X_WB*/,
               const Eigen::VectorXd& a, const Eigen::VectorXd& /*tension*/) override {
    check_engine_muscles(world);
    world.set_excitations(a);
  }

  void torques(const PhysicsWorld& world, const std::vector<Eigen::Isometry3d>& /*X_WB*/,
               const Eigen::VectorXd& /*full*/, const std::vector<bool>& pulling,
               Eigen::MatrixXd& per_activation, Eigen::VectorXd& passive) const override {
    check_engine_muscles(world);
    world.muscle_torques(per_activation, passive);
    for (std::size_t m = 0; m < pulling.size(); ++m) {
      if (!pulling[m]) per_activation.col(static_cast<Eigen::Index>(m)).setZero();
    }
  }

  void activation_range(const PhysicsWorld& world, int steps, Eigen::VectorXd& lower,
                        Eigen::VectorXd& upper) const override {
    world.activation_range(steps, lower, upper);
  }

  void drive_for(const PhysicsWorld& world, int steps, Eigen::VectorXd& a) const override {
    a = world.excitations_for(a, steps);
  }
};

}  // namespace

void check_model_muscles(const Rig& rig) {
  if (rig.muscles.empty())
    throw Error("the native muscle model needs the MJCF model's muscles, and the rig has none");
  for (const Muscle& muscle : rig.muscles) {
    if (!muscle.model) {
      throw Error(
          "the native muscle model needs the MJCF model's own muscles (<muscle> "
          "actuators, kept by rig-import mjcf), and the rig's muscle " +
          muscle.name + " is not one (a thesis muscle, or an MJCF motor or general actuator)");
    }
  }
}

void check_native_drive(const MuscleDriveSettings& drive, bool force_scale_curves) {
  if (drive.force || !drive.forces.empty() || drive.force_scale != 1 ||
      !drive.force_scales.empty() || force_scale_curves || !drive.force_scale_curves.empty()) {
    throw Error(
        "--force, --force-scale, --force-scale-curves: the native muscle model pulls with the MJCF "
        "muscles' own forces, which MuJoCo scales by nothing else (rig-import mjcf --force and "
        "--force-scale set them in the rig)");
  }
}

PhysicsOptions physics_for_model(PhysicsOptions physics, MuscleModel model) {
  physics.model_muscles = model == MuscleModel::Native;
  return physics;
}

std::unique_ptr<MuscleActuation> make_muscle_actuation(const Rig& rig, MuscleModel model) {
  if (model != MuscleModel::Native) return std::make_unique<PathActuation>(rig, model);
  check_model_muscles(rig);
  return std::make_unique<EngineActuation>();
}

}  // namespace sinew
