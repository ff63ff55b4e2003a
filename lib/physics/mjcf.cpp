#include "lib/physics/mjcf.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <functional>
#include <set>

#include <Eigen/Geometry>

#include "lib/core/xml_text.h"
#include "lib/paths/side_sites.h"

namespace sinew {
namespace {

// The shortest text that reads back to the same double ("-0" as "0").
std::string number(double value) {
  if (value == 0) return "0";
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string numbers(std::initializer_list<double> values) {
  std::string text;
  for (double value : values) text += (text.empty() ? "" : " ") + number(value);
  return text;
}

std::string vector_text(const Eigen::Vector3d& v) { return numbers({v.x(), v.y(), v.z()}); }

// Text for an attribute value in double quotes.
std::string quoted(const std::string& text) { return "\"" + xml_escaped(text) + "\""; }

// pos= and, unless the rotation is the identity, quat= (w x y z) of a frame.
std::string pose_attributes(const Eigen::Isometry3d& X) {
  std::string text = " pos=" + quoted(vector_text(X.translation()));
  if (!X.linear().isIdentity(0)) {
    Eigen::Quaterniond q(X.linear());
    text += " quat=" + quoted(numbers({q.w(), q.x(), q.y(), q.z()}));
  }
  return text;
}

std::string hull_file_name(std::size_t body) {
  return "sinew.hull." + std::to_string(body) + ".msh";
}

void write_mesh(std::string& xml, const Rig& rig, const Body& body, bool hull_file) {
  if (hull_file) {
    const auto index = static_cast<std::size_t>(&body - rig.bodies.data());
    xml +=
        "    <mesh name=" + quoted(body.name) + " file=" + quoted(hull_file_name(index)) + "/>\n";
    return;
  }
  std::string vertices, faces;
  for (const Eigen::Vector3d& v : body.hull.vertices)
    vertices += (vertices.empty() ? "" : "  ") + vector_text(v);
  for (const std::array<int, 3>& t : body.hull.triangles) {
    faces += (faces.empty() ? "" : "  ") + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
             std::to_string(t[2]);
  }
  xml += "    <mesh name=" + quoted(body.name) + " vertex=" + quoted(vertices) +
         " face=" + quoted(faces) + "/>\n";
}

// The asset of contact geom `k` (Rig::contacts), a mesh.
std::string contact_mesh_name(std::size_t k) { return "sinew.contact." + std::to_string(k); }

void write_contact_meshes(std::string& xml, const Rig& rig) {
  for (std::size_t k = 0; k < rig.contacts.size(); ++k) {
    const ContactGeom& geom = rig.contacts[k];
    if (geom.shape != ContactGeom::Shape::Mesh) continue;
    std::string vertices;
    for (const Eigen::Vector3d& v : geom.mesh.vertices)
      vertices += (vertices.empty() ? "" : "  ") + vector_text(v);
    xml +=
        "    <mesh name=" + quoted(contact_mesh_name(k)) + " vertex=" + quoted(vertices) + "/>\n";
  }
}

// The contact geoms fixed in `body` (a rig body's name, the object's, or "world"), as the model
// had them: shape, size, pose, contype/conaffinity, condim, friction, margin, solref, solimp.
void write_contact_geoms(std::string& xml, const std::string& indent, const Rig& rig,
                         const std::string& body) {
  for (std::size_t k = 0; k < rig.contacts.size(); ++k) {
    const ContactGeom& geom = rig.contacts[k];
    if (geom.body != body) continue;
    const Eigen::Vector3d& f = geom.friction;
    const std::array<double, 5>& imp = geom.solimp;
    xml += indent + "<geom type=" + quoted(contact_shape_name(geom.shape));
    if (geom.shape == ContactGeom::Shape::Mesh) {
      xml += " mesh=" + quoted(contact_mesh_name(k));
    } else {
      xml += " size=" + quoted(vector_text(geom.size));
    }
    xml += pose_attributes(geom.X_BG) + " contype=" + quoted(std::to_string(geom.contype)) +
           " conaffinity=" + quoted(std::to_string(geom.conaffinity)) +
           " condim=" + quoted(std::to_string(geom.condim)) +
           " friction=" + quoted(vector_text(f)) + " margin=" + quoted(number(geom.margin)) +
           " solref=" + quoted(numbers({geom.solref[0], geom.solref[1]})) +
           " solimp=" + quoted(numbers({imp[0], imp[1], imp[2], imp[3], imp[4]})) +
           " group=\"4\" rgba=\"0.8 0.7 0.5 0.5\"/>\n";
  }
}

// The object: a free body named as it (its joint "OBJECT.free"), with its inertial and
// contact geoms, where the model placed it.
void write_object(std::string& xml, const Rig& rig) {
  const RigObject& object = *rig.object;
  const Eigen::Matrix3d& I = object.mass.inertia;
  xml += "    <body name=" + quoted(object.name) + pose_attributes(object.X_WO) + ">\n";
  xml += "      <freejoint name=" + quoted(object.name + ".free") + "/>\n";
  xml += "      <inertial pos=" + quoted(vector_text(object.mass.center_of_mass)) +
         " mass=" + quoted(number(object.mass.mass)) +
         " fullinertia=" + quoted(numbers({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)})) +
         "/>\n";
  write_contact_geoms(xml, "      ", rig, object.name);
  xml += "    </body>\n";
}

// solreflimit= and solimplimit= of kLimitSoftness at the world's time step.
std::string limit_softness(const PhysicsOptions& physics) {
  const LimitSoftness& s = kLimitSoftness;
  return " solreflimit=" +
         quoted(numbers({s.time_constant_steps * physics.time_step(), s.damping_ratio})) +
         " solimplimit=" + quoted(numbers({s.impedance_low, s.impedance_high, s.width}));
}

void write_joint_axes(std::string& xml, const std::string& indent, const Body& body,
                      const Joint& joint, const PhysicsOptions& physics) {
  Eigen::Isometry3d X_BJ = body.X_WB.inverse() * joint.X_WJ;
  for (const JointAxis& axis : joint.axes) {
    bool rotation = axis.kind == JointAxis::Kind::Rotation;
    xml += indent + "<joint name=" + quoted(mjcf_joint_name(joint.name, axis.name)) +
           " type=" + quoted(rotation ? "hinge" : "slide") +
           " pos=" + quoted(vector_text(X_BJ.translation())) +
           " axis=" + quoted(vector_text(X_BJ.linear() * axis.axis_J)) +
           " limited=" + quoted(axis.limited ? "true" : "false");
    if (axis.limited) xml += " range=" + quoted(numbers({axis.lower, axis.upper}));
    xml += " stiffness=" + quoted(number(axis.stiffness)) +
           " springref=" + quoted(number(axis.spring_rest)) +
           " damping=" + quoted(number(axis.damping)) +
           " armature=" + quoted(number(physics.armature)) +
           (physics.constraints == Constraints::Sinew ? limit_softness(physics) : "") + "/>\n";
  }
}

void write_locator_sites(std::string& xml, const std::string& indent, const Rig& rig,
                         const Body& body) {
  for (const Muscle& muscle : rig.muscles) {
    for (std::size_t s = 0; s < muscle.strands.size(); ++s) {
      for (std::size_t l = 0; l < muscle.strands[s].size(); ++l) {
        const MuscleLocator& locator = muscle.strands[s][l];
        if (locator.body != body.name) continue;
        xml += indent + "<site name=" + quoted(mjcf_site_name(muscle, s, l)) +
               " pos=" + quoted(vector_text(locator.tendon_point_B())) + " size=\"0.001\"/>\n";
      }
    }
  }
}

void write_end_effector_sites(std::string& xml, const std::string& indent, const Rig& rig,
                              const Body& body) {
  for (const EndEffector& end : rig.end_effectors) {
    if (end.body != body.name) continue;
    xml += indent + "<site name=" + quoted(end.name) + " pos=" + quoted(vector_text(end.p_BE_B)) +
           " size=\"0.0015\" rgba=\"1 0.5 0 1\"/>\n";
  }
}

// The sites and wrapping geoms of the rig's MJCF muscles on `body`, each once (tendons share
// them).
void write_model_muscle_points(std::string& xml, const std::string& indent, const Rig& rig,
                               const Body& body) {
  std::set<std::string> sites, geoms;
  auto site = [&](const ModelTendonSite& s) {
    if (s.body != body.name || !sites.insert(s.name).second) return;
    xml += indent + "<site name=" + quoted(s.name) + " pos=" + quoted(vector_text(s.p_B)) +
           " size=\"0.001\"/>\n";
  };
  for (const Muscle& muscle : rig.muscles) {
    if (!muscle.model) continue;
    for (const ModelTendonPoint& point : muscle.model->path) {
      if (point.site) site(*point.site);
      if (!point.wrap) continue;
      const ModelTendonWrap& wrap = *point.wrap;
      if (wrap.side) site(*wrap.side);
      if (wrap.body != body.name || !geoms.insert(wrap.name).second) continue;
      const bool sphere = wrap.shape == ModelTendonWrap::Shape::Sphere;
      xml += indent + "<geom name=" + quoted(wrap.name) +
             " type=" + quoted(sphere ? "sphere" : "cylinder") + " size=" +
             quoted(sphere ? number(wrap.radius) : numbers({wrap.radius, wrap.half_length})) +
             pose_attributes(wrap.X_BG) +
             " contype=\"0\" conaffinity=\"0\" group=\"3\" rgba=\"0.5 0.5 0.9 0.3\"/>\n";
    }
  }
}

void write_model_muscles(std::string& xml, const Rig& rig) {
  xml += "  <tendon>\n";
  for (const Muscle& muscle : rig.muscles) {
    if (!muscle.model) continue;
    const ModelMuscle& model = *muscle.model;
    xml += "    <spatial name=" + quoted(model.tendon) +
           " stiffness=" + quoted(number(model.tendon_stiffness)) +
           " damping=" + quoted(number(model.tendon_damping)) +
           " springlength=" + quoted(number(model.spring_length)) + " width=\"0.0005\">\n";
    for (const ModelTendonPoint& point : model.path) {
      if (point.site) xml += "      <site site=" + quoted(point.site->name) + "/>\n";
      if (point.wrap) {
        xml += "      <geom geom=" + quoted(point.wrap->name);
        if (point.wrap->side) xml += " sidesite=" + quoted(point.wrap->side->name);
        xml += "/>\n";
      }
    }
    xml += "    </spatial>\n";
  }
  xml += "  </tendon>\n";
  xml += "  <actuator>\n";
  for (const Muscle& muscle : rig.muscles) {
    if (!muscle.model) continue;
    const ModelMuscle& model = *muscle.model;
    xml += "    <muscle name=" + quoted(muscle.name) + " tendon=" + quoted(model.tendon) +
           " ctrllimited=\"true\" ctrlrange=\"0 1\" force=" + quoted(number(muscle.max_force)) +
           " scale=" + quoted(number(model.scale)) +
           " timeconst=" + quoted(numbers({model.time_constants[0], model.time_constants[1]})) +
           " range=" + quoted(numbers({model.range[0], model.range[1]})) +
           " lmin=" + quoted(number(model.lmin)) + " lmax=" + quoted(number(model.lmax)) +
           " vmax=" + quoted(number(model.vmax)) + " fpmax=" + quoted(number(model.fpmax)) +
           " fvmax=" + quoted(number(model.fvmax)) +
           " lengthrange=" + quoted(numbers({model.length_range[0], model.length_range[1]})) +
           "/>\n";
  }
  xml += "  </actuator>\n";
}

// A tendon segment's joint wrap (lib/paths/joint_wrap.h) as MJCF writes it: a cylinder about
// the joint's axis and a side site that keeps the tendon on its side, which MuJoCo wraps over
// as the wrapped muscle model does. The via-point model's pulley at a bend's corner has no
// MJCF counterpart (formats/rig.md, "MJCF export", says what that changes).
struct WrapGeom {
  std::string name;                // "MUSCLE.STRAND.wrapK"
  int body = 0;                    // the body the cylinder is fixed in
  Eigen::Vector3d p_O, u, p_side;  // in that body: the axis point and direction, the side site
  double radius = 0;
};

// The joint wraps of every strand (the outer list in muscle_paths' strand order), each with
// the segment end k it precedes.
std::vector<std::vector<std::pair<int, WrapGeom>>> wrap_geoms(const Rig& rig) {
  const MusclePaths paths = wrapped_muscle_paths(rig);
  std::vector<std::vector<std::pair<int, WrapGeom>>> wraps(paths.strands.size());
  std::vector<int> strand_of_muscle(rig.muscles.size(), 0);
  for (std::size_t s = 0; s < paths.strands.size(); ++s) {
    const TendonPath& path = paths.strands[s];
    const std::string tendon =
        mjcf_tendon_name(rig.muscles[path.muscle], strand_of_muscle[path.muscle]++);
    for (const TendonCrossing& crossing : path.crossings) {
      if (!crossing.wrap) continue;
      const JointWrap& wrap = *crossing.wrap;
      WrapGeom geom;
      geom.name = tendon + ".wrap" + std::to_string(crossing.k);
      geom.body = wrap.frame_body;
      geom.p_O = wrap.p_O;
      geom.u = wrap.u;
      geom.radius = mujoco_cylinder_radius(wrap);
      geom.p_side = wrap.p_O + 2 * wrap.radius * wrap.toward_side;
      wraps[s].push_back({crossing.k, geom});
    }
  }
  return wraps;
}

// The cylinders and sites of `wraps` that belong to `body`.
void write_wrap_geoms(std::string& xml, const std::string& indent, int body,
                      const std::vector<std::vector<std::pair<int, WrapGeom>>>& wraps) {
  for (const auto& strand : wraps) {
    for (const auto& [k, geom] : strand) {
      if (geom.body != body) continue;
      xml += indent + "<geom name=" + quoted(geom.name) +
             " type=\"cylinder\" size=" + quoted(numbers({geom.radius, geom.radius})) +
             " pos=" + quoted(vector_text(geom.p_O)) + " zaxis=" + quoted(vector_text(geom.u)) +
             " contype=\"0\" conaffinity=\"0\" group=\"3\" rgba=\"0.3 0.6 1 0.3\"/>\n";
      xml += indent + "<site name=" + quoted(geom.name + ".side") +
             " pos=" + quoted(vector_text(geom.p_side)) + " size=\"0.0005\"/>\n";
    }
  }
}

// A wrap in its tendon's path: the cylinder, with its side site.
std::string wrap_path(const WrapGeom& geom) {
  return "      <geom geom=" + quoted(geom.name) + " sidesite=" + quoted(geom.name + ".side") +
         "/>\n";
}

}  // namespace

bool has_model_muscles(const Rig& rig) {
  for (const Muscle& muscle : rig.muscles) {
    if (muscle.model) return true;
  }
  return false;
}

std::string mjcf_joint_name(const std::string& joint, const std::string& axis) {
  return joint + "." + axis;
}

std::string mjcf_tendon_name(const Muscle& muscle, std::size_t strand) {
  return muscle.name + "." + std::to_string(strand);
}

std::string mjcf_site_name(const Muscle& muscle, std::size_t strand, std::size_t locator) {
  return mjcf_tendon_name(muscle, strand) + "." + std::to_string(locator);
}

// Appends the bytes of `value` as the machine holds them (MuJoCo reads them back so).
template <typename T>
void append_bytes(std::string& bytes, T value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::vector<MjcfFile> hull_mesh_files(const Rig& rig) {
  std::vector<MjcfFile> files;
  for (std::size_t b = 0; b < rig.bodies.size(); ++b) {
    const ConvexHull& hull = rig.bodies[b].hull;
    std::string bytes;
    bytes.reserve(16 + 12 * (hull.vertices.size() + hull.triangles.size()));
    // nvertex, nnormal, ntexcoord, nface
    for (std::size_t count :
         {hull.vertices.size(), std::size_t{0}, std::size_t{0}, hull.triangles.size()})
      append_bytes(bytes, static_cast<std::int32_t>(count));
    for (const Eigen::Vector3d& v : hull.vertices) {
      for (int k = 0; k < 3; ++k) append_bytes(bytes, static_cast<float>(v[k]));
    }
    for (const std::array<int, 3>& t : hull.triangles) {
      for (int k = 0; k < 3; ++k) append_bytes(bytes, static_cast<std::int32_t>(t[k]));
    }
    files.push_back({hull_file_name(b), std::move(bytes)});
  }
  return files;
}

std::string rig_to_mjcf(const Rig& rig, const MjcfOptions& options) {
  std::string xml = "<mujoco model=" + quoted(rig.name) + ">\n";
  xml += "  <compiler angle=\"radian\"/>\n";
  // Projected Gauss-Seidel: a finger has a handful of constraints (limits, the DIP/PIP
  // coupling), where it reaches the same solution as the default Newton solver in less time
  // (docs/decisions/physics-defaults.md has what was measured).
  const PhysicsOptions& physics = options.physics;
  const Eigen::Vector3d gravity = physics.gravity ? rig.gravity : Eigen::Vector3d::Zero();
  xml += "  <option gravity=" + quoted(vector_text(gravity)) +
         " timestep=" + quoted(number(physics.time_step())) + " integrator=" +
         quoted(physics.integrator == Integrator::Implicit ? "implicit" : "Euler") +
         (physics.constraints == Constraints::Sinew ? " solver=\"PGS\"" : "") + ">\n";
  const bool contacts = physics.model_contacts && !rig.contacts.empty();
  // A mocap base moves without a velocity: its contacts could not carry an object by friction.
  const bool welded_base = contacts && options.mocap_kinematic_root && !rig.bodies.empty() &&
                           rig.bodies.front().kinematic;
  if (!physics.collisions && !contacts) xml += "    <flag contact=\"disable\"/>\n";
  xml += "  </option>\n";
  if (options.constraint_rows && !physics.collisions && !contacts) {
    // Without contacts a constraint row is a joint limit or a coupling, one each at most.
    int rows = static_cast<int>(rig.couplings.size());
    for (const Joint& joint : rig.joints) {
      for (const JointAxis& axis : joint.axes) rows += axis.limited ? 1 : 0;
    }
    xml += "  <size njmax=" + quoted(std::to_string(std::max(rows, 1))) + "/>\n";
  }
  const bool sinew_paths = options.muscle_paths && !options.model_muscles;
  const bool wrapped = sinew_paths && options.joint_wraps && !rig.muscles.empty();
  const auto wraps = wrapped ? wrap_geoms(rig) : decltype(wrap_geoms(rig)){};
  xml += "  <asset>\n";
  const bool bone_geoms = options.bone_geoms || physics.collisions;
  if (bone_geoms) {
    for (const Body& body : rig.bodies) write_mesh(xml, rig, body, options.hull_files);
  }
  if (contacts) write_contact_meshes(xml, rig);
  xml += "  </asset>\n";
  xml += "  <worldbody>\n";
  // Bodies depth first; the rig lists parents before children.
  std::function<void(const Body&, const Eigen::Isometry3d&, const std::string&)> write_body =
      [&](const Body& body, const Eigen::Isometry3d& X_WP, const std::string& indent) {
        const Joint* joint = rig.joint_to(body.name);
        bool root = joint == nullptr;
        xml += indent + "<body name=" + quoted(body.name) +
               pose_attributes(X_WP.inverse() * body.X_WB);
        if (root && body.kinematic && options.mocap_kinematic_root && !welded_base)
          xml += " mocap=\"true\"";
        xml += ">\n";
        std::string inner = indent + "  ";
        const Eigen::Matrix3d& I = body.mass.inertia;
        xml += inner + "<inertial pos=" + quoted(vector_text(body.mass.center_of_mass)) +
               " mass=" + quoted(number(body.mass.mass)) + " fullinertia=" +
               quoted(numbers({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)})) + "/>\n";
        if (root && (!body.kinematic || welded_base))
          xml += inner + "<freejoint name=" + quoted(body.name + ".free") + "/>\n";
        if (joint) write_joint_axes(xml, inner, body, *joint, physics);
        // The bones' hulls touch only each other (collisions); the model's contacts are its own.
        // A hull that collides with nothing is not a collision geom for MuJoCo's compiler,
        // which then leaves out its convex hull (qhull: a fifth of a finger's tracked replay).
        if (bone_geoms) {
          xml += inner + "<geom name=" + quoted(body.name) +
                 " type=\"mesh\" mesh=" + quoted(body.name) +
                 (physics.collisions ? "" : " contype=\"0\" conaffinity=\"0\"") + "/>\n";
        }
        if (contacts) write_contact_geoms(xml, inner, rig, body.name);
        if (sinew_paths) write_locator_sites(xml, inner, rig, body);
        if (options.muscle_paths) write_end_effector_sites(xml, inner, rig, body);
        if (options.model_muscles) write_model_muscle_points(xml, inner, rig, body);
        write_wrap_geoms(xml, inner, static_cast<int>(&body - rig.bodies.data()), wraps);
        for (const Joint& child_joint : rig.joints) {
          if (child_joint.parent == body.name)
            write_body(*rig.find_body(child_joint.child), body.X_WB, inner);
        }
        xml += indent + "</body>\n";
      };
  if (!rig.bodies.empty()) write_body(rig.bodies.front(), Eigen::Isometry3d::Identity(), "    ");
  if (contacts) {
    write_contact_geoms(xml, "    ", rig, "world");
    if (rig.object) write_object(xml, rig);
  }
  if (welded_base) {
    xml += "    <body name=\"sinew.base_target\" mocap=\"true\"" +
           pose_attributes(rig.bodies.front().X_WB) + "/>\n";
  }
  xml += "  </worldbody>\n";
  if (!rig.joints.empty()) {
    xml += "  <contact>\n";
    for (const Joint& joint : rig.joints) {
      xml +=
          "    <exclude body1=" + quoted(joint.parent) + " body2=" + quoted(joint.child) + "/>\n";
    }
    xml += "  </contact>\n";
  }
  if (options.model_muscles && has_model_muscles(rig)) write_model_muscles(xml, rig);
  if (!rig.muscles.empty() && sinew_paths) {
    xml += "  <tendon>\n";
    std::size_t flat = 0;  // the strand's index in muscle_paths' order
    for (const Muscle& muscle : rig.muscles) {
      for (std::size_t s = 0; s < muscle.strands.size(); ++s, ++flat) {
        xml += "    <spatial name=" + quoted(mjcf_tendon_name(muscle, s)) + " width=\"0.0005\">\n";
        for (std::size_t l = 0; l < muscle.strands[s].size(); ++l) {
          if (wrapped) {
            for (const auto& [k, geom] : wraps[flat]) {
              if (k == static_cast<int>(l)) xml += wrap_path(geom);
            }
          }
          xml += "      <site site=" + quoted(mjcf_site_name(muscle, s, l)) + "/>\n";
        }
        xml += "    </spatial>\n";
      }
    }
    xml += "  </tendon>\n";
    xml += "  <actuator>\n";
    for (const Muscle& muscle : rig.muscles) {
      const double share = muscle.max_force / static_cast<double>(muscle.strands.size());
      for (std::size_t s = 0; s < muscle.strands.size(); ++s) {
        xml += "    <general name=" + quoted(mjcf_tendon_name(muscle, s)) +
               " tendon=" + quoted(mjcf_tendon_name(muscle, s)) +
               " ctrllimited=\"true\" ctrlrange=\"0 1\" gainprm=" + quoted(number(-share)) + "/>\n";
      }
    }
    xml += "  </actuator>\n";
  }
  if (!rig.couplings.empty() || welded_base) {
    xml += "  <equality>\n";
    if (welded_base) {
      // As stiff as the joint limits (two steps, critically damped).
      const LimitSoftness& s = kLimitSoftness;
      xml += "    <weld body1=" + quoted(rig.bodies.front().name) +
             " body2=\"sinew.base_target\" solref=" +
             quoted(numbers({s.time_constant_steps * physics.time_step(), s.damping_ratio})) +
             " solimp=" + quoted(numbers({s.impedance_low, s.impedance_high, s.width})) + "/>\n";
    }
    for (const JointCoupling& coupling : rig.couplings) {
      xml +=
          "    <joint joint1=" + quoted(mjcf_joint_name(coupling.joint, coupling.axis)) +
          " joint2=" + quoted(mjcf_joint_name(coupling.reference_joint, coupling.reference_axis)) +
          " polycoef=" + quoted(numbers({0, coupling.ratio, 0, 0, 0})) + "/>\n";
    }
    xml += "  </equality>\n";
  }
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace sinew
