#include "formats/mjcf_import_report.h"

#include <algorithm>
#include <cstdio>

#include <Eigen/Eigenvalues>

namespace sinew {
namespace {

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string scientific(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

std::string list(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

// The largest principal moment of inertia, kg·m².
double largest_moment(const Eigen::Matrix3d& inertia) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues().maxCoeff();
}

const MjcfBody* model_body(const MjcfModel& model, const std::string& name) {
  for (const MjcfBody& body : model.bodies) {
    if (body.name == name) return &body;
  }
  return nullptr;
}

}  // namespace

std::string format_mjcf_import_report(const MjcfModel& model, const Rig& rig,
                                      const MjcfRigReport& report) {
  constexpr double kDegrees = 180 / 3.14159265358979323846;
  std::string out =
      "MJCF import of " + model.source + " (model " + model.name + ") into rig " + rig.name + "\n";
  out += "root: " + report.root +
         "; its base joints (not simulated: they place the root): " + list(report.root_joints) +
         "\n";
  out += "bodies left out (outside the root's subtree): " +
         std::to_string(report.left_out_bodies.size()) + ": " + list(report.left_out_bodies) + "\n";
  out += "\nbodies: " + std::to_string(rig.bodies.size()) + "\n";
  out +=
      "body\tkinematic\thull_vertices\tvolume_cm3\tmass_g\tmodel_mass_g\tlargest_moment_"
      "kgm2\tmodel_largest_moment_kgm2\n";
  for (const Body& body : rig.bodies) {
    const MjcfBody* mjcf = model_body(model, body.name);
    out += body.name + "\t" + (body.kinematic ? "1" : "0") + "\t" +
           std::to_string(body.hull.vertices.size()) + "\t" + fixed(body.mass.volume * 1e6, 3) +
           "\t" + fixed(body.mass.mass * 1e3, 3) + "\t" +
           (mjcf ? fixed(mjcf->mass * 1e3, 3) : "-") + "\t" +
           scientific(largest_moment(body.mass.inertia)) + "\t" +
           (mjcf ? scientific(largest_moment(mjcf->inertia_W)) : "-") + "\n";
  }
  out += "\ncoordinates: " + std::to_string(report.coordinates.size()) + "\n";
  out +=
      "joint.axis\tmujoco_joint\tlower_deg\tupper_deg\tstiffness\tdamping\tmodel_damping\tmodel_"
      "armature\n";
  for (const MjcfRigReport::Coordinate& coordinate : report.coordinates) {
    const JointAxis* axis = nullptr;
    for (const JointAxis& a : rig.find_joint(coordinate.joint)->axes) {
      if (a.name == coordinate.axis) axis = &a;
    }
    const MjcfJoint* mjcf = nullptr;
    for (const MjcfJoint& j : model.joints) {
      if (j.name == coordinate.mjcf_joint) mjcf = &j;
    }
    const double scale = axis->kind == JointAxis::Kind::Rotation ? kDegrees : 1;
    out += coordinate.joint + "." + coordinate.axis + "\t" + coordinate.mjcf_joint + "\t" +
           (axis->limited ? fixed(axis->lower * scale, 2) + "\t" + fixed(axis->upper * scale, 2)
                          : "free\tfree") +
           "\t" + scientific(axis->stiffness) + "\t" + scientific(axis->damping) + "\t" +
           (mjcf ? scientific(mjcf->damping) + "\t" + scientific(mjcf->armature) : "-\t-") + "\n";
  }
  out += "\nmuscles: " + std::to_string(rig.muscles.size()) + "\n";
  out += "muscle\ttendon\tactuator\tforce_N\tlocators\tbodies\n";
  std::vector<std::string> not_muscles;  // rig muscles the native model cannot drive
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    const Muscle& muscle = rig.muscles[m];
    std::string kind = "-";
    for (const MjcfActuator& actuator : model.actuators) {
      if (actuator.name == muscle.name) kind = actuator_kind_name(actuator.kind);
    }
    if (!muscle.model) not_muscles.push_back(muscle.name + " (" + kind + ")");
    std::vector<std::string> bodies;
    for (const MuscleLocator& locator : muscle.strands.front()) {
      if (bodies.empty() || bodies.back() != locator.body) bodies.push_back(locator.body);
    }
    out += muscle.name + "\t" + report.muscle_tendons[m] + "\t" + kind + "\t" +
           fixed(muscle.max_force, 3) + "\t" + std::to_string(muscle.strands.front().size()) +
           "\t" + list(bodies) + "\n";
  }
  out += "the model's own muscles (--muscle-model native drives them): " +
         std::to_string(rig.muscles.size() - not_muscles.size()) + " of " +
         std::to_string(rig.muscles.size()) +
         (not_muscles.empty() ? std::string()
                              : "; not: " + list(not_muscles) + " (native refuses this rig)") +
         "\n";
  out += "muscles left out: " + std::to_string(report.left_out_muscles.size()) + "\n";
  for (const std::string& why : report.left_out_muscles) out += "  " + why + "\n";
  out += "\npath points moved onto the root (on bodies above it, as they lie at rest): " +
         std::to_string(report.points_moved_to_root) + "\n";
  out += "via points from wrapping geoms (where the path touched them at the reference pose): " +
         std::to_string(report.wrap_points) + "\n";
  out += "wrapping geoms the path did not touch at the reference pose (no via point): " +
         std::to_string(report.wraps_untouched) + "\n";
  if (!rig.end_effectors.empty()) out += "\n";
  for (std::size_t e = 0; e < rig.end_effectors.size(); ++e) {
    const EndEffector& end = rig.end_effectors[e];
    const MjcfRigReport::EndPoint& point = report.end_points[e];
    out += "end effector: " + end.name + " on " + end.body + ", chain from " +
           end.chain_start_joint + ", at ";
    if (end.point == EndEffector::Point::Site) {
      out += "site " + end.site + ", " + fixed(point.from_farthest_vertex * 1e3, 3) +
             " mm from the hull vertex farthest from its joint\n";
    } else if (!point.candidate_sites.empty()) {
      out += "the hull vertex farthest from its joint, not guessing among " + end.body + "'s " +
             std::to_string(point.candidate_sites.size()) + " sites that no tendon uses (" +
             list(point.candidate_sites) + "): take one with --end-effector " + end.body +
             ":SITE\n";
    } else {
      out += "the hull vertex farthest from its joint (no site on " + end.body +
             " is free of tendons)\n";
    }
  }
  if (rig.object) {
    out += "\nobject: " + rig.object->name + ", " + fixed(rig.object->mass.mass * 1e3, 1) +
           " g, free from where the model places it\n";
  }
  if (const std::optional<MjcfContactReport>& contacts = report.contacts) {
    out += "\ncontact geoms: " + std::to_string(contacts->on_bodies) + " on the rig's bodies, " +
           std::to_string(contacts->on_object) + " on the object, " +
           std::to_string(contacts->in_world) +
           " in the world; left out: " + std::to_string(contacts->left_out.size()) + "\n";
    for (const std::string& why : contacts->left_out) out += "  " + why + "\n";
  }
  return out;
}

std::string format_tendon_length_errors(const std::string& title,
                                        const std::vector<TendonLengthError>& errors) {
  std::string out = "\n" + title + "\n";
  out += "muscle\ttendon\tmean_length_mm\tmax_error_mm\trms_error_mm\tmax_error_%\trms_error_%\n";
  double max_error = 0, max_relative = 0, mean_rms = 0, mean_rms_relative = 0;
  std::string worst;
  for (const TendonLengthError& e : errors) {
    out += e.muscle + "\t" + e.tendon + "\t" + fixed(e.mean_length * 1e3, 2) + "\t" +
           fixed(e.max_error * 1e3, 3) + "\t" + fixed(e.rms_error * 1e3, 3) + "\t" +
           fixed(e.max_relative * 100, 3) + "\t" + fixed(e.rms_relative * 100, 3) + "\n";
    if (e.max_error > max_error) worst = e.muscle;
    max_error = std::max(max_error, e.max_error);
    max_relative = std::max(max_relative, e.max_relative);
    mean_rms += e.rms_error / static_cast<double>(errors.size());
    mean_rms_relative += e.rms_relative / static_cast<double>(errors.size());
  }
  out += "all muscles: max error " + fixed(max_error * 1e3, 3) + " mm (" + worst + "), max " +
         fixed(max_relative * 100, 3) + " %; mean of the RMS errors " + fixed(mean_rms * 1e3, 3) +
         " mm, " + fixed(mean_rms_relative * 100, 3) + " %\n";
  return out;
}

}  // namespace sinew
