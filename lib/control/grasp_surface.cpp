#include "lib/control/grasp_surface.h"

#include <Eigen/Cholesky>

#include "lib/core/enum_names.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

constexpr EnumName<GraspTargets> kTargetNames[] = {{GraspTargets::Capture, "capture"},
                                                   {GraspTargets::Surface, "surface"}};

// A contact counts as too deep past this much beyond `depth` (m): the solve's tolerance.
constexpr double kTolerance = 2e-4;

// The fingers' contacts with the object deeper than `depth` at joint coordinates q (the base
// at X_W_root, the object at X_WO), as rows n·J_p (J_pᵀn: the generalised force of a unit push
// along n) and right-hand sides d + depth. A contact on a body no joint moves has no row.
void deep_contacts(PhysicsWorld& world, const Eigen::Isometry3d& X_W_root, const Eigen::VectorXd& q,
                   const Eigen::Isometry3d& X_WO, double depth, Eigen::MatrixXd& rows,
                   Eigen::VectorXd& sides) {
  world.set_joint_positions(q);
  world.set_base_pose(X_W_root);
  world.set_object_pose(X_WO);
  std::vector<Eigen::VectorXd> found;
  std::vector<double> side;
  for (const ObjectContact& contact : world.object_contacts()) {
    if (contact.distance >= -depth - kTolerance) continue;
    Eigen::VectorXd row = world.generalized_forces({{contact.body, contact.normal_W, contact.p_W}});
    if (row.isZero()) continue;
    found.push_back(std::move(row));
    side.push_back(contact.distance + depth);
  }
  rows.resize(static_cast<Eigen::Index>(found.size()), q.size());
  sides.resize(rows.rows());
  for (Eigen::Index r = 0; r < rows.rows(); ++r) {
    rows.row(r) = found[static_cast<std::size_t>(r)].transpose();
    sides[r] = side[static_cast<std::size_t>(r)];
  }
}

}  // namespace

std::string grasp_targets_name(GraspTargets targets) { return enum_name(kTargetNames, targets); }
bool parse_grasp_targets(const std::string& text, GraspTargets& targets) {
  return parse_enum_name(kTargetNames, text, targets);
}
std::vector<std::string> grasp_targets_names() { return enum_names(kTargetNames); }

std::vector<IkFrame> fit_onto_object_surface(const Rig& rig, const PhysicsOptions& physics,
                                             const std::vector<IkFrame>& fit,
                                             const std::vector<Eigen::Isometry3d>& object_poses,
                                             const SurfaceSettings& settings) {
  if (!rig.object) throw Error("the rig has no object to fit the grasp onto");
  if (object_poses.size() != fit.size())
    throw Error("the object has " + std::to_string(object_poses.size()) + " poses for " +
                std::to_string(fit.size()) + " frames");
  PhysicsOptions options = physics;
  options.model_contacts = true;
  options.model_muscles = false;
  const std::unique_ptr<PhysicsWorld> world = make_physics_world(rig, options);
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  Eigen::VectorXd lower, upper;
  coordinate_bounds(rig, coordinates, lower, upper);

  std::vector<IkFrame> moved = fit;
  for (std::size_t f = 0; f < fit.size(); ++f) {
    IkFrame& frame = moved[f];
    if (!frame.X_W_root)
      throw Error(
          "the hand's base does not follow the motion (a fixed --base, or a root that is not "
          "kinematic): the surface fit needs the hand where the replay holds it");
    Eigen::VectorXd q = fitted_coordinates(rig, frame);
    Eigen::MatrixXd A;
    Eigen::VectorXd b;
    for (int round = 0; round < settings.iterations; ++round) {
      deep_contacts(*world, *frame.X_W_root, q, object_poses[f], settings.depth, A, b);
      if (A.rows() == 0) break;
      Eigen::MatrixXd normal = A.transpose() * A;
      normal.diagonal().array() += settings.damping;
      q = (q + normal.ldlt().solve(A.transpose() * b)).cwiseMax(lower).cwiseMin(upper);
    }
    for (std::size_t i = 0; i < coordinates.size(); ++i)
      frame.q[coordinates[i].joint][coordinates[i].axis] = q[static_cast<Eigen::Index>(i)];
  }
  return moved;
}

}  // namespace sinew
