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

TEST_CASE("the thesis model puts tension·(n̂ + t̂) at every locator, the normal alone at the origin") {
  TwoBodies s;
  std::vector<PointForce> forces;
  muscle_forces(muscle_paths(s.rig), MuscleModel::Thesis, s.X_WB, Eigen::VectorXd::Constant(1, 2.0), forces);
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
  muscle_forces(muscle_paths(s.rig), MuscleModel::ViaPoint, s.X_WB, Eigen::VectorXd::Constant(1, 2.0), forces);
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
  muscle_forces(muscle_paths(s.rig), MuscleModel::ViaPoint, s.X_WB, Eigen::VectorXd::Constant(1, 3.0), forces);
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
  muscle_forces(muscle_paths(s.rig), MuscleModel::ViaPoint, s.X_WB, Eigen::VectorXd::Constant(1, 2.0), forces);
  REQUIRE(forces.size() == 4);
  for (const PointForce& f : forces) CHECK(f.force_W.norm() == Approx(1));
}

TEST_CASE("muscle model names read back") {
  for (MuscleModel model : {MuscleModel::Thesis, MuscleModel::ViaPoint}) {
    CHECK(parse_muscle_model(muscle_model_name(model)) == model);
  }
  CHECK_FALSE(parse_muscle_model("hill"));
}
