#include "lib/control/static_optimization.h"

#include <cmath>
#include <limits>
#include <vector>

#include "lib/control/bounded_linear_least_squares.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/core/error.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/physics/physics_world.h"

namespace sinew {

namespace {

// A joint this close to a limit (rad or m), or past it, is at it.
constexpr double kAtLimit = 1e-3;

}  // namespace

StaticOptimization::StaticOptimization(const Rig& rig, MuscleModel model, double torque_weight)
    : actuation_(make_muscle_actuation(rig, model)), torque_weight_(torque_weight) {
  coordinate_bounds(rig, joint_coordinates(rig), lower_, upper_);
}

void StaticOptimization::start(PhysicsWorld& world, const MuscleDrive& drive) {
  world_ = &world;
  drive_ = &drive;
  previous_.resize(0);
}

const PhysicsWorld& StaticOptimization::world() const {
  if (!world_) throw Error("the muscles' static optimisation was not started with a world");
  return *world_;
}

TrackedFrame StaticOptimization::solve(const Eigen::VectorXd& qacc, double time,
                                       const std::vector<Eigen::Isometry3d>& X_WB,
                                       const std::vector<bool>& pulls, Eigen::VectorXd& a,
                                       const Eigen::VectorXd& extra) {
  // Per coordinate, the side a limit holds it from: +1 at the lower (the limit pushes up), −1
  // at the upper, 0 where the accelerations press into neither.
  const Eigen::VectorXd q = world().joint_positions();
  Eigen::VectorXd& held_qacc = work_.held_qacc;
  Eigen::VectorXd& held = work_.held;
  held_qacc = qacc;
  held.setZero(qacc.size());
  std::vector<Eigen::Index>& held_rows = work_.held_rows;
  held_rows.clear();
  for (Eigen::Index i = 0; i < qacc.size(); ++i) {
    if (q[i] <= lower_[i] + kAtLimit && qacc[i] < 0) held[i] = 1;
    if (q[i] >= upper_[i] - kAtLimit && qacc[i] > 0) held[i] = -1;
    if (held[i] != 0) {
      held_qacc[i] = 0;
      held_rows.push_back(i);
    }
  }
  // G: each muscle's generalised force per unit activation (one that does not pull: none); the
  // muscles' passive force is given whatever the activations, so the rest is what they need.
  const Eigen::Index muscles = a.size();
  work_.ones.setOnes(muscles);
  drive_->tensions(work_.ones, time, work_.full);
  std::vector<bool>& pulling = work_.pulling;
  pulling.resize(static_cast<std::size_t>(muscles));
  for (Eigen::Index m = 0; m < muscles; ++m) {
    pulling[static_cast<std::size_t>(m)] = (pulls.empty() || pulls[static_cast<std::size_t>(m)]) &&
                                           !drive_->disabled(static_cast<int>(m));
  }
  Eigen::MatrixXd& G = work_.G;
  actuation_->torques(*world_, X_WB, work_.full, pulling, G, work_.passive);
  Eigen::VectorXd& needed = work_.needed;
  needed = world().inverse_dynamics(held_qacc) - work_.passive;
  if (extra.size() > 0) needed += extra;
  // As a bounded linear least-squares problem: min ‖[a; w·(G·a − τ* − s)]‖² over the
  // activations a in [0, 1] and a free slack s_i per held coordinate on the side its limit
  // takes up (≤ 0 at a lower limit, ≥ 0 at an upper), so that the miss there counts one way.
  const Eigen::Index coordinates = needed.size(), slacks = Eigen::Index(held_rows.size());
  const double w = std::sqrt(torque_weight_);
  Eigen::MatrixXd& A = work_.A;
  A.setZero(muscles + coordinates, muscles + slacks);
  A.topLeftCorner(muscles, muscles).setIdentity();
  A.bottomLeftCorner(coordinates, muscles) = w * G;
  Eigen::VectorXd& b = work_.b;
  b.setZero(muscles + coordinates);
  b.tail(coordinates) = w * needed;
  // Each muscle within what it can reach over the frame (all of [0, 1] but under activation
  // dynamics); one that does not pull at none.
  actuation_->activation_range(*world_, world_->options().substeps, work_.reach_low,
                               work_.reach_high);
  Eigen::VectorXd& lower = work_.lower;
  Eigen::VectorXd& upper = work_.upper;
  lower.setZero(muscles + slacks);
  upper.setOnes(muscles + slacks);
  for (Eigen::Index m = 0; m < muscles; ++m) {
    if (!pulling[static_cast<std::size_t>(m)]) continue;
    lower[m] = work_.reach_low[m];
    upper[m] = work_.reach_high[m];
  }
  const double infinity = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < slacks; ++j) {
    const Eigen::Index i = held_rows[static_cast<std::size_t>(j)];
    A(muscles + i, muscles + j) = -w;
    lower[muscles + j] = held[i] > 0 ? -infinity : 0;
    upper[muscles + j] = held[i] > 0 ? 0 : infinity;
  }
  Eigen::VectorXd& x = work_.x;
  x.setZero(muscles + slacks);
  if (previous_.size() == muscles) x.head(muscles) = previous_;
  work_.solver.solve(A, b, lower, upper, x);
  a = x.head(muscles);
  // A state gone to NaN (a replay that blew up, which the training counts as failed) asks for
  // NaN torques: the muscles rest rather than pass NaN on to the activations' outputs.
  if (!a.allFinite()) a.setZero();
  previous_ = a;
  TrackedFrame frame;
  frame.needed_torque = needed.norm();
  // The torque the muscles miss: at a held coordinate, only what pulls it off its limit (the
  // limit adds any force that presses it on).
  Eigen::VectorXd& miss = work_.miss;
  miss.noalias() = G * a;
  miss -= needed;
  for (Eigen::Index i = 0; i < miss.size(); ++i) {
    if (held[i] * miss[i] < 0) miss[i] = 0;
  }
  frame.unmet_torque = miss.norm();
  for (Eigen::Index m = 0; m < muscles; ++m) {
    frame.saturated += a[m] >= 1;
    frame.idle += a[m] <= 0;
  }
  // What drives the muscles to those activations over the frame (the native model's excitations).
  actuation_->drive_for(*world_, world_->options().substeps, a);
  return frame;
}

}  // namespace sinew
