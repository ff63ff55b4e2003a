// The captured fingers moved onto their object's surface (lib/control/grasp_surface.h), on
// tests/data/mjcf/pinch_scene.xml: a finger and a thumb either side of a box, on a palm that two
// arm slides carry.

#include <catch2/catch.hpp>

#include "lib/control/grasp_surface.h"
#include "lib/physics/mujoco_import.h"
#include "lib/rig/forward_kinematics.h"
#include "lib/rig/mjcf_rig.h"

using namespace sinew;

namespace {

Rig pinch_rig() {
  MjcfRigOptions options;
  options.root = "palm";
  options.object = "box";
  return rig_from_mjcf(
      load_mjcf_model(std::string(SINEW_SOURCE_DIR) + "/tests/data/mjcf/pinch_scene.xml"), options);
}

// A frame of the pinch: both digits' MCP flexed by `mcp` (into the box past 0.1), the palm
// `lift` m above its rest place.
IkFrame pinch_frame(const Rig& rig, double mcp, double lift) {
  IkFrame frame;
  frame.q = rest_coordinates(rig);
  frame.q_base = rest_base_coordinates(rig);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    if (rig.joints[j].name == "finger_mcp" || rig.joints[j].name == "thumb_mcp")
      frame.q[j][0] = mcp;
  }
  Eigen::Isometry3d X_W_root = root_pose(rig, frame.q_base);
  X_W_root.pretranslate(Eigen::Vector3d(0, 0, lift));
  frame.X_W_root = X_W_root;
  return frame;
}

// The deepest of the hand's contacts with the box at `frame`, m (0: none inside).
double deepest_contact(const Rig& rig, const IkFrame& frame) {
  PhysicsOptions options;
  options.model_contacts = true;
  const auto world = make_physics_world(rig, options);
  world->set_joint_positions(fitted_coordinates(rig, frame));
  world->set_base_pose(*frame.X_W_root);
  world->set_object_pose(rig.object->X_WO);
  double deepest = 0;
  for (const ObjectContact& contact : world->object_contacts())
    deepest = std::max(deepest, -contact.distance);
  return deepest;
}

double mcp(const Rig& rig, const IkFrame& frame, const std::string& joint) {
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    if (rig.joints[j].name == joint) return frame.q[j][0];
  }
  FAIL("no joint " << joint);
  return 0;
}

}  // namespace

TEST_CASE("fingers closed into the object open onto its surface, the base left where it is") {
  const Rig rig = pinch_rig();
  const std::vector<IkFrame> fit = {pinch_frame(rig, 0.02, 0), pinch_frame(rig, 0.3, 0)};
  REQUIRE(deepest_contact(rig, fit[0]) == 0);
  REQUIRE(deepest_contact(rig, fit[1]) > 0.005);  // the digits 5 mm and more inside the box
  const std::vector<Eigen::Isometry3d> box(2, rig.object->X_WO);
  const SurfaceSettings settings;
  const std::vector<IkFrame> moved =
      fit_onto_object_surface(rig, PhysicsOptions{}, fit, box, settings);
  REQUIRE(moved.size() == 2);
  // The open frame does not touch the box: as it was.
  CHECK(fitted_coordinates(rig, moved[0]) == fitted_coordinates(rig, fit[0]));
  // The closed one: each digit opened until it lies `depth` inside, no further, on the same base.
  const double deepest = deepest_contact(rig, moved[1]);
  CHECK(deepest <= settings.depth + 3e-4);
  CHECK(deepest >= settings.depth - 1e-3);
  CHECK(mcp(rig, moved[1], "finger_mcp") < 0.25);
  CHECK(mcp(rig, moved[1], "finger_mcp") > 0.02);
  CHECK(mcp(rig, moved[1], "thumb_mcp") < 0.25);
  CHECK(moved[1].X_W_root->isApprox(*fit[1].X_W_root));
  // A deeper squeeze leaves them deeper.
  SurfaceSettings deeper;
  deeper.depth = 0.004;
  const double squeezed =
      deepest_contact(rig, fit_onto_object_surface(rig, PhysicsOptions{}, fit, box, deeper)[1]);
  CHECK(squeezed == Approx(0.004).margin(5e-4));
}

TEST_CASE("a palm pressed into the object's top stays: no joint moves it") {
  const Rig rig = pinch_rig();
  // The palm's skin 10 mm into the box's top (its axis 4 mm below the top; 0.078 at rest).
  const std::vector<IkFrame> fit = {pinch_frame(rig, 0, -0.032)};
  const double before = deepest_contact(rig, fit[0]);
  REQUIRE(before > 0.004);
  const std::vector<IkFrame> moved =
      fit_onto_object_surface(rig, PhysicsOptions{}, fit, {rig.object->X_WO}, SurfaceSettings{});
  CHECK(fitted_coordinates(rig, moved[0]) == fitted_coordinates(rig, fit[0]));
  CHECK(deepest_contact(rig, moved[0]) == before);
}

TEST_CASE("the surface fit needs the object, its poses per frame and the base's") {
  const Rig rig = pinch_rig();
  std::vector<IkFrame> fit = {pinch_frame(rig, 0, 0)};
  CHECK_THROWS_WITH(fit_onto_object_surface(rig, PhysicsOptions{}, fit, {}, SurfaceSettings{}),
                    "the object has 0 poses for 1 frames");
  fit[0].X_W_root.reset();
  CHECK_THROWS_WITH(
      fit_onto_object_surface(rig, PhysicsOptions{}, fit, {rig.object->X_WO}, SurfaceSettings{}),
      Catch::Contains("the surface fit needs the hand where the replay holds it"));
  Rig without = rig;
  without.object.reset();
  CHECK_THROWS_WITH(fit_onto_object_surface(without, PhysicsOptions{}, fit, {}, SurfaceSettings{}),
                    "the rig has no object to fit the grasp onto");
}
