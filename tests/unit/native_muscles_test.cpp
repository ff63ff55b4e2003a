// The native muscle model: an MJCF rig's own MuJoCo muscles in the physics world (activation
// dynamics, the torque per unit activation at the state, the excitations that reach an
// activation), on tests/data/mjcf/finger.xml's two <muscle>s.

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "lib/core/error.h"
#include "lib/muscle/muscle_actuation.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/mjcf_rig.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;

namespace {

const std::string kFinger = std::string(SINEW_SOURCE_DIR) + "/tests/data/mjcf/finger.xml";

// The finger's rig with only its MuJoCo muscles (FLEX1, EXT1), their length ranges MuJoCo's.
Rig muscle_finger() {
  Rig rig = rig_from_mjcf(load_mjcf_model(kFinger), MjcfRigOptions{});
  rig.muscles.erase(std::remove_if(rig.muscles.begin(), rig.muscles.end(),
                                   [](const Muscle& m) { return !m.model; }),
                    rig.muscles.end());
  const auto ranges = mjcf_length_ranges(kFinger, {rig.muscles[0].name, rig.muscles[1].name});
  for (std::size_t m = 0; m < 2; ++m) rig.muscles[m].model->length_range = ranges[m];
  return rig;
}

std::unique_ptr<PhysicsWorld> native_world(const Rig& rig) {
  PhysicsOptions options;
  options.model_muscles = true;
  return make_physics_world(rig, options);
}

}  // namespace

TEST_CASE("an MJCF import keeps its <muscle>s' own tendons and parameters, and no motor's") {
  const Rig rig = rig_from_mjcf(load_mjcf_model(kFinger), MjcfRigOptions{});
  const Muscle* flexor = rig.find_muscle("FLEX1");
  REQUIRE(flexor);
  REQUIRE(flexor->model);
  CHECK(flexor->model->tendon == "flexor1");
  // Its definition's order: four sites, the wrapping cylinder (with its side site), a site.
  REQUIRE(flexor->model->path.size() == 6);
  CHECK(flexor->model->path[3].wrap);
  CHECK(flexor->model->path[3].wrap->name == "mcp1_wrap");
  REQUIRE(flexor->model->path[3].wrap->side);
  CHECK(flexor->model->path[3].wrap->side->name == "mcp1_side");
  CHECK(flexor->model->path[3].wrap->radius == 0.004);
  CHECK(flexor->model->time_constants == std::array<double, 2>{0.01, 0.04});
  CHECK(flexor->max_force == 50);
  const Muscle* general = rig.find_muscle("EXT2");
  REQUIRE(general);
  CHECK_FALSE(general->model);  // a general actuator: sinew's muscle only
  CHECK_THROWS_WITH(check_model_muscles(rig), Catch::Contains("EXT2 is not one"));
  CHECK_THROWS_WITH(make_muscle_actuation(test::forefinger_rig(), MuscleModel::Native),
                    Catch::Contains("needs the MJCF model's own muscles"));
}

TEST_CASE("the excitations the world inverts reach the wanted mean activation over a frame") {
  const Rig rig = muscle_finger();
  const auto world = native_world(rig);
  const int steps = world->options().substeps;
  Eigen::VectorXd lower, upper;
  world->activation_range(steps, lower, upper);
  CHECK(lower.isZero());  // from rest nothing lets go
  CHECK(upper[0] > 0.5);
  CHECK(upper[0] < 0.9);  // a 10 ms time constant (slower as it rises) over a 33 ms frame
  for (const double wanted : {0.05, 0.6, 0.95}) {
    INFO(wanted);
    world->set_joint_positions(Eigen::VectorXd::Zero(world->joint_positions().size()));
    const Eigen::VectorXd target = Eigen::VectorXd::Constant(2, wanted);
    const Eigen::VectorXd u = world->excitations_for(target, steps);
    CHECK(u.minCoeff() >= 0);
    CHECK(u.maxCoeff() <= 1);
    world->set_excitations(u);
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(2);
    for (int k = 0; k < steps; ++k) {
      mean += world->muscle_activations() / steps;
      world->step();
    }
    if (wanted < upper[0]) {
      CHECK(mean[0] == Approx(wanted).epsilon(1e-9));
      CHECK(u[0] < 1);
    } else {
      CHECK(u[0] == 1);  // out of reach: as near as it gets
      CHECK(mean[0] == Approx(upper[0]).epsilon(1e-12));
    }
  }
}

TEST_CASE("a muscle's torque per unit activation is MuJoCo's own force at the state") {
  const Rig rig = muscle_finger();
  const auto world = native_world(rig);
  world->set_excitations(Eigen::Vector2d(1, 0));
  for (int k = 0; k < 20; ++k) world->step();  // the flexor active, the finger moving
  Eigen::MatrixXd per_activation;
  Eigen::VectorXd passive;
  world->muscle_torques(per_activation, passive);
  REQUIRE(per_activation.rows() == world->joint_positions().size());  // mcp1 (2), pip1, mcp2
  REQUIRE(per_activation.cols() == 2);
  // The two pull the MCP opposite ways (the fixture's "flexor" runs below the bone, turning it
  // the way MuJoCo's axis makes negative); the second finger's joint neither.
  CHECK(per_activation(0, 0) < 0);
  CHECK(per_activation(0, 1) > 0);
  CHECK(per_activation.row(3).isZero());
  CHECK(passive.allFinite());
  CHECK(world->muscle_activations()[0] > 0.5);
  CHECK(world->muscle_activations()[1] == 0);
  // A saved state carries the activations.
  const WorldState state = world->save_state();
  const Eigen::VectorXd act = world->muscle_activations();
  world->set_joint_positions(Eigen::VectorXd::Zero(world->joint_positions().size()));
  CHECK(world->muscle_activations().isZero());  // at rest: the muscles too
  world->restore_state(state);
  CHECK(world->muscle_activations() == act);
}

TEST_CASE("the native model refuses a world built without the rig's MJCF muscles") {
  const Rig rig = muscle_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});  // model_muscles off
  const auto actuation = make_muscle_actuation(rig, MuscleModel::Native);
  std::vector<Eigen::Isometry3d> X_WB;
  world->body_poses(X_WB);
  CHECK_THROWS_WITH(
      actuation->actuate(*world, X_WB, Eigen::Vector2d(0.5, 0), Eigen::Vector2d::Zero()),
      Catch::Contains("PhysicsOptions::model_muscles"));
}
