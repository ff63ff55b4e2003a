#include "lib/muscle/muscle_forces.h"

#include "lib/core/enum_names.h"
#include "lib/muscle/force_scaling.h"
#include "lib/paths/side_sites.h"

namespace sinew {
namespace {

// The thesis model's forces along one strand carrying `tension` (fig. 4.13).
void thesis_strand_forces(const TendonPath& path, const std::vector<Eigen::Isometry3d>& X_WB,
                          double tension, std::vector<PointForce>& forces) {
  Eigen::Vector3d p_preceding_W = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < path.points.size(); ++k) {
    const TendonPoint& point = path.points[k];
    const Eigen::Isometry3d& X = X_WB[point.body];
    const Eigen::Vector3d p_W = X * point.p_BT_B;
    if (!point.kinematic) {
      const Eigen::Vector3d tangent_W =
          k == 0 ? Eigen::Vector3d::Zero() : tangent_to_preceding(p_W, p_preceding_W);
      const Eigen::Vector3d normal_W = X.linear() * point.normal_B;
      forces.push_back({point.body, thesis_locator_force(tension, normal_W, tangent_W), p_W});
    }
    p_preceding_W = p_W;
  }
}

// The via-point models' forces along one strand carrying `tension`: each segment across two
// bodies pulls its ends together; with joint wraps (ViaPoint, Wrapped), a segment wrapped at its
// joint pulls from where it touches the joint's cylinder, on the cylinder's body (joint_wrap.h).
void via_point_strand_forces(const TendonPath& path, const std::vector<Eigen::Isometry3d>& X_WB,
                             double tension, MuscleModel model, std::vector<PointForce>& forces) {
  for (const TendonCrossing& crossing : path.crossings) {
    const TendonPoint& from = path.points[crossing.k - 1];
    const TendonPoint& to = path.points[crossing.k];
    // Between two kinematic bodies (the base's carpals) a pull moves nothing: a third of the
    // whole hand's crossings.
    if (from.kinematic && to.kinematic) continue;
    Eigen::Vector3d p_from_W = X_WB[from.body] * from.p_BT_B;
    Eigen::Vector3d p_to_W = X_WB[to.body] * to.p_BT_B;
    if (crossing.wrap && model == MuscleModel::ViaPoint) {
      const JointWrap& w = *crossing.wrap;
      const Eigen::Isometry3d& X = X_WB[w.frame_body];
      Eigen::Vector3d& p_parent_W = crossing.parent_first ? p_from_W : p_to_W;
      const Eigen::Vector3d& p_child_W = crossing.parent_first ? p_to_W : p_from_W;
      if (const std::optional<Eigen::Vector3d> exit_W = wrap_exit_point(
              p_parent_W, p_child_W, X * w.p_O, X.linear() * w.u, w.radius, w.side)) {
        p_parent_W = *exit_W;
      }
    } else if (crossing.wrap && model == MuscleModel::Wrapped) {
      const JointWrap& w = *crossing.wrap;
      const Eigen::Isometry3d& X = X_WB[w.frame_body];
      if (const std::optional<WrapTangents> tangents =
              wrap_tangents(p_from_W, p_to_W, X * w.p_O, X.linear() * w.u,
                            mujoco_cylinder_radius(w), X.linear() * w.toward_side)) {
        // The pull joins the end off the cylinder's body to its tangent point, on that body.
        if (w.frame_body == from.body) {
          p_from_W = tangents->to;
        } else {
          p_to_W = tangents->from;
        }
      }
    }
    const Eigen::Vector3d pull_W = via_point_pull(tension, p_from_W, p_to_W);
    if (!to.kinematic) forces.push_back({to.body, pull_W, p_to_W});
    if (!from.kinematic) forces.push_back({from.body, -pull_W, p_from_W});
  }
}

const EnumName<MuscleModel> kMuscleModels[] = {{MuscleModel::ViaPoint, "via-point"},
                                               {MuscleModel::Straight, "straight"},
                                               {MuscleModel::Wrapped, "wrapped"},
                                               {MuscleModel::Thesis, "thesis"},
                                               {MuscleModel::Native, "native"}};

}  // namespace

std::string muscle_model_name(MuscleModel model) { return enum_name(kMuscleModels, model); }

std::optional<MuscleModel> parse_muscle_model(const std::string& name) {
  MuscleModel model;
  if (!parse_enum_name(kMuscleModels, name, model)) return std::nullopt;
  return model;
}

void muscle_forces(const MusclePaths& paths, MuscleModel model,
                   const std::vector<Eigen::Isometry3d>& X_WB, const Eigen::VectorXd& tension,
                   std::vector<PointForce>& forces) {
  forces.clear();
  if (model == MuscleModel::Native) return;  // the engine's own
  for (const TendonPath& path : paths.strands) {
    const double t = strand_tension(tension[path.muscle], path.strand_count);
    if (!(t > 0)) continue;  // muscles only pull; also skips NaN
    if (model == MuscleModel::Thesis) {
      thesis_strand_forces(path, X_WB, t, forces);
    } else {
      via_point_strand_forces(path, X_WB, t, model, forces);
    }
  }
}

std::vector<std::string> muscle_model_names() { return enum_names(kMuscleModels); }

MusclePaths model_muscle_paths(const Rig& rig, MuscleModel model) {
  return model == MuscleModel::Wrapped ? wrapped_muscle_paths(rig) : muscle_paths(rig);
}

}  // namespace sinew
