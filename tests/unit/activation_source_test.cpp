#include <catch2/catch.hpp>

#include "lib/muscle/activation_source.h"

using namespace sinew;

namespace {

Rig rig_with_muscles(std::vector<std::string> names) {
  Rig rig;
  for (const std::string& name : names) {
    Muscle muscle;
    muscle.name = name;
    muscle.max_force = 1;
    rig.muscles.push_back(muscle);
  }
  return rig;
}

const std::vector<Eigen::Isometry3d> no_bodies;

}  // namespace

TEST_CASE("constant activations by name leave the other muscles at 0") {
  const Rig rig = rig_with_muscles({"flex", "ext", "abd"});
  ConstantActivations source(rig, {{"ext", 0.5}, {"abd", 1}});
  Eigen::VectorXd a(3);
  source.activations(4, 0.1, no_bodies, a);
  CHECK(a == Eigen::Vector3d(0, 0.5, 1));
}

TEST_CASE("constant activations reject unknown muscles and values outside 0..1") {
  const Rig rig = rig_with_muscles({"flex", "ext"});
  CHECK_THROWS_WITH(ConstantActivations(rig, {{"abd", 0.5}}),
                    "unknown muscle 'abd' (the rig's muscles: flex, ext)");
  CHECK_THROWS_WITH(ConstantActivations(rig, {{"flex", 1.5}}),
                    "muscle flex: activation 1.5 is outside [0, 1]");
  CHECK_THROWS_AS(ConstantActivations(Eigen::Vector2d(-0.1, 0)), Error);
}

TEST_CASE("a table of activations interpolates per muscle and leaves absent muscles at 0") {
  TableActivations source(3, {{0, TimeCurve({0, 1}, {0, 1})}, {2, TimeCurve({0.5}, {0.25})}});
  Eigen::VectorXd a(3);
  source.activations(0, 0.5, no_bodies, a);
  CHECK(a == Eigen::Vector3d(0.5, 0, 0.25));
  CHECK(source.end_time() == 1);
  CHECK_THROWS_AS(TableActivations(3, {}), Error);
  CHECK_THROWS_AS(TableActivations(3, {{0, TimeCurve({0}, {2})}}), Error);
  CHECK_THROWS_AS(TableActivations(3, {{3, TimeCurve({0}, {1})}}), Error);
}
