#include "lib/rig/rig_builder.h"

#include <cmath>
#include <map>

#include "lib/geometry/ray_hull.h"
#include "lib/rig/finger_joints.h"
#include "lib/rig/joint_tree.h"

namespace sinew {
namespace {

constexpr double kPi = 3.14159265358979323846;

// X_WJ of a joint record: the nearest rotation to the matrix's axes, its origin in metres.
Eigen::Isometry3d joint_frame(const JointRecord& record, double metres_per_unit) {
  double scale = 0;
  Eigen::Isometry3d X = isometry_from_maya(record.matrix, &scale);
  Eigen::Matrix3d axes;
  for (int axis = 0; axis < 3; ++axis) axes.col(axis) = maya_axis(record.matrix, axis);
  if (!(std::abs(axes.determinant()) > 1e-6 * scale * scale * scale)) {
    throw Error(record.source, "joint '" + record.name + "': the matrix's axes span no frame");
  }
  X.translation() *= metres_per_unit;
  return X;
}

std::string joint_list(const Rig& rig) {
  std::string names;
  for (const Joint& joint : rig.joints) names += (names.empty() ? "" : ", ") + joint.name;
  return names;
}

// The axes of `type` with the defaults: springs on rotations, eq. 4.1–4.4 by role, d6jnt
// translations locked.
std::vector<JointAxis> default_axes(JointType type, FingerJoint role,
                                    const RigBuildOptions& options) {
  std::vector<JointAxis> axes = joint_type_axes(type);
  for (JointAxis& axis : axes) {
    if (axis.kind == JointAxis::Kind::Translation) {
      axis.limited = true;  // lower = upper = 0: locked
      continue;
    }
    axis.stiffness = options.stiffness;
    axis.damping = options.damping;
    if (std::optional<AngleRange> range = anatomical_range(role, axis.name)) {
      axis.limited = true;
      axis.lower = range->lower;
      axis.upper = range->upper;
    }
  }
  return axes;
}

void apply_setting(Joint& joint, const JointSetting& setting) {
  if (joint.axes.empty()) {
    throw Error(setting.source,
                "joint '" + joint.name + "' is a fixjnt: it has no axes to limit or spring");
  }
  if (setting.kind == JointSetting::Kind::Stiffness ||
      setting.kind == JointSetting::Kind::Damping) {
    for (JointAxis& axis : joint.axes) {
      if (axis.kind != JointAxis::Kind::Rotation) continue;
      (setting.kind == JointSetting::Kind::Stiffness ? axis.stiffness : axis.damping) =
          setting.value;
    }
    return;
  }
  std::string names;
  for (JointAxis& axis : joint.axes) {
    names += (names.empty() ? "" : ", ") + axis.name;
    if (axis.name != setting.axis) continue;
    axis.limited = setting.kind == JointSetting::Kind::Range;
    double scale = axis.kind == JointAxis::Kind::Rotation ? kPi / 180 : 1;  // degrees; metres
    axis.lower = axis.limited ? setting.lower * scale : 0;
    axis.upper = axis.limited ? setting.upper * scale : 0;
    if (axis.limited && axis.lower == axis.upper && axis.lower != 0) {
      throw Error(setting.source,
                  joint.name + "." + axis.name +
                      ": a range of one value other than 0 would hold the joint away from its rest "
                      "pose; 0:0 locks it at rest");
    }
    return;
  }
  throw Error(setting.source, "joint '" + joint.name + "' has no axis '" + setting.axis +
                                  "' (its axes: " + names + ")");
}

bool locked(const JointAxis& axis) { return axis.limited && axis.lower == 0 && axis.upper == 0; }

const JointAxis* find_axis(const Joint& joint, const std::string& name) {
  for (const JointAxis& axis : joint.axes) {
    if (axis.name == name) return &axis;
  }
  return nullptr;
}

// Eq. 4.7 for every DIP whose nearest moving joint towards the root is a PIP.
std::vector<JointCoupling> dip_pip_couplings(const Rig& rig,
                                             const std::map<std::string, FingerJoint>& roles) {
  std::vector<JointCoupling> couplings;
  for (const Joint& dip : rig.joints) {
    if (roles.at(dip.name) != FingerJoint::DIP || !find_axis(dip, "flexion")) continue;
    const Joint* above = rig.joint_to(dip.parent);
    while (above && above->axes.empty()) above = rig.joint_to(above->parent);
    if (!above || roles.at(above->name) != FingerJoint::PIP || !find_axis(*above, "flexion"))
      continue;
    JointCoupling coupling;
    coupling.joint = dip.name;
    coupling.axis = "flexion";
    coupling.reference_joint = above->name;
    coupling.reference_axis = "flexion";
    coupling.ratio = dip_per_pip_flexion();
    couplings.push_back(coupling);
  }
  if (couplings.empty())
    throw Error("the DIP-PIP coupling: no DIP joint has a PIP joint next to it towards the root");
  return couplings;
}

MuscleLocator place_locator(const Body& body, const LocatorRecord& record, const std::string& group,
                            const RigBuildOptions& options) {
  Eigen::Isometry3d X_BW = body.X_WB.inverse();
  Eigen::Vector3d p_WF = maya_translation(record.matrix) * options.metres_per_unit;  // the foot F_p
  Eigen::Vector3d y_B = X_BW.linear() * maya_axis(record.matrix, 1);
  MuscleLocator locator;
  locator.body = body.name;
  try {
    HullLocator on_hull = project_locator_onto_hull(
        body.hull, X_BW * p_WF, y_B, options.locator_tolerance * hull_size(body.hull));
    locator.p_BL_B = on_hull.point;
    locator.normal_B = on_hull.normal;
  } catch (const Error& e) {
    throw Error(record.source, "locator order=" + std::to_string(record.order) + " of '" + group +
                                   "' on '" + body.name + "': " + e.what());
  }
  locator.height =
      record.height ? *record.height * options.metres_per_unit : options.default_height;
  return locator;
}

std::vector<Muscle> build_muscles(const Rig& rig, const std::vector<MuscleGroupRecord>& groups,
                                  const RigBuildOptions& options) {
  std::map<std::string, double> forces;
  for (const MuscleForce& force : options.forces) {
    bool known = false;
    for (const MuscleGroupRecord& group : groups) known = known || group.id == force.group;
    if (!known) throw Error(force.source, "unknown muscle group '" + force.group + "'");
    if (!(force.newtons >= 0))
      throw Error(force.source, force.group + ": a force must not be negative");
    forces[force.group] = force.newtons;
  }
  std::map<std::string, double> scales;
  for (const auto& [name, factor] : options.force_scales) {
    bool known = false;
    for (const MuscleGroupRecord& group : groups) known = known || group.id == name;
    if (!known) throw Error(options.force_scales_source, "unknown muscle group '" + name + "'");
    scales[name] = factor;
  }
  std::vector<Muscle> muscles;
  for (const MuscleGroupRecord& group : groups) {
    Muscle muscle;
    muscle.name = group.id;
    muscle.max_force = (forces.count(group.id) ? forces[group.id] : options.default_force) *
                       options.force_scale * (scales.count(group.id) ? scales[group.id] : 1.0);
    for (const MuscleStrandRecord& strand_record : group.strands) {
      std::vector<MuscleLocator> strand;
      for (const LocatorRecord& record : strand_record.locators) {
        const Body* body = rig.find_body(record.segment);
        if (!body)
          throw Error(record.segment_source, "segment: unknown body '" + record.segment + "'");
        strand.push_back(place_locator(*body, record, group.id, options));
      }
      muscle.strands.push_back(std::move(strand));
    }
    muscles.push_back(std::move(muscle));
  }
  return muscles;
}

}  // namespace

Rig build_rig(const std::vector<BoneHull>& hulls, const std::vector<JointRecord>& joints,
              const std::vector<MuscleGroupRecord>& muscles,
              const std::optional<EndEffectorRecord>& end_effector,
              const RigBuildOptions& options) {
  if (hulls.empty()) throw Error("no hulls: a rig needs at least one body");
  std::vector<std::array<int, 2>> actors = joint_actors(hulls, joints);
  int root = -1;
  if (!options.root.empty()) {
    root = hull_index(hulls, options.root);
    if (root < 0) throw Error("the root: unknown body '" + options.root + "'");
  } else if (end_effector) {
    root = root_from_end_effector(hulls, joints, actors, *end_effector);
  } else if (hulls.size() == 1) {
    root = 0;
  } else {
    throw Error("cannot tell the root body: name it, or give an end-effector file");
  }
  JointTree tree = walk_joint_tree(hulls, joints, actors, root);

  Rig rig;
  rig.name = options.name;
  rig.gravity = options.gravity;
  for (int body : tree.bodies) rig.bodies.push_back(body_from_hull(hulls[body]));
  // Joints in the order of their children; a joint's role by name, else by how many moving
  // joints lead to it from the root.
  std::map<std::string, int> moving_depth = {{hulls[root].name, 0}};
  std::map<std::string, FingerJoint> roles;
  for (int j : tree.joints) {
    const JointRecord& record = joints[j];
    Joint joint;
    joint.name = record.name;
    joint.type = record.type;
    joint.parent = hulls[tree.parent[j]].name;
    joint.child = hulls[tree.child[j]].name;
    joint.X_WJ = joint_frame(record, options.metres_per_unit);
    int depth = moving_depth[joint.parent] + (record.type == JointType::Fixed ? 0 : 1);
    moving_depth[joint.child] = depth;
    FingerJoint role = finger_joint_from_name(record.name);
    if (role == FingerJoint::None && record.type != JointType::Fixed)
      role = finger_joint_from_depth(depth);
    roles[joint.name] = role;
    joint.axes = default_axes(record.type, role, options);
    rig.joints.push_back(std::move(joint));
  }
  apply_joint_settings(rig, options.joint_settings);
  if (options.couple_dip_pip) rig.couplings = dip_pip_couplings(rig, roles);

  rig.muscles = build_muscles(rig, muscles, options);
  if (end_effector) {
    // root_from_end_effector checks these names when the root comes from the end effector.
    if (!rig.find_joint(end_effector->link_joint)) {
      throw Error(end_effector->link_source,
                  "linkID: unknown joint '" + end_effector->link_joint + "'");
    }
    const Body* body = rig.find_body(end_effector->end_body);
    if (!body)
      throw Error(end_effector->end_source,
                  "endlink: unknown body '" + end_effector->end_body + "'");
    EndEffector end;
    end.name = end_effector->name;
    end.body = body->name;
    end.chain_start_joint = end_effector->link_joint;
    end.p_BE_B =
        body->X_WB.inverse() * (maya_translation(end_effector->matrix) * options.metres_per_unit);
    end.point = EndEffector::Point::EndFile;
    rig.end_effectors.push_back(end);
  }
  mark_kinematic_bodies(rig, options.kinematic);
  return rig;
}

Body body_from_hull(const BoneHull& hull) {
  Body body;
  body.name = hull.name;
  const Eigen::Vector3d& p_WCm = hull.mass.center_of_mass;
  body.X_WB.translation() = p_WCm;
  body.hull.triangles = hull.hull.triangles;
  for (const Eigen::Vector3d& v_W : hull.hull.vertices) body.hull.vertices.push_back(v_W - p_WCm);
  body.mass = hull.mass;
  body.mass.center_of_mass = Eigen::Vector3d::Zero();
  return body;
}

void apply_joint_settings(Rig& rig, const std::vector<JointSetting>& settings) {
  for (const JointSetting& setting : settings) {
    int found = -1;
    for (std::size_t j = 0; j < rig.joints.size(); ++j) {
      if (rig.joints[j].name == setting.joint) found = static_cast<int>(j);
    }
    if (found < 0)
      throw Error(setting.source, "unknown joint '" + setting.joint +
                                      "' (the joints are: " + joint_list(rig) + ")");
    apply_setting(rig.joints[found], setting);
  }
  for (Joint& joint : rig.joints) {
    std::vector<JointAxis> moving;
    for (const JointAxis& axis : joint.axes) {
      if (!locked(axis)) moving.push_back(axis);
    }
    joint.axes = std::move(moving);
  }
}

void mark_kinematic_bodies(Rig& rig, const std::optional<std::vector<std::string>>& kinematic) {
  if (!kinematic) {
    // The root, and every body welded to a kinematic body (parents come first).
    rig.bodies.front().kinematic = true;
    for (std::size_t i = 1; i < rig.bodies.size(); ++i) {
      const Joint& joint = rig.joints[i - 1];
      rig.bodies[i].kinematic =
          joint.type == JointType::Fixed && rig.find_body(joint.parent)->kinematic;
    }
    return;
  }
  for (const std::string& name : *kinematic) {
    int index = rig.body_index(name);
    if (index < 0) throw Error("kinematic bodies: unknown body '" + name + "'");
    rig.bodies[index].kinematic = true;
  }
}

}  // namespace sinew
