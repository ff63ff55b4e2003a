#include "tests/unit/test_rigs.h"

#include <cmath>

#include "lib/geometry/mass_properties.h"

namespace sinew::test {
namespace {

// A box body of the given extent along −x from x_start, centred on y = z = 0; its frame B
// has the world's axes and its origin at the box's centre (its centre of mass).
Body box(const std::string& name, double x_start, double length, bool kinematic) {
  Body body;
  body.name = name;
  body.kinematic = kinematic;
  body.X_WB.translation() = Eigen::Vector3d(x_start - length / 2, 0, 0);
  const double h = 0.005;
  const double l = length / 2;
  for (int i = 0; i < 8; ++i) {
    body.hull.vertices.emplace_back(i & 1 ? l : -l, i & 2 ? h : -h, i & 4 ? h : -h);
  }
  // Two outward-wound triangles per face.
  body.hull.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                         {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  body.mass = mass_properties(body.hull, 1900);
  return body;
}

Joint hinge(const std::string& name, const std::string& parent, const std::string& child, double x,
            double upper_deg) {
  Joint joint;
  joint.name = name;
  joint.parent = parent;
  joint.child = child;
  joint.X_WJ.translation() = Eigen::Vector3d(x, 0, 0);
  JointAxis axis;
  axis.name = "flexion";
  axis.axis_J = Eigen::Vector3d::UnitZ();
  axis.lower = 0;
  axis.upper = upper_deg * M_PI / 180;
  axis.stiffness = 0.02;
  axis.damping = 0.002;
  joint.axes.push_back(axis);
  return joint;
}

// A tendon from the base to the distal phalanx on the side `side` (+1 dorsal, −1 palmar),
// with a locator near each end of every bone.
Muscle tendon(const std::string& name, const Rig& rig, double side) {
  Muscle muscle;
  muscle.name = name;
  muscle.max_force = 10;
  std::vector<MuscleLocator> strand;
  for (const Body& body : rig.bodies) {
    const double half = std::abs(body.hull.vertices[1].x());
    for (double along : {0.8 * half, -0.8 * half}) {
      MuscleLocator locator;
      locator.body = body.name;
      locator.p_BL_B = Eigen::Vector3d(along, side * 0.005, 0);
      locator.normal_B = Eigen::Vector3d(0, side, 0);
      locator.height = 0.005;
      strand.push_back(locator);
    }
  }
  muscle.strands.push_back(strand);
  return muscle;
}

}  // namespace

Rig box_finger() {
  Rig rig;
  rig.name = "box-finger";
  // 1 mm gaps between the bones, a joint in the middle of each.
  rig.bodies = {box("Base", 0.051, 0.05, true), box("Proximal", 0, 0.04, false),
                box("Middle", -0.041, 0.025, false), box("Distal", -0.067, 0.02, false)};
  rig.joints = {hinge("MCP", "Base", "Proximal", 0.0005, 90),
                hinge("PIP", "Proximal", "Middle", -0.0405, 110),
                hinge("DIP", "Middle", "Distal", -0.0665, 90)};
  rig.muscles = {tendon("flexor", rig, -1), tendon("extensor", rig, 1)};
  EndEffector tip;
  tip.name = "tip";
  tip.body = "Distal";
  tip.p_BE_B = Eigen::Vector3d(-0.01, 0, 0);
  tip.chain_start_joint = "MCP";
  rig.end_effectors = {tip};
  return rig;
}

Rig two_box_fingers() {
  Rig rig = box_finger();
  rig.name = "two-box-fingers";
  const Rig first = rig;
  const Eigen::Vector3d offset(0, 0, 0.03);
  auto second = [](const std::string& name) { return name == "Base" ? name : name + "2"; };
  for (std::size_t b = 1; b < first.bodies.size(); ++b) {
    Body body = first.bodies[b];
    body.name = second(body.name);
    body.X_WB.translation() += offset;
    rig.bodies.push_back(body);
  }
  for (Joint joint : first.joints) {
    joint.name = second(joint.name);
    joint.parent = second(joint.parent);
    joint.child = second(joint.child);
    joint.X_WJ.translation() += offset;
    rig.joints.push_back(joint);
  }
  for (Muscle muscle : first.muscles) {
    muscle.name = second(muscle.name);
    for (MuscleLocator& locator : muscle.strands.front()) {
      if (locator.body == "Base") locator.p_BL_B += offset;
      locator.body = second(locator.body);
    }
    rig.muscles.push_back(muscle);
  }
  EndEffector tip = first.end_effectors.front();
  tip.name = "tip2";
  tip.body = "Distal2";
  tip.chain_start_joint = "MCP2";
  rig.end_effectors.push_back(tip);
  return rig;
}

}  // namespace sinew::test
