#include "lib/control/static_optimization.h"

#include <limits>

#include <catch2/catch.hpp>

#include "lib/muscle/muscle_drive.h"
#include "lib/physics/physics_world.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;

namespace {

struct Solved {
  Eigen::VectorXd a;
  TrackedFrame frame;
};

// The box finger at rest, every joint at its 0° lower limit, and its static optimisation
// started on a world of it: one replay's solves.
struct BoxFingerAtRest {
  explicit BoxFingerAtRest(bool gravity) {
    PhysicsOptions options;
    options.gravity = gravity;
    world = make_physics_world(rig, options);
    muscles.start(*world, drive);
    for (const Body& body : rig.bodies) X_WB.push_back(body.X_WB);
  }
  // The activations (flexor, extensor) for the accelerations `qacc`.
  Solved solve(const Eigen::VectorXd& qacc) {
    Solved solved;
    solved.a.resize(static_cast<Eigen::Index>(rig.muscles.size()));
    solved.frame = muscles.solve(qacc, 0, X_WB, {}, solved.a);
    return solved;
  }

  const Rig rig = test::box_finger();
  std::unique_ptr<PhysicsWorld> world;
  const MuscleDrive drive{rig, MuscleDriveSettings()};
  StaticOptimization muscles{rig, MuscleModel::ViaPoint, default_torque_weight};
  std::vector<Eigen::Isometry3d> X_WB;
};

Solved solve_at_rest(const Eigen::VectorXd& qacc, bool gravity) {
  return BoxFingerAtRest(gravity).solve(qacc);
}

}  // namespace

TEST_CASE("a joint pressed into its limit needs no torque: the limit holds it",
          "[static_optimization]") {
  // Extension, into the limits: the limits give it, the muscles nothing.
  const Solved into = solve_at_rest(Eigen::Vector3d::Constant(-50), false);
  CHECK(into.a.isZero());
  CHECK(into.frame.needed_torque == Approx(0).margin(1e-12));
  CHECK(into.frame.unmet_torque == Approx(0).margin(1e-12));
  // Flexion, away from them: the flexor pulls.
  const Solved away = solve_at_rest(Eigen::Vector3d::Constant(50), false);
  CHECK(away.a[0] > 0.001);
  CHECK(away.a[1] == 0);
  CHECK(away.frame.needed_torque > 1e-4);
}

TEST_CASE("a limit holds only its own side: gravity pulling a joint off it is the muscles' to hold",
          "[static_optimization]") {
  // Gravity flexes the finger, off its extension limits: the extensor holds it. Kept still,
  // its one pull cannot match gravity at all three joints at once; pressed into the limits, it
  // may press the joints it over-extends, and it misses (nearly) nothing.
  const Solved still = solve_at_rest(Eigen::Vector3d::Zero(), true);
  const Solved into = solve_at_rest(Eigen::Vector3d::Constant(-50), true);
  CHECK(still.a[0] == 0);
  CHECK(still.a[1] > 1e-3);
  CHECK(into.a[0] == 0);
  CHECK(into.a[1] > still.a[1]);
  CHECK(into.frame.needed_torque == Approx(still.frame.needed_torque).epsilon(1e-12));
  CHECK(still.frame.unmet_torque > 1e-5);
  CHECK(into.frame.unmet_torque < 0.1 * still.frame.unmet_torque);
}

TEST_CASE("a pose gone to NaN (a replay blown up) leaves the muscles at rest",
          "[static_optimization]") {
  BoxFingerAtRest finger(false);
  REQUIRE(finger.solve(Eigen::Vector3d::Constant(50)).a[0] > 0.001);  // the flexor pulls
  finger.X_WB.back().translation().setConstant(std::numeric_limits<double>::quiet_NaN());
  const Solved blown = finger.solve(Eigen::Vector3d::Constant(50));
  CHECK(blown.a.allFinite());
  CHECK(blown.a.isZero());
}

TEST_CASE("each frame starts from the one before, and reaches the same activations as from rest",
          "[static_optimization]") {
  BoxFingerAtRest finger(false);
  CHECK(finger.solve(Eigen::Vector3d::Constant(50)).a[0] > 0.001);
  const Eigen::VectorXd second = finger.solve(Eigen::Vector3d(20, 80, 10)).a;
  finger.muscles.start(*finger.world, finger.drive);  // a new replay: from rest again
  const Eigen::VectorXd fresh = finger.solve(Eigen::Vector3d(20, 80, 10)).a;
  CHECK((second - fresh).lpNorm<Eigen::Infinity>() <= 1e-9);
}
