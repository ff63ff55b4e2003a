#include "lib/control/static_optimization.h"

#include <cmath>

#include "lib/control/bounded_least_squares.h"
#include "lib/core/error.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/physics/physics_world.h"

namespace sinew {

StaticOptimization::StaticOptimization(const Rig& rig, MuscleModel model, double torque_weight)
    : paths_(muscle_paths(rig)), model_(model), torque_weight_(torque_weight) {}

void StaticOptimization::start(PhysicsWorld& world, const MuscleDrive& drive) {
  world_ = &world;
  drive_ = &drive;
}

const PhysicsWorld& StaticOptimization::world() const {
  if (!world_) throw Error("the muscles' static optimisation was not started with a world");
  return *world_;
}

TrackedFrame StaticOptimization::solve(const Eigen::VectorXd& qacc, double time,
                                       const std::vector<Eigen::Isometry3d>& X_WB,
                                       const std::vector<bool>& pulls, Eigen::VectorXd& a) const {
  const Eigen::VectorXd needed = world().inverse_dynamics(qacc);
  // G: each muscle's generalised force at activation 1 (one that does not pull: none).
  const Eigen::Index muscles = a.size();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(needed.size(), muscles);
  Eigen::VectorXd tension = Eigen::VectorXd::Zero(muscles), full;
  drive_->tensions(Eigen::VectorXd::Ones(muscles), time, full);
  std::vector<PointForce> forces;
  for (Eigen::Index m = 0; m < muscles; ++m) {
    const bool pulling = pulls.empty() || pulls[static_cast<std::size_t>(m)];
    if (!pulling || drive_->disabled(static_cast<int>(m))) continue;
    tension.setZero();
    tension[m] = full[m];
    muscle_forces(paths_, model_, X_WB, tension, forces);
    G.col(m) = world_->generalized_forces(forces);
  }
  const double w = std::sqrt(torque_weight_);
  const Residual residual = [&G, &needed, w](const Eigen::VectorXd& x) {
    Eigen::VectorXd r(x.size() + needed.size());
    r << x, w * (G * x - needed);
    return r;
  };
  a = bounded_least_squares(residual, Eigen::VectorXd::Zero(muscles),
                            Eigen::VectorXd::Zero(muscles), Eigen::VectorXd::Ones(muscles));
  TrackedFrame frame;
  frame.needed_torque = needed.norm();
  frame.unmet_torque = (G * a - needed).norm();
  for (Eigen::Index m = 0; m < muscles; ++m) {
    frame.saturated += a[m] >= 1;
    frame.idle += a[m] <= 0;
  }
  return frame;
}

}  // namespace sinew
