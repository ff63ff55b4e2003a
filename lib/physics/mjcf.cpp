#include "lib/physics/mjcf.h"

#include <charconv>
#include <functional>

#include <Eigen/Geometry>

#include "lib/core/xml_text.h"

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

void write_mesh(std::string& xml, const Body& body) {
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

void write_joint_axes(std::string& xml, const std::string& indent, const Body& body,
                      const Joint& joint) {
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
           " damping=" + quoted(number(axis.damping)) + "/>\n";
  }
}

void write_sites(std::string& xml, const std::string& indent, const Rig& rig, const Body& body) {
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
  for (const EndEffector& end : rig.end_effectors) {
    if (end.body != body.name) continue;
    xml += indent + "<site name=" + quoted(end.name) + " pos=" + quoted(vector_text(end.p_BE_B)) +
           " size=\"0.0015\" rgba=\"1 0.5 0 1\"/>\n";
  }
}

}  // namespace

std::string mjcf_joint_name(const std::string& joint, const std::string& axis) {
  return joint + "." + axis;
}

std::string mjcf_tendon_name(const Muscle& muscle, std::size_t strand) {
  return muscle.name + "." + std::to_string(strand);
}

std::string mjcf_site_name(const Muscle& muscle, std::size_t strand, std::size_t locator) {
  return mjcf_tendon_name(muscle, strand) + "." + std::to_string(locator);
}

std::string rig_to_mjcf(const Rig& rig, const MjcfOptions& options) {
  std::string xml = "<mujoco model=" + quoted(rig.name) + ">\n";
  xml += "  <compiler angle=\"radian\"/>\n";
  xml += "  <option gravity=" + quoted(vector_text(rig.gravity)) +
         " timestep=" + quoted(number(options.timestep)) + "/>\n";
  xml += "  <asset>\n";
  for (const Body& body : rig.bodies) write_mesh(xml, body);
  xml += "  </asset>\n";
  xml += "  <worldbody>\n";
  // Bodies depth first; the rig lists parents before children.
  std::function<void(const Body&, const Eigen::Isometry3d&, const std::string&)> write_body =
      [&](const Body& body, const Eigen::Isometry3d& X_WP, const std::string& indent) {
        const Joint* joint = rig.joint_to(body.name);
        bool root = joint == nullptr;
        xml += indent + "<body name=" + quoted(body.name) +
               pose_attributes(X_WP.inverse() * body.X_WB);
        if (root && body.kinematic && options.mocap_kinematic_root) xml += " mocap=\"true\"";
        xml += ">\n";
        std::string inner = indent + "  ";
        const Eigen::Matrix3d& I = body.mass.inertia;
        xml += inner + "<inertial pos=" + quoted(vector_text(body.mass.center_of_mass)) +
               " mass=" + quoted(number(body.mass.mass)) + " fullinertia=" +
               quoted(numbers({I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)})) + "/>\n";
        if (root && !body.kinematic)
          xml += inner + "<freejoint name=" + quoted(body.name + ".free") + "/>\n";
        if (joint) write_joint_axes(xml, inner, body, *joint);
        xml += inner + "<geom name=" + quoted(body.name) +
               " type=\"mesh\" mesh=" + quoted(body.name) + "/>\n";
        if (options.muscle_paths) write_sites(xml, inner, rig, body);
        for (const Joint& child_joint : rig.joints) {
          if (child_joint.parent == body.name)
            write_body(*rig.find_body(child_joint.child), body.X_WB, inner);
        }
        xml += indent + "</body>\n";
      };
  if (!rig.bodies.empty()) write_body(rig.bodies.front(), Eigen::Isometry3d::Identity(), "    ");
  xml += "  </worldbody>\n";
  if (!rig.joints.empty()) {
    xml += "  <contact>\n";
    for (const Joint& joint : rig.joints) {
      xml +=
          "    <exclude body1=" + quoted(joint.parent) + " body2=" + quoted(joint.child) + "/>\n";
    }
    xml += "  </contact>\n";
  }
  if (!rig.muscles.empty() && options.muscle_paths) {
    xml += "  <tendon>\n";
    for (const Muscle& muscle : rig.muscles) {
      for (std::size_t s = 0; s < muscle.strands.size(); ++s) {
        xml += "    <spatial name=" + quoted(mjcf_tendon_name(muscle, s)) + " width=\"0.0005\">\n";
        for (std::size_t l = 0; l < muscle.strands[s].size(); ++l) {
          xml += "      <site site=" + quoted(mjcf_site_name(muscle, s, l)) + "/>\n";
        }
        xml += "    </spatial>\n";
      }
    }
    xml += "  </tendon>\n";
  }
  if (!rig.couplings.empty()) {
    xml += "  <equality>\n";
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
