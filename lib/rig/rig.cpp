#include "lib/rig/rig.h"

#include "lib/core/enum_names.h"

namespace sinew {
namespace {

template <class T>
const T* find_named(const std::vector<T>& items, const std::string& name) {
  for (const T& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

JointAxis unlimited_axis(const char* name, JointAxis::Kind kind, const Eigen::Vector3d& axis_J) {
  JointAxis axis;
  axis.name = name;
  axis.kind = kind;
  axis.axis_J = axis_J;
  axis.limited = false;
  return axis;
}

using Shape = ContactGeom::Shape;
constexpr EnumName<Shape> kShapeNames[] = {
    {Shape::Plane, "plane"},       {Shape::Sphere, "sphere"},
    {Shape::Capsule, "capsule"},   {Shape::Ellipsoid, "ellipsoid"},
    {Shape::Cylinder, "cylinder"}, {Shape::Box, "box"},
    {Shape::Mesh, "mesh"}};

}  // namespace

std::string contact_shape_name(ContactGeom::Shape shape) { return enum_name(kShapeNames, shape); }

bool parse_contact_shape(const std::string& text, ContactGeom::Shape& shape) {
  return parse_enum_name(kShapeNames, text, shape);
}

std::vector<JointAxis> joint_type_axes(JointType type) {
  using Kind = JointAxis::Kind;
  JointAxis twist = unlimited_axis("twist", Kind::Rotation, Eigen::Vector3d::UnitX());
  JointAxis abduction = unlimited_axis("abduction", Kind::Rotation, Eigen::Vector3d::UnitY());
  JointAxis flexion = unlimited_axis("flexion", Kind::Rotation, Eigen::Vector3d::UnitZ());
  switch (type) {
    case JointType::Revolute:
      return {flexion};
    case JointType::Spherical:
      return {abduction, flexion};
    case JointType::Fixed:
      return {};
    case JointType::SixDof:
      break;
  }
  return {unlimited_axis("x", Kind::Translation, Eigen::Vector3d::UnitX()),
          unlimited_axis("y", Kind::Translation, Eigen::Vector3d::UnitY()),
          unlimited_axis("z", Kind::Translation, Eigen::Vector3d::UnitZ()),
          twist,
          abduction,
          flexion};
}

const Body* Rig::find_body(const std::string& name) const { return find_named(bodies, name); }
const Joint* Rig::find_joint(const std::string& name) const { return find_named(joints, name); }
const Muscle* Rig::find_muscle(const std::string& name) const { return find_named(muscles, name); }

const EndEffector* Rig::end_effector_on(const std::string& body) const {
  for (const EndEffector& end : end_effectors) {
    if (end.body == body) return &end;
  }
  return nullptr;
}

int Rig::body_index(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const Joint* Rig::joint_to(const std::string& body) const {
  for (const Joint& joint : joints) {
    if (joint.child == body) return &joint;
  }
  return nullptr;
}

}  // namespace sinew
