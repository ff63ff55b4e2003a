#include <cmath>

#include <catch2/catch.hpp>

#include "lib/physics/physics_world.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;
using Eigen::Vector3d;

namespace {

PhysicsOptions options_without_gravity() {
  PhysicsOptions options;
  options.gravity = false;
  return options;
}

void run(PhysicsWorld& world, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / world.options().time_step()));
  for (int i = 0; i < steps; ++i) world.step();
}

}  // namespace

TEST_CASE("a world starts at the rig's rest pose, at rest") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  for (std::size_t b = 0; b < rig.bodies.size(); ++b) {
    CHECK(world->body_pose(static_cast<int>(b)).isApprox(rig.bodies[b].X_WB, 1e-12));
  }
  CHECK(world->joint_positions() == Eigen::Vector3d::Zero());
  CHECK(world->joint_velocities() == Eigen::Vector3d::Zero());
  CHECK(world->time() == 0);
  CHECK(joint_coordinates(rig).size() == 3);
  CHECK(coordinate_name(rig, joint_coordinates(rig)[1]) == "PIP.flexion");
}

TEST_CASE("gravity bends the finger towards the palm; without it the finger stays") {
  const Rig rig = test::box_finger();
  const auto falling = make_physics_world(rig, PhysicsOptions{});
  const auto floating = make_physics_world(rig, options_without_gravity());
  run(*falling, 0.5);
  run(*floating, 0.5);
  CHECK(falling->time() == Approx(0.5));
  CHECK(falling->joint_positions()[0] > 0.01);
  CHECK(floating->joint_positions().norm() < 1e-12);
}

TEST_CASE(
    "a force at a point turns the finger about its joints, and kinematic bodies ignore forces") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, options_without_gravity());
  const Vector3d tip = rig.bodies[3].X_WB * Vector3d(-0.01, 0, 0);
  for (int i = 0; i < 30; ++i) {
    world->apply_force(3, Vector3d(0, -0.05, 0), tip);  // down, at the tip: flexion
    world->apply_force(0, Vector3d(0, 100, 0), tip);    // on the kinematic base: nothing
    world->step();
  }
  const Eigen::VectorXd q = world->joint_positions();
  CHECK(q.minCoeff() > 0);
  CHECK(world->body_pose(0).isApprox(rig.bodies[0].X_WB));
}

TEST_CASE("joint limits hold against a strong push") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const Vector3d tip = world->body_pose(3) * Vector3d(-0.01, 0, 0);
    world->apply_force(3, Vector3d(0, 2, 0), tip);  // up: extension, against the 0° limits
    world->step();
    worst = std::max(worst, -world->joint_positions().minCoeff());
  }
  INFO("worst " << worst);
  CHECK(worst < 2 * M_PI / 180);
}

TEST_CASE("inverse dynamics leaves the limits out: a joint past one needs no more than inside") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, options_without_gravity());
  // The MCP 0.02 rad past its 0° limit, and as far inside: only the spring's torque differs.
  world->set_joint_positions(Eigen::Vector3d(-0.02, 0, 0));
  const Eigen::VectorXd past = world->inverse_dynamics(Eigen::Vector3d::Zero());
  world->set_joint_positions(Eigen::Vector3d(0.02, 0, 0));
  const Eigen::VectorXd inside = world->inverse_dynamics(Eigen::Vector3d::Zero());
  // Springs 0.02 N·m/rad towards 0.
  CHECK(past[0] == Approx(-0.02 * 0.02).margin(1e-9));
  CHECK(inside[0] == Approx(0.02 * 0.02).margin(1e-9));
}

TEST_CASE("a saved state restores to the same trajectory") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  run(*world, 0.1);
  const WorldState start = world->save_state();
  run(*world, 0.2);
  const Eigen::VectorXd q1 = world->joint_positions();
  const double t1 = world->time();
  world->restore_state(start);
  CHECK(world->time() == Approx(0.1));
  run(*world, 0.2);
  CHECK(world->joint_positions() == q1);
  CHECK(world->time() == t1);
  CHECK_THROWS_AS(world->restore_state(WorldState{}), Error);
}

TEST_CASE("the kinematic base moves where it is put, and the finger with it") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, options_without_gravity());
  Eigen::Isometry3d X = rig.bodies[0].X_WB;
  X.translation() += Vector3d(0, 0.1, 0);
  world->set_base_pose(X);
  CHECK(world->body_pose(0).isApprox(X));
  CHECK((world->body_pose(2).translation() - rig.bodies[2].X_WB.translation())
            .isApprox(Vector3d(0, 0.1, 0)));
  world->step();
  CHECK(world->body_pose(0).isApprox(X));
}

TEST_CASE("a ray hits the nearest body, unless excluded") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  // Down onto the middle phalanx (centre x = −0.0535), whose top is at y = 0.005.
  const auto hit = world->cast_ray(Vector3d(-0.0535, 0.1, 0), Vector3d(0, -1, 0));
  REQUIRE(hit);
  CHECK(hit->body == 2);
  CHECK(hit->distance == Approx(0.095));
  CHECK((hit->point_W - Vector3d(-0.0535, 0.005, 0)).norm() < 1e-9);
  CHECK_FALSE(world->cast_ray(Vector3d(-0.0535, 0.1, 0), Vector3d(0, -1, 0), 2));
  CHECK_FALSE(world->cast_ray(Vector3d(-0.0535, 0.1, 0), Vector3d(0, 1, 0)));
}

TEST_CASE("a bad number in the simulation is an Error, never a state") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  const WorldState start = world->save_state();
  world->apply_force(3, Vector3d(0, 1e300, 0), world->body_pose(3).translation());
  CHECK_THROWS_WITH(world->step(), Catch::Contains("MuJoCo found a bad number"));
  world->restore_state(start);
  CHECK_NOTHROW(world->step());
}

TEST_CASE("with no input, the finger's mechanical energy does not grow") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  double previous = world->mechanical_energy();
  const double start = previous;
  double worst_rise = 0;
  for (int i = 0; i < 240; ++i) {
    world->step();
    const double energy = world->mechanical_energy();
    worst_rise = std::max(worst_rise, energy - previous);
    previous = energy;
  }
  CHECK(previous < start);  // the finger sank under gravity, its damping took energy out
  CHECK(worst_rise <= 1e-9 * std::abs(start) + 1e-12);
}

TEST_CASE("a kinematic body below a moving joint is refused") {
  Rig rig = test::box_finger();
  rig.bodies[2].kinematic = true;
  CHECK_THROWS_WITH(make_physics_world(rig, PhysicsOptions{}),
                    Catch::Contains("body Middle is kinematic"));
  PhysicsOptions bad;
  bad.substeps = 0;
  CHECK_THROWS_AS(make_physics_world(test::box_finger(), bad), Error);
}
