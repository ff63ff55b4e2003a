#include "formats/rig_file.h"

#include <array>
#include <cmath>
#include <set>

#include "formats/hull_block.h"
#include "formats/jnt.h"
#include "formats/numbers.h"
#include "formats/tagged_fields.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

// ---- reading

Eigen::Vector3d vector3(TaggedReader& reader, std::string_view key) {
  std::vector<double> v = expect_numbers_field(reader, key, 3);
  return {v[0], v[1], v[2]};
}

std::string name_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  std::string value = reader.expect_field(key);
  if (value.empty()) reader.fail(line, std::string(key) + "= is empty");
  return value;
}

bool flag_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  std::string value = reader.expect_field(key);
  if (value != "0" && value != "1")
    reader.fail(line, std::string(key) + ": '" + value + "' is not 0 or 1");
  return value == "1";
}

double non_negative_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  double value = reader.expect_number_field(key);
  if (value < 0) reader.fail(line, std::string(key) + " must not be negative");
  return value;
}

// A <matrix> in appendix C's layout (rows are the frame's axes, the last row its
// translation), read exactly: the rotation must be orthonormal to 1e-9, and is kept as
// written so that the file round-trips.
Eigen::Isometry3d pose(TaggedReader& reader) {
  const TaggedLine& line = reader.peek();
  std::array<double, 16> m = reader.expect_matrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 3; ++k) X.linear()(k, axis) = m[4 * axis + k];
  }
  X.translation() = Eigen::Vector3d(m[12], m[13], m[14]);
  bool affine = m[3] == 0 && m[7] == 0 && m[11] == 0 && m[15] == 1;
  Eigen::Matrix3d R = X.linear();
  if (!affine || !(R.transpose() * R).isIdentity(1e-9) || R.determinant() < 0) {
    reader.fail(
        line, "the <matrix> is not a rigid transform (rotation rows, translation in the last row)");
  }
  return X;
}

void read_body_hull(TaggedReader& reader, Body& body) {
  body.mass.mass = non_negative_field(reader, "mass");
  body.mass.volume = non_negative_field(reader, "volume");
  body.mass.center_of_mass = vector3(reader, "centerofmass");
  read_inertia_and_hull(reader, 1, body.mass.inertia, body.hull);
}

Body read_body(TaggedReader& reader) {
  reader.expect_tag("body");
  Body body;
  body.name = name_field(reader, "name");
  body.kinematic = flag_field(reader, "kinematic");
  body.X_WB = pose(reader);
  read_body_hull(reader, body);
  reader.expect_end_tag("body");
  return body;
}

JointAxis read_axis(TaggedReader& reader) {
  reader.expect_tag("axis");
  JointAxis axis;
  axis.name = name_field(reader, "name");
  const TaggedLine& motion = reader.peek();
  std::string kind = reader.expect_field("motion");
  if (kind != "rotation" && kind != "translation") {
    reader.fail(motion, "motion: '" + kind + "' is not rotation or translation");
  }
  axis.kind = kind == "rotation" ? JointAxis::Kind::Rotation : JointAxis::Kind::Translation;
  const TaggedLine& direction = reader.peek();
  axis.axis_J = vector3(reader, "direction");
  if (std::abs(axis.axis_J.norm() - 1) > 1e-9)
    reader.fail(direction, "direction: not a unit vector");
  const TaggedLine& range = reader.peek();
  if (reader.peek_is_field("range") && range.value == "free") {
    reader.next();
    axis.limited = false;
  } else {
    std::vector<double> limits = expect_numbers_field(reader, "range", 2);
    if (limits[0] > limits[1]) reader.fail(range, "range: the lower limit is above the upper");
    axis.lower = limits[0];
    axis.upper = limits[1];
  }
  axis.stiffness = non_negative_field(reader, "stiffness");
  axis.spring_rest = reader.expect_number_field("springrest");
  axis.damping = non_negative_field(reader, "damping");
  reader.expect_end_tag("axis");
  return axis;
}

// A <joint>, or with `tag` "basejoint" a base joint (the same fields).
Joint read_joint(TaggedReader& reader, const char* tag = "joint") {
  reader.expect_tag(tag);
  Joint joint;
  joint.name = name_field(reader, "name");
  const TaggedLine& type_line = reader.peek();
  std::optional<JointType> type = joint_type_from_name(reader.expect_field("type"));
  if (!type) reader.fail(type_line, "unknown joint type '" + type_line.value + "'");
  joint.type = *type;
  joint.parent = name_field(reader, "parent");
  joint.child = name_field(reader, "child");
  joint.X_WJ = pose(reader);
  while (reader.peek_is_tag("axis")) joint.axes.push_back(read_axis(reader));
  if (joint.type == JointType::Fixed && !joint.axes.empty())
    reader.fail(type_line, "a fixjnt has no axes");
  reader.expect_end_tag(tag);
  return joint;
}

void check_body(const TaggedReader& reader, const TaggedLine& line, const Rig& rig,
                const std::string& name) {
  if (!rig.find_body(name)) reader.fail(line, "unknown body '" + name + "'");
}

MuscleLocator read_locator(TaggedReader& reader, const Rig& rig) {
  reader.expect_tag("locator");
  MuscleLocator locator;
  const TaggedLine& body = reader.peek();
  locator.body = name_field(reader, "body");
  check_body(reader, body, rig, locator.body);
  locator.p_BL_B = vector3(reader, "position");
  const TaggedLine& normal = reader.peek();
  locator.normal_B = vector3(reader, "normal");
  if (std::abs(locator.normal_B.norm() - 1) > 1e-9)
    reader.fail(normal, "normal: not a unit vector");
  locator.height = non_negative_field(reader, "height");
  reader.expect_end_tag("locator");
  return locator;
}

double positive_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  double value = reader.expect_number_field(key);
  if (!(value > 0)) reader.fail(line, std::string(key) + " must be positive");
  return value;
}

// Two numbers, the first below the second.
std::array<double, 2> ordered_pair_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  std::vector<double> v = expect_numbers_field(reader, key, 2);
  if (!(v[0] < v[1])) reader.fail(line, std::string(key) + ": the first must be below the second");
  return {v[0], v[1]};
}

// name=, body= (a rig body) and position= of a model's site, with `prefix` before each key.
ModelTendonSite read_site_fields(TaggedReader& reader, const Rig& rig, const std::string& prefix,
                                 const char* name_key) {
  ModelTendonSite site;
  site.name = name_field(reader, name_key);
  const TaggedLine& body = reader.peek();
  site.body = name_field(reader, prefix + "body");
  check_body(reader, body, rig, site.body);
  site.p_B = vector3(reader, prefix + "position");
  return site;
}

ModelTendonWrap read_wrap(TaggedReader& reader, const Rig& rig) {
  reader.expect_tag("wrap");
  ModelTendonWrap wrap;
  wrap.name = name_field(reader, "name");
  const TaggedLine& body = reader.peek();
  wrap.body = name_field(reader, "body");
  check_body(reader, body, rig, wrap.body);
  const TaggedLine& shape = reader.peek();
  std::string kind = reader.expect_field("shape");
  if (kind != "sphere" && kind != "cylinder")
    reader.fail(shape, "shape: '" + kind + "' is not sphere or cylinder");
  wrap.shape = kind == "sphere" ? ModelTendonWrap::Shape::Sphere : ModelTendonWrap::Shape::Cylinder;
  wrap.radius = positive_field(reader, "radius");
  const TaggedLine& half_length = reader.peek();
  wrap.half_length = non_negative_field(reader, "halflength");
  if (wrap.shape == ModelTendonWrap::Shape::Cylinder && !(wrap.half_length > 0))
    reader.fail(half_length, "halflength: a cylinder's must be positive");
  wrap.X_BG = pose(reader);
  if (reader.peek_is_field("sidesite"))
    wrap.side = read_site_fields(reader, rig, "side", "sidesite");
  reader.expect_end_tag("wrap");
  return wrap;
}

// A muscle's <model> block (formats/rig.md, "Model muscles"): the path is MuJoCo's spatial
// tendon, which starts and ends at a site and has a site on each side of every wrap.
ModelMuscle read_model(TaggedReader& reader, const Rig& rig) {
  const TaggedLine& open = reader.expect_tag("model");
  ModelMuscle model;
  model.tendon = name_field(reader, "tendon");
  model.tendon_stiffness = non_negative_field(reader, "tendonstiffness");
  model.tendon_damping = non_negative_field(reader, "tendondamping");
  model.spring_length = reader.expect_number_field("springlength");
  const TaggedLine& time_constants = reader.peek();
  std::vector<double> times = expect_numbers_field(reader, "timeconst", 2);
  if (!(times[0] > 0 && times[1] > 0))
    reader.fail(time_constants, "timeconst: both time constants must be positive");
  model.time_constants = {times[0], times[1]};
  model.range = ordered_pair_field(reader, "range");
  model.scale = non_negative_field(reader, "scale");
  model.lmin = reader.expect_number_field("lmin");
  model.lmax = reader.expect_number_field("lmax");
  model.vmax = non_negative_field(reader, "vmax");
  model.fpmax = non_negative_field(reader, "fpmax");
  model.fvmax = non_negative_field(reader, "fvmax");
  model.length_range = ordered_pair_field(reader, "lengthrange");
  const TaggedLine* last_wrap = nullptr;
  while (reader.peek_is_tag("site") || reader.peek_is_tag("wrap")) {
    const TaggedLine& line = reader.peek();
    ModelTendonPoint point;
    if (reader.peek_is_tag("site")) {
      reader.expect_tag("site");
      point.site = read_site_fields(reader, rig, "", "name");
      reader.expect_end_tag("site");
      last_wrap = nullptr;
    } else {
      if (model.path.empty()) {
        reader.fail(line,
                    "a <model>'s path must start with a <site>, not a <wrap> (MuJoCo's spatial "
                    "tendon starts and ends at a site)");
      }
      if (last_wrap) reader.fail(line, "a <wrap> must lie between two <site>s, not after a <wrap>");
      point.wrap = read_wrap(reader, rig);
      last_wrap = &line;
    }
    model.path.push_back(std::move(point));
  }
  if (model.path.size() < 2)
    reader.fail(open, "a <model> needs two points or more (<site> or <wrap>)");
  if (last_wrap) {
    reader.fail(*last_wrap,
                "a <model>'s path must end with a <site>, not a <wrap> (MuJoCo's spatial tendon "
                "starts and ends at a site)");
  }
  reader.expect_end_tag("model");
  return model;
}

Muscle read_muscle(TaggedReader& reader, const Rig& rig) {
  const TaggedLine& open = reader.expect_tag("muscle");
  Muscle muscle;
  muscle.name = name_field(reader, "name");
  muscle.max_force = non_negative_field(reader, "force");
  while (reader.peek_is_tag("strand")) {
    const TaggedLine& strand_open = reader.expect_tag("strand");
    std::vector<MuscleLocator> strand;
    while (reader.peek_is_tag("locator")) strand.push_back(read_locator(reader, rig));
    if (strand.size() < 2) reader.fail(strand_open, "a <strand> needs two <locator>s or more");
    reader.expect_end_tag("strand");
    muscle.strands.push_back(std::move(strand));
  }
  if (muscle.strands.empty()) reader.fail(open, "muscle '" + muscle.name + "' has no <strand>");
  if (reader.peek_is_tag("model")) muscle.model = read_model(reader, rig);
  reader.expect_end_tag("muscle");
  return muscle;
}

JointCoupling read_coupling(TaggedReader& reader) {
  reader.expect_tag("coupling");
  JointCoupling coupling;
  coupling.joint = name_field(reader, "joint");
  coupling.axis = name_field(reader, "axis");
  coupling.reference_joint = name_field(reader, "referencejoint");
  coupling.reference_axis = name_field(reader, "referenceaxis");
  coupling.ratio = reader.expect_number_field("ratio");
  reader.expect_end_tag("coupling");
  return coupling;
}

EndEffector read_end_effector(TaggedReader& reader) {
  reader.expect_tag("endeffector");
  EndEffector end;
  end.name = name_field(reader, "name");
  end.body = name_field(reader, "body");
  end.p_BE_B = vector3(reader, "position");
  if (reader.peek_is_field("point")) {  // optional: rigs written before it was recorded lack it
    const TaggedLine& line = reader.peek();
    const std::string point = reader.expect_field("point");
    if (point == "end-file") {
      end.point = EndEffector::Point::EndFile;
    } else if (point == "farthest-hull-vertex") {
      end.point = EndEffector::Point::FarthestHullVertex;
    } else if (point.rfind("site ", 0) == 0 && point.size() > 5) {
      end.point = EndEffector::Point::Site;
      end.site = point.substr(5);
    } else if (point.rfind("skeleton-joint ", 0) == 0 && point.size() > 15) {
      end.point = EndEffector::Point::SkeletonJoint;
      end.site = point.substr(15);
    } else {
      reader.fail(line, "point: '" + point +
                            "' is not end-file, farthest-hull-vertex, site NAME or "
                            "skeleton-joint NAME");
    }
  }
  end.chain_start_joint = name_field(reader, "chainstart");
  reader.expect_end_tag("endeffector");
  return end;
}

const Joint& find_joint(const TaggedReader& reader, const TaggedLine& line, const Rig& rig,
                        const std::string& name) {
  const Joint* joint = rig.find_joint(name);
  if (!joint) reader.fail(line, "unknown joint '" + name + "'");
  return *joint;
}

void check_axis(const TaggedReader& reader, const TaggedLine& line, const Joint& joint,
                const std::string& name) {
  for (const JointAxis& axis : joint.axes) {
    if (axis.name == name) return;
  }
  reader.fail(line, "joint '" + joint.name + "' has no axis '" + name + "'");
}

}  // namespace

// An <object> (formats/rig.md, "Contacts"): the free body a hand grasps.
RigObject read_object(TaggedReader& reader) {
  reader.expect_tag("object");
  RigObject object;
  object.name = name_field(reader, "name");
  object.X_WO = pose(reader);
  const TaggedLine& mass = reader.peek();
  object.mass.mass = non_negative_field(reader, "mass");
  if (!(object.mass.mass > 0)) reader.fail(mass, "mass: an object needs a positive mass");
  object.mass.center_of_mass = vector3(reader, "centerofmass");
  read_inertia(reader, 1, object.mass.inertia);
  reader.expect_end_tag("object");
  return object;
}

int contact_bits(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  const long long value = reader.expect_integer_field(key);
  if (value < 0 || value > 0x7fffffff)
    reader.fail(line, std::string(key) + " must be a bit mask from 0 to 2^31 - 1");
  return static_cast<int>(value);
}

// A <contact> (formats/rig.md, "Contacts") on a body of `rig`, its object or the world.
ContactGeom read_contact(TaggedReader& reader, const Rig& rig) {
  reader.expect_tag("contact");
  ContactGeom geom;
  geom.name = name_field(reader, "name");
  const TaggedLine& body = reader.peek();
  geom.body = name_field(reader, "body");
  if (geom.body != "world" && !rig.find_body(geom.body) &&
      !(rig.object && rig.object->name == geom.body))
    reader.fail(body, "unknown body '" + geom.body + "' (a body of the rig, its object or world)");
  const TaggedLine& shape = reader.peek();
  if (!parse_contact_shape(reader.expect_field("shape"), geom.shape))
    reader.fail(shape, "shape: '" + shape.value + "' is not one of MuJoCo's geom types");
  const TaggedLine& size = reader.peek();
  geom.size = vector3(reader, "size");
  if (!(geom.size.minCoeff() >= 0)) reader.fail(size, "size must not be negative");
  geom.X_BG = pose(reader);
  geom.contype = contact_bits(reader, "contype");
  geom.conaffinity = contact_bits(reader, "conaffinity");
  const TaggedLine& condim = reader.peek();
  geom.condim = static_cast<int>(reader.expect_integer_field("condim"));
  if (geom.condim != 1 && geom.condim != 3 && geom.condim != 4 && geom.condim != 6)
    reader.fail(condim, "condim must be 1, 3, 4 or 6 (MuJoCo's)");
  const TaggedLine& friction = reader.peek();
  geom.friction = vector3(reader, "friction");
  if (!(geom.friction.minCoeff() >= 0)) reader.fail(friction, "friction must not be negative");
  geom.margin = non_negative_field(reader, "margin");
  const std::vector<double> solref = expect_numbers_field(reader, "solref", 2);
  std::copy(solref.begin(), solref.end(), geom.solref.begin());
  const std::vector<double> solimp = expect_numbers_field(reader, "solimp", 5);
  std::copy(solimp.begin(), solimp.end(), geom.solimp.begin());
  if (geom.shape == ContactGeom::Shape::Mesh) {
    const TaggedLine& mesh = reader.peek();
    read_hull(reader, 1, geom.mesh);
    if (geom.mesh.vertices.size() < 4) reader.fail(mesh, "a mesh needs four vertices or more");
  }
  reader.expect_end_tag("contact");
  return geom;
}

Rig parse_rig(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  reader.expect_tag("rig");
  Rig rig;
  rig.name = name_field(reader, "name");
  rig.gravity = vector3(reader, "gravity");
  while (reader.peek_is_tag("body")) {
    const TaggedLine& line = reader.peek();
    Body body = read_body(reader);
    if (rig.find_body(body.name)) reader.fail(line, "a second body named '" + body.name + "'");
    rig.bodies.push_back(std::move(body));
  }
  if (rig.bodies.empty()) reader.fail_here("expected <body>, found " + reader.found());
  // Joint i moves body i + 1 from a body before it.
  while (reader.peek_is_tag("joint")) {
    const TaggedLine& line = reader.peek();
    Joint joint = read_joint(reader);
    std::size_t child = rig.joints.size() + 1;
    if (rig.find_joint(joint.name)) reader.fail(line, "a second joint named '" + joint.name + "'");
    if (child >= rig.bodies.size() || joint.child != rig.bodies[child].name) {
      reader.fail(line, "joint '" + joint.name + "': joint " + std::to_string(child) +
                            " must move body " + std::to_string(child) +
                            (child < rig.bodies.size() ? " '" + rig.bodies[child].name + "'" : "") +
                            " (the bodies come parent first, the root first)");
    }
    int parent = rig.body_index(joint.parent);
    if (parent < 0 || parent >= static_cast<int>(child)) {
      reader.fail(line, "joint '" + joint.name + "': its parent '" + joint.parent +
                            "' must be a body before its child");
    }
    rig.joints.push_back(std::move(joint));
  }
  if (rig.joints.size() + 1 != rig.bodies.size()) {
    reader.fail_here("expected <joint> (every body but the root has one), found " + reader.found());
  }
  while (reader.peek_is_tag("basejoint")) {
    const TaggedLine& line = reader.peek();
    Joint joint = read_joint(reader, "basejoint");
    if (joint.axes.empty())
      reader.fail(line, "base joint '" + joint.name + "' has no axis: it would place nothing");
    if (rig.find_joint(joint.name))
      reader.fail(line, "base joint '" + joint.name + "' is named as a joint");
    for (const Joint& other : rig.base_joints) {
      if (other.name == joint.name)
        reader.fail(line, "a second base joint named '" + joint.name + "'");
    }
    rig.base_joints.push_back(std::move(joint));
  }
  while (reader.peek_is_tag("muscle")) {
    const TaggedLine& line = reader.peek();
    Muscle muscle = read_muscle(reader, rig);
    if (rig.find_muscle(muscle.name))
      reader.fail(line, "a second muscle named '" + muscle.name + "'");
    rig.muscles.push_back(std::move(muscle));
  }
  while (reader.peek_is_tag("coupling")) {
    const TaggedLine& line = reader.peek();
    JointCoupling coupling = read_coupling(reader);
    check_axis(reader, line, find_joint(reader, line, rig, coupling.joint), coupling.axis);
    check_axis(reader, line, find_joint(reader, line, rig, coupling.reference_joint),
               coupling.reference_axis);
    rig.couplings.push_back(coupling);
  }
  while (reader.peek_is_tag("endeffector")) {
    const TaggedLine& line = reader.peek();
    EndEffector end = read_end_effector(reader);
    check_body(reader, line, rig, end.body);
    find_joint(reader, line, rig, end.chain_start_joint);
    for (const EndEffector& other : rig.end_effectors) {
      if (other.name == end.name)
        reader.fail(line, "a second end effector named '" + end.name + "'");
    }
    rig.end_effectors.push_back(end);
  }
  if (reader.peek_is_tag("object")) {
    const TaggedLine& line = reader.peek();
    rig.object = read_object(reader);
    if (rig.find_body(rig.object->name) || rig.object->name == "world")
      reader.fail(line, "the object is named as a body of the rig");
  }
  while (reader.peek_is_tag("contact")) rig.contacts.push_back(read_contact(reader, rig));
  reader.expect_end_tag("rig");
  if (!reader.at_end()) reader.fail_here("text after </rig>");
  return rig;
}

Rig read_rig_file(const std::string& path) { return parse_rig(path, read_text_file(path)); }

namespace {

// ---- writing

std::string numbers_text(const Eigen::Vector3d& v) {
  return format_double(v.x()) + " " + format_double(v.y()) + " " + format_double(v.z());
}

void write_pose(TaggedWriter& out, const Eigen::Isometry3d& X) {
  std::array<double, 16> m{};
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 3; ++k) m[4 * axis + k] = X.linear()(k, axis);
  }
  for (int k = 0; k < 3; ++k) m[12 + k] = X.translation()(k);
  m[15] = 1;
  out.matrix(m);
}

void write_body(TaggedWriter& out, const Body& body) {
  out.tag("body");
  out.field("name", body.name);
  out.field("kinematic", body.kinematic ? "1" : "0");
  write_pose(out, body.X_WB);
  out.field("mass", body.mass.mass);
  out.field("volume", body.mass.volume);
  out.field("centerofmass", numbers_text(body.mass.center_of_mass));
  write_inertia_and_hull(out, body.mass.inertia, body.hull);
  out.end_tag("body");
}

void write_joint(TaggedWriter& out, const Joint& joint, const char* tag = "joint") {
  out.tag(tag);
  out.field("name", joint.name);
  out.field("type", joint_type_name(joint.type));
  out.field("parent", joint.parent);
  out.field("child", joint.child);
  write_pose(out, joint.X_WJ);
  for (const JointAxis& axis : joint.axes) {
    out.tag("axis");
    out.field("name", axis.name);
    out.field("motion", axis.kind == JointAxis::Kind::Rotation ? "rotation" : "translation");
    out.field("direction", numbers_text(axis.axis_J));
    out.field("range",
              axis.limited ? format_double(axis.lower) + " " + format_double(axis.upper) : "free");
    out.field("stiffness", axis.stiffness);
    out.field("springrest", axis.spring_rest);
    out.field("damping", axis.damping);
    out.end_tag("axis");
  }
  out.end_tag(tag);
}

std::string pair_text(const std::array<double, 2>& v) {
  return format_double(v[0]) + " " + format_double(v[1]);
}

void write_model(TaggedWriter& out, const ModelMuscle& model) {
  out.tag("model");
  out.field("tendon", model.tendon);
  out.field("tendonstiffness", model.tendon_stiffness);
  out.field("tendondamping", model.tendon_damping);
  out.field("springlength", model.spring_length);
  out.field("timeconst", pair_text(model.time_constants));
  out.field("range", pair_text(model.range));
  out.field("scale", model.scale);
  out.field("lmin", model.lmin);
  out.field("lmax", model.lmax);
  out.field("vmax", model.vmax);
  out.field("fpmax", model.fpmax);
  out.field("fvmax", model.fvmax);
  out.field("lengthrange", pair_text(model.length_range));
  for (const ModelTendonPoint& point : model.path) {
    if (point.site) {
      out.tag("site");
      out.field("name", point.site->name);
      out.field("body", point.site->body);
      out.field("position", numbers_text(point.site->p_B));
      out.end_tag("site");
    } else if (point.wrap) {
      const ModelTendonWrap& wrap = *point.wrap;
      out.tag("wrap");
      out.field("name", wrap.name);
      out.field("body", wrap.body);
      out.field("shape", wrap.shape == ModelTendonWrap::Shape::Sphere ? "sphere" : "cylinder");
      out.field("radius", wrap.radius);
      out.field("halflength", wrap.half_length);
      write_pose(out, wrap.X_BG);
      if (wrap.side) {
        out.field("sidesite", wrap.side->name);
        out.field("sidebody", wrap.side->body);
        out.field("sideposition", numbers_text(wrap.side->p_B));
      }
      out.end_tag("wrap");
    }
  }
  out.end_tag("model");
}

void write_muscle(TaggedWriter& out, const Muscle& muscle) {
  out.tag("muscle");
  out.field("name", muscle.name);
  out.field("force", muscle.max_force);
  for (const std::vector<MuscleLocator>& strand : muscle.strands) {
    out.tag("strand");
    for (const MuscleLocator& locator : strand) {
      out.tag("locator");
      out.field("body", locator.body);
      out.field("position", numbers_text(locator.p_BL_B));
      out.field("normal", numbers_text(locator.normal_B));
      out.field("height", locator.height);
      out.end_tag("locator");
    }
    out.end_tag("strand");
  }
  if (muscle.model) write_model(out, *muscle.model);
  out.end_tag("muscle");
}

std::string solver_text(const double* values, int count) {
  std::string text;
  for (int k = 0; k < count; ++k) text += (k ? " " : "") + format_double(values[k]);
  return text;
}

void write_object(TaggedWriter& out, const RigObject& object) {
  out.tag("object");
  out.field("name", object.name);
  write_pose(out, object.X_WO);
  out.field("mass", object.mass.mass);
  out.field("centerofmass", numbers_text(object.mass.center_of_mass));
  write_inertia(out, object.mass.inertia);
  out.end_tag("object");
}

void write_contact(TaggedWriter& out, const ContactGeom& geom) {
  out.tag("contact");
  out.field("name", geom.name);
  out.field("body", geom.body);
  out.field("shape", contact_shape_name(geom.shape));
  out.field("size", numbers_text(geom.size));
  write_pose(out, geom.X_BG);
  out.field("contype", std::to_string(geom.contype));
  out.field("conaffinity", std::to_string(geom.conaffinity));
  out.field("condim", std::to_string(geom.condim));
  out.field("friction", numbers_text(geom.friction));
  out.field("margin", geom.margin);
  out.field("solref", solver_text(geom.solref.data(), 2));
  out.field("solimp", solver_text(geom.solimp.data(), 5));
  if (geom.shape == ContactGeom::Shape::Mesh) write_hull(out, geom.mesh);
  out.end_tag("contact");
}

}  // namespace

std::string format_rig(const Rig& rig) {
  TaggedWriter out;
  out.tag("rig");
  out.field("name", rig.name);
  out.field("gravity", numbers_text(rig.gravity));
  for (const Body& body : rig.bodies) write_body(out, body);
  for (const Joint& joint : rig.joints) write_joint(out, joint);
  for (const Joint& joint : rig.base_joints) write_joint(out, joint, "basejoint");
  for (const Muscle& muscle : rig.muscles) write_muscle(out, muscle);
  for (const JointCoupling& coupling : rig.couplings) {
    out.tag("coupling");
    out.field("joint", coupling.joint);
    out.field("axis", coupling.axis);
    out.field("referencejoint", coupling.reference_joint);
    out.field("referenceaxis", coupling.reference_axis);
    out.field("ratio", coupling.ratio);
    out.end_tag("coupling");
  }
  for (const EndEffector& end : rig.end_effectors) {
    out.tag("endeffector");
    out.field("name", end.name);
    out.field("body", end.body);
    out.field("position", numbers_text(end.p_BE_B));
    switch (end.point) {
      case EndEffector::Point::Unrecorded:
        break;  // as it was read
      case EndEffector::Point::EndFile:
        out.field("point", "end-file");
        break;
      case EndEffector::Point::Site:
        out.field("point", "site " + end.site);
        break;
      case EndEffector::Point::FarthestHullVertex:
        out.field("point", "farthest-hull-vertex");
        break;
      case EndEffector::Point::SkeletonJoint:
        out.field("point", "skeleton-joint " + end.site);
        break;
    }
    out.field("chainstart", end.chain_start_joint);
    out.end_tag("endeffector");
  }
  if (rig.object) write_object(out, *rig.object);
  for (const ContactGeom& geom : rig.contacts) write_contact(out, geom);
  out.end_tag("rig");
  return out.text();
}

}  // namespace sinew
