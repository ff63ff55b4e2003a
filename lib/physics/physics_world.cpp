#include "lib/physics/physics_world.h"

#include "lib/core/enum_names.h"
#include "lib/geometry/ray_hull.h"

namespace sinew {
namespace {

const EnumName<Constraints> kConstraints[] = {{Constraints::Sinew, "sinew"},
                                              {Constraints::MuJoCo, "mujoco"}};

}  // namespace

std::string constraints_name(Constraints constraints) {
  return enum_name(kConstraints, constraints);
}

bool parse_constraints(const std::string& text, Constraints& constraints) {
  return parse_enum_name(kConstraints, text, constraints);
}

std::vector<std::string> constraints_names() { return enum_names(kConstraints); }

void check_physics_options(const PhysicsOptions& options) {
  if (!(options.rate() > 0)) throw Error("the frame rate must be positive");
  if (options.substeps < 1) throw Error("the substeps per frame must be at least 1");
  if (!(options.armature >= 0)) throw Error("the armature must not be negative");
}

std::vector<JointCoordinate> joint_coordinates(const Rig& rig) {
  return axis_coordinates(rig.joints);
}

std::vector<JointCoordinate> axis_coordinates(const std::vector<Joint>& joints) {
  std::vector<JointCoordinate> coordinates;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    for (std::size_t a = 0; a < joints[j].axes.size(); ++a) {
      coordinates.push_back({static_cast<int>(j), static_cast<int>(a)});
    }
  }
  return coordinates;
}

std::string coordinate_name(const Rig& rig, const JointCoordinate& coordinate) {
  const Joint& joint = rig.joints[coordinate.joint];
  return joint.name + "." + joint.axes[coordinate.axis].name;
}

std::optional<RayHit> PhysicsWorld::cast_ray(const Eigen::Vector3d& origin_W,
                                             const Eigen::Vector3d& direction_W,
                                             int exclude_body) const {
  std::vector<Eigen::Isometry3d> X_WB;
  body_poses(X_WB);
  std::optional<RayHit> nearest;
  for (std::size_t b = 0; b < X_WB.size(); ++b) {
    if (static_cast<int>(b) == exclude_body) continue;
    const Eigen::Isometry3d X_BW = X_WB[b].inverse();
    const std::optional<double> t =
        ray_hull_hit(rig_.bodies[b].hull, X_BW * origin_W, X_BW.linear() * direction_W);
    if (t && (!nearest || *t < nearest->distance))
      nearest = RayHit{static_cast<int>(b), *t, origin_W + *t * direction_W};
  }
  return nearest;
}

}  // namespace sinew
