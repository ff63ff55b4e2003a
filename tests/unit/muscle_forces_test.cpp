#include <cmath>

#include <catch2/catch.hpp>

#include "lib/muscle/muscle_forces.h"

using namespace sinew;
using Eigen::Vector3d;

namespace {

MuscleLocator locator(const std::string& body, Vector3d p_B, Vector3d normal_B, double height = 0) {
  MuscleLocator l;
  l.body = body;
  l.p_BL_B = p_B;
  l.normal_B = normal_B;
  l.height = height;
  return l;
}

// Two bodies: A at the origin, B at (1, 0, 0) turned 90° about z. One muscle from A to B.
struct TwoBodies {
  Rig rig;
  std::vector<Eigen::Isometry3d> X_WB;
  TwoBodies() {
    rig.bodies.resize(2);
    rig.bodies[0].name = "A";
    rig.bodies[1].name = "B";
    Muscle muscle;
    muscle.name = "m";
    muscle.max_force = 4;
    muscle.strands.push_back({locator("A", Vector3d::Zero(), Vector3d::UnitY()),
                              locator("B", Vector3d(1, 0, 0), Vector3d::UnitY(), 0.5)});
    rig.muscles.push_back(muscle);
    Eigen::Isometry3d X_WB_B = Eigen::Isometry3d::Identity();
    X_WB_B.translate(Vector3d(1, 0, 0));
    X_WB_B.rotate(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
    X_WB = {Eigen::Isometry3d::Identity(), X_WB_B};
  }
};

Vector3d total_force(const std::vector<PointForce>& forces) {
  Vector3d sum = Vector3d::Zero();
  for (const PointForce& f : forces) sum += f.force_W;
  return sum;
}

Vector3d total_torque_about_origin(const std::vector<PointForce>& forces) {
  Vector3d sum = Vector3d::Zero();
  for (const PointForce& f : forces) sum += f.p_W.cross(f.force_W);
  return sum;
}

}  // namespace

TEST_CASE("tendon paths resolve bodies and lift points by the locator height") {
  TwoBodies s;
  const MusclePaths paths = muscle_paths(s.rig);
  REQUIRE(paths.strands.size() == 1);
  CHECK(paths.strands[0].points[1].body == 1);
  CHECK(paths.strands[0].points[1].p_BT_B.isApprox(Vector3d(1, 0.5, 0)));
}

TEST_CASE("tendon paths reject locators on missing bodies and one-locator strands") {
  TwoBodies s;
  s.rig.muscles[0].strands[0][1].body = "C";
  CHECK_THROWS_WITH(muscle_paths(s.rig), Catch::Contains("body C"));
  s.rig.muscles[0].strands[0].resize(1);
  CHECK_THROWS_WITH(muscle_paths(s.rig), Catch::Contains("origin and an insertion"));
}

TEST_CASE(
    "the thesis model puts tension·(n̂ + t̂) at every locator, the normal alone at the origin") {
  TwoBodies s;
  std::vector<PointForce> forces;
  muscle_forces(muscle_paths(s.rig), MuscleModel::Thesis, s.X_WB, Eigen::VectorXd::Constant(1, 2.0),
                forces);
  REQUIRE(forces.size() == 2);
  CHECK(forces[0].body == 0);
  CHECK(forces[0].force_W.isApprox(Vector3d(0, 2, 0)));
  // The insertion's tendon point (1, 0.5, 0) in B is (0.5, 1, 0) in W; its normal y_B is −x_W;
  // the tangent runs to the origin: (−0.5, −1, 0)/√1.25.
  CHECK(forces[1].body == 1);
  CHECK(forces[1].p_W.isApprox(Vector3d(0.5, 1, 0)));
  const Vector3d tangent = Vector3d(-0.5, -1, 0) / std::sqrt(1.25);
  CHECK(forces[1].force_W.isApprox(2 * (Vector3d(-1, 0, 0) + tangent)));
}

TEST_CASE("the via-point model's forces are equal and opposite along the segment") {
  TwoBodies s;
  std::vector<PointForce> forces;
  muscle_forces(muscle_paths(s.rig), MuscleModel::ViaPoint, s.X_WB,
                Eigen::VectorXd::Constant(1, 2.0), forces);
  REQUIRE(forces.size() == 2);
  CHECK(forces[0].body == 1);
  CHECK(forces[0].force_W.isApprox(2 * Vector3d(-0.5, -1, 0) / std::sqrt(1.25)));
  CHECK(forces[1].body == 0);
  CHECK(forces[1].p_W.isApprox(Vector3d::Zero()));
  CHECK(total_force(forces).norm() < 1e-12);
  CHECK(total_torque_about_origin(forces).norm() < 1e-12);
}

TEST_CASE("via-point forces cancel over a path with several segments and bodies") {
  TwoBodies s;
  s.rig.bodies.push_back(s.rig.bodies[1]);
  s.rig.bodies[2].name = "C";
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translate(Vector3d(2, 0.3, -0.1));
  s.X_WB.push_back(X_WC);
  auto& strand = s.rig.muscles[0].strands[0];
  strand.insert(strand.begin() + 1, locator("A", Vector3d(0.8, 0.1, 0), Vector3d::UnitY()));
  strand.push_back(locator("C", Vector3d(0.2, 0.1, 0), Vector3d::UnitY(), 0.05));
  std::vector<PointForce> forces;
  muscle_forces(muscle_paths(s.rig), MuscleModel::ViaPoint, s.X_WB,
                Eigen::VectorXd::Constant(1, 3.0), forces);
  CHECK(forces.size() == 4);  // A–A is skipped: two segments across bodies, two forces each
  CHECK(total_force(forces).norm() < 1e-12);
  CHECK(total_torque_about_origin(forces).norm() < 1e-12);
  for (const PointForce& f : forces) CHECK(f.force_W.norm() == Approx(3));
}

TEST_CASE("muscles only pull: zero or negative tension gives no force") {
  TwoBodies s;
  std::vector<PointForce> forces{{0, Vector3d::Ones(), Vector3d::Ones()}};
  for (MuscleModel model : {MuscleModel::Thesis, MuscleModel::ViaPoint}) {
    muscle_forces(muscle_paths(s.rig), model, s.X_WB, Eigen::VectorXd::Zero(1), forces);
    CHECK(forces.empty());
    muscle_forces(muscle_paths(s.rig), model, s.X_WB, Eigen::VectorXd::Constant(1, -1.0), forces);
    CHECK(forces.empty());
  }
}

TEST_CASE("a muscle of two strands gives each half its tension") {
  TwoBodies s;
  s.rig.muscles[0].strands.push_back(s.rig.muscles[0].strands[0]);
  std::vector<PointForce> forces;
  muscle_forces(muscle_paths(s.rig), MuscleModel::ViaPoint, s.X_WB,
                Eigen::VectorXd::Constant(1, 2.0), forces);
  REQUIRE(forces.size() == 4);
  for (const PointForce& f : forces) CHECK(f.force_W.norm() == Approx(1));
}

TEST_CASE("muscle model names read back") {
  for (MuscleModel model :
       {MuscleModel::Thesis, MuscleModel::ViaPoint, MuscleModel::Straight, MuscleModel::Wrapped}) {
    CHECK(parse_muscle_model(muscle_model_name(model)) == model);
  }
  CHECK_FALSE(parse_muscle_model("hill"));
}

namespace {

// Two bodies joined by a hinge about z through the origin: P (origin at (−3, 0, 0)) and C
// (origin at (3, 0, 0)), both with the world's axes at rest. A flexor runs 1 below the axis
// from (−2, −1) on P to (2, −1) on C: its rest moment arm, and the radius it is held at, is 1.
struct Hinged {
  Rig rig;
  Hinged() {
    rig.bodies.resize(2);
    rig.bodies[0].name = "P";
    rig.bodies[0].X_WB.translation() = Vector3d(-3, 0, 0);
    rig.bodies[1].name = "C";
    rig.bodies[1].X_WB.translation() = Vector3d(3, 0, 0);
    Joint joint;
    joint.name = "J";
    joint.parent = "P";
    joint.child = "C";
    joint.axes = joint_type_axes(JointType::Revolute);
    rig.joints.push_back(joint);
    Muscle muscle;
    muscle.name = "flexor";
    muscle.max_force = 1;
    muscle.strands.push_back({locator("P", Vector3d(1, -1, 0), -Vector3d::UnitY()),
                              locator("C", Vector3d(-1, -1, 0), -Vector3d::UnitY())});
    rig.muscles.push_back(muscle);
  }
  // The bodies with C flexed by `degrees` (clockwise about z, towards −y).
  std::vector<Eigen::Isometry3d> bent(double degrees) const {
    const Eigen::Isometry3d turn(Eigen::AngleAxisd(-degrees * M_PI / 180, Vector3d::UnitZ()));
    return {rig.bodies[0].X_WB, turn * rig.bodies[1].X_WB};
  }
};

// The moment about z through the origin (the hinge) of the forces on body `body`.
double hinge_torque(const std::vector<PointForce>& forces, int body) {
  double torque = 0;
  for (const PointForce& f : forces) {
    if (f.body == body) torque += f.p_W.cross(f.force_W).z();
  }
  return torque;
}

}  // namespace

TEST_CASE("a segment over a hinge is held at its rest moment arm") {
  Hinged s;
  const MusclePaths paths = muscle_paths(s.rig);
  REQUIRE(paths.strands[0].crossings.size() == 1);
  const std::optional<JointWrap>& wrap = paths.strands[0].crossings[0].wrap;
  REQUIRE(wrap);
  CHECK(wrap->radius == Approx(1));
  CHECK(wrap->side == 1);
  const Eigen::VectorXd tension = Eigen::VectorXd::Constant(1, 2.0);
  std::vector<PointForce> held, straight;
  // At rest both models pull with 2 N at 1: −2 N·m on C (flexion turns it clockwise).
  muscle_forces(paths, MuscleModel::ViaPoint, s.bent(0), tension, held);
  CHECK(hinge_torque(held, 1) == Approx(-2));
  // At 150° the straight segment's line has swung through the axis (at 126.87°, where the
  // two points line up with it) and extends the joint; held, the tendon still flexes it with
  // 2 N at 1, equal and opposite on the two bodies along one line.
  muscle_forces(paths, MuscleModel::ViaPoint, s.bent(150), tension, held);
  muscle_forces(paths, MuscleModel::Straight, s.bent(150), tension, straight);
  CHECK(hinge_torque(held, 1) == Approx(-2));
  CHECK(hinge_torque(straight, 1) > 0);
  CHECK(total_force(held).norm() < 1e-12);
  CHECK(total_torque_about_origin(held).norm() < 1e-12);
  // At 30° the straight segment bowstrings (its line passes 1.48356 from the axis): both models
  // pull along it.
  muscle_forces(paths, MuscleModel::ViaPoint, s.bent(30), tension, held);
  muscle_forces(paths, MuscleModel::Straight, s.bent(30), tension, straight);
  CHECK(hinge_torque(held, 1) == Approx(hinge_torque(straight, 1)));
  CHECK(hinge_torque(held, 1) == Approx(-2 * 1.4835639).epsilon(1e-6));
}

TEST_CASE("the wrapped model has no pulley: the flexor runs straight past the corner") {
  Hinged s;
  const MusclePaths paths = muscle_paths(s.rig);
  const Eigen::VectorXd tension = Eigen::VectorXd::Constant(1, 2.0);
  std::vector<PointForce> wrapped, straight;
  // At rest and at 30° (bowstrung) the segment clears the cylinder: both pull along it.
  for (double degrees : {0.0, 30.0}) {
    muscle_forces(paths, MuscleModel::Wrapped, s.bent(degrees), tension, wrapped);
    muscle_forces(paths, MuscleModel::Straight, s.bent(degrees), tension, straight);
    CHECK(hinge_torque(wrapped, 1) == Approx(hinge_torque(straight, 1)));
  }
  // At 150° the segment's point nearest the axis (its middle) lies outside the cylinder on the
  // flexor's side: MuJoCo's rule runs it straight, and it extends the joint.
  muscle_forces(paths, MuscleModel::Wrapped, s.bent(150), tension, wrapped);
  muscle_forces(paths, MuscleModel::Straight, s.bent(150), tension, straight);
  CHECK(hinge_torque(wrapped, 1) == Approx(hinge_torque(straight, 1)));
  CHECK(hinge_torque(wrapped, 1) > 0);
}

TEST_CASE("the wrapped model holds a segment over the convex side at its rest moment arm") {
  // The flexor turned into an extensor: the child bent the other way (−60°) puts the joint's
  // convex side under the tendon, which wraps the cylinder there (radius 1, a hair less).
  Hinged s;
  const MusclePaths paths = muscle_paths(s.rig);
  std::vector<PointForce> wrapped, straight;
  muscle_forces(paths, MuscleModel::Wrapped, s.bent(-60), Eigen::VectorXd::Constant(1, 2.0),
                wrapped);
  muscle_forces(paths, MuscleModel::Straight, s.bent(-60), Eigen::VectorXd::Constant(1, 2.0),
                straight);
  CHECK(hinge_torque(wrapped, 1) == Approx(-2).epsilon(1e-5));
  CHECK(std::abs(hinge_torque(straight, 1)) < 1.9);
  CHECK(total_force(wrapped).norm() < 1e-12);
}

TEST_CASE("a path that runs from the child to the parent is held the same") {
  Hinged s;
  std::vector<MuscleLocator>& strand = s.rig.muscles[0].strands[0];
  std::swap(strand[0], strand[1]);
  const MusclePaths paths = muscle_paths(s.rig);
  REQUIRE(paths.strands[0].crossings[0].wrap);
  CHECK_FALSE(paths.strands[0].crossings[0].parent_first);
  CHECK(paths.strands[0].crossings[0].wrap->side == 1);  // measured from the parent's point
  std::vector<PointForce> held;
  muscle_forces(paths, MuscleModel::ViaPoint, s.bent(150), Eigen::VectorXd::Constant(1, 2.0), held);
  CHECK(hinge_torque(held, 1) == Approx(-2));
  CHECK(total_force(held).norm() < 1e-12);
  CHECK(total_torque_about_origin(held).norm() < 1e-12);
}

TEST_CASE("segments that do not pass over a joint are not held") {
  // Both locators beyond the axis (the segment's nearest point to it lies past its start).
  Hinged s;
  s.rig.muscles[0].strands[0][0].p_BL_B = Vector3d(3.5, -1, 0);  // (0.5, −1) in W
  CHECK_FALSE(muscle_paths(s.rig).strands[0].crossings[0].wrap);
  // Bodies joined by no joint.
  Hinged apart;
  apart.rig.joints.clear();
  CHECK_FALSE(muscle_paths(apart.rig).strands[0].crossings[0].wrap);
}
