// Grasps: the model's contact geoms and its object in the rig (rig-import mjcf --object), the
// rig file's <object> and <contact> blocks, the object in the world (free, under gravity and
// contact, pushed), and its error against a captured path; on tests/data/mjcf/pinch_scene.xml.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "formats/rig_file.h"
#include "lib/control/object_grip.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/mjcf_rig.h"
#include "lib/simulation/object_error.h"
#include "tests/unit/error_text.h"

using namespace sinew;

namespace {

const std::string kScene = std::string(SINEW_SOURCE_DIR) + "/tests/data/mjcf/pinch_scene.xml";

MjcfRigOptions pinch_options() {
  MjcfRigOptions options;
  options.root = "palm";
  options.object = "box";
  return options;
}

Rig pinch_rig(MjcfRigReport* report = nullptr) {
  return rig_from_mjcf(load_mjcf_model(kScene), pinch_options(), report);
}

// The scene with `from` replaced by `to`, in a scratch file; its path.
std::string edited_scene(const std::string& from, const std::string& to) {
  std::ifstream in(kScene);
  std::stringstream text;
  text << in.rdbuf();
  std::string scene = text.str();
  const std::size_t at = scene.find(from);
  REQUIRE(at != std::string::npos);
  scene.replace(at, from.size(), to);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "sinew_contacts_test.xml";
  std::ofstream(path) << scene;
  return path.string();
}

std::unique_ptr<PhysicsWorld> contact_world(const Rig& rig) {
  PhysicsOptions options;
  options.model_contacts = true;
  return make_physics_world(rig, options);
}

void run(PhysicsWorld& world, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / world.options().time_step()));
  for (int i = 0; i < steps; ++i) world.step();
}

const ContactGeom& contact_named(const Rig& rig, const std::string& name) {
  for (const ContactGeom& geom : rig.contacts) {
    if (geom.name == name) return geom;
  }
  FAIL("no contact geom " << name);
  return rig.contacts.front();
}

}  // namespace

TEST_CASE("an MJCF import keeps the contact geoms on their bodies, the object's and the world's") {
  MjcfRigReport report;
  const Rig rig = pinch_rig(&report);
  REQUIRE(rig.object);
  CHECK(rig.object->name == "box");
  CHECK(rig.object->mass.mass == Approx(500 * 0.05 * 0.05 * 0.05));
  CHECK(rig.object->X_WO.translation().isApprox(Eigen::Vector3d(0, 0, 0.025)));
  REQUIRE(report.contacts);
  CHECK(report.contacts->on_bodies == 5);
  CHECK(report.contacts->on_object == 1);
  CHECK(report.contacts->in_world == 2);
  const ContactGeom& skin = contact_named(rig, "finger_skin");
  CHECK(skin.body == "finger");
  CHECK(skin.shape == ContactGeom::Shape::Capsule);
  CHECK(skin.size.head<2>().isApprox(Eigen::Vector2d(0.008, 0.016)));
  // Its centre where the model has it: 0.024 below the finger's joint at rest, in W.
  const Body& finger = *rig.find_body("finger");
  CHECK((finger.X_WB * skin.X_BG).translation().isApprox(Eigen::Vector3d(0.035, 0, 0.056), 1e-9));
  const ContactGeom& box = contact_named(rig, "box_contact");
  CHECK(box.body == "box");
  CHECK(box.condim == 4);
  CHECK(box.friction.isApprox(Eigen::Vector3d(1, 0.5, 0.01)));
  CHECK(contact_named(rig, "table").body == "world");
  // Without --contacts or --object, none (the bones' own hulls are the rig's shapes).
  MjcfRigOptions plain = pinch_options();
  plain.object.clear();
  const Rig bare = rig_from_mjcf(load_mjcf_model(kScene), plain);
  CHECK(bare.contacts.empty());
  CHECK(!bare.object);
}

TEST_CASE("the rig file keeps the object and the contact geoms, and reads back the same") {
  const Rig rig = pinch_rig();
  const std::string text = format_rig(rig);
  const Rig again = parse_rig("pinch.rig", text);
  CHECK(format_rig(again) == text);
  REQUIRE(again.object);
  CHECK(again.contacts.size() == rig.contacts.size());
  std::string unknown = text;
  const std::size_t at = unknown.find("body=finger\nshape=capsule");
  REQUIRE(at != std::string::npos);
  unknown.replace(at, 11, "body=nobody");
  CHECK_THAT(test::error_text([&] { parse_rig("pinch.rig", unknown); }),
             Catch::Contains("unknown body 'nobody' (a body of the rig, its object or world)"));
}

TEST_CASE("an object that is not one free body with contact geoms is refused, naming it") {
  auto refusal = [](const std::string& path, const std::string& object) {
    MjcfRigOptions options = pinch_options();
    options.object = object;
    return test::error_text([&] { rig_from_mjcf(load_mjcf_model(path), options); });
  };
  CHECK_THAT(refusal(kScene, "table_top"), Catch::Contains("the object: no body 'table_top'"));
  CHECK_THAT(refusal(kScene, "finger"), Catch::Contains("is a body of the rig"));
  CHECK_THAT(refusal(edited_scene("<joint name=\"OBJRz\"",
                                  "<joint name=\"OBJRz\" ref=\"0\" "
                                  "pos=\"0.01 0 0\""),
                     "box"),
             Catch::Contains("is not a free body"));
  CHECK_THAT(refusal(edited_scene("class=\"object\" size",
                                  "class=\"object\" contype=\"0\" "
                                  "conaffinity=\"0\" size"),
                     "box"),
             Catch::Contains("the object 'box' has no contact geoms"));
  CHECK_THAT(refusal(edited_scene("<geom name=\"box_contact\"",
                                  "<body name=\"lid\"><geom type=\"sphere\" size=\"0.01\"/></body>"
                                  "<geom name=\"box_contact\""),
                     "box"),
             Catch::Contains("has a body below it ('lid')"));
}

TEST_CASE("the object rests on the table under gravity; without model contacts there is none") {
  const Rig rig = pinch_rig();
  const auto world = contact_world(rig);
  REQUIRE(world->has_object());
  run(*world, 0.5);
  const Eigen::Vector3d p = world->object_pose().translation();
  CHECK(p.z() == Approx(0.025).margin(0.002));  // on the table's top at z = 0, sunk a little
  CHECK(std::abs(p.x()) < 1e-6);
  CHECK(world->object_velocity().norm() < 1e-3);
  CHECK(!make_physics_world(rig, PhysicsOptions{})->has_object());
  CHECK_THROWS_AS(make_physics_world(rig, PhysicsOptions{})->object_pose(), Error);
}

TEST_CASE("a force on the object pushes it; set_object_pose puts it anywhere, at rest") {
  const Rig rig = pinch_rig();
  const auto world = contact_world(rig);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.1, 0, 0.3);  // clear of the hand and the table
  world->set_object_pose(X);
  CHECK(world->object_pose().translation().isApprox(X.translation()));
  for (int i = 0; i < 50; ++i) {  // 0.21 s: it falls 21 cm, clear of the floor
    world->apply_object_force(Eigen::Vector3d(1, 0, 0), world->object_pose().translation());
    world->step();
  }
  // Free flight, as semi-implicit Euler integrates it: after n steps of dt, a·dt²·n(n + 1)/2.
  const double dt = world->options().time_step(), flight = dt * dt * 50 * 51 / 2;
  CHECK(world->object_pose().translation().x() - 0.1 ==
        Approx(flight / rig.object->mass.mass).epsilon(1e-6));
  CHECK(world->object_pose().translation().z() - 0.3 == Approx(-9.81 * flight).epsilon(1e-6));
}

TEST_CASE("the fingers closed on the object touch it, the normals from each into the box") {
  const Rig rig = pinch_rig();
  const auto world = contact_world(rig);
  world->set_joint_positions(Eigen::Vector4d(0.2, 0.2, 0.2, 0.2));
  const std::vector<ObjectContact> contacts = world->object_contacts();
  REQUIRE(contacts.size() >= 2);
  bool finger = false, thumb = false;
  for (const ObjectContact& contact : contacts) {
    const std::string& body = rig.bodies[contact.body].name;
    if (body == "finger_tip") finger = contact.normal_W.x() < -0.9;  // from +x into the box
    if (body == "thumb_tip") thumb = contact.normal_W.x() > 0.9;
  }
  CHECK(finger);
  CHECK(thumb);
  // The grip's torques close both digits on the box (it must rise from the table: F up).
  ObjectGrip grip({world->object_pose().translation(), world->object_pose().translation()}, 0.02, 8,
                  GripSettings{});
  const Eigen::VectorXd tau = grip.torques(*world, 0);
  CHECK(tau[0] > 0);  // finger_mcp
  CHECK(tau[2] > 0);  // thumb_mcp
}

TEST_CASE("the object's error: RMS and worst distance, the share within 2 cm, held or dropped") {
  std::vector<Eigen::Isometry3d> captured(10, Eigen::Isometry3d::Identity()), replayed = captured;
  ObjectError same = object_error(captured, replayed);
  CHECK(same.position_rms_mm == 0);
  CHECK(same.held);
  CHECK(same.dropped_frame == 0);
  for (int f = 0; f < 3; ++f) replayed[f].translation() = Eigen::Vector3d(0.03, 0, 0);
  ObjectError off = object_error(captured, replayed);
  CHECK(off.within_fraction == Approx(0.7));
  CHECK(!off.held);  // within 2 cm on 70% of the frames, not 80%
  CHECK(off.position_max_mm == Approx(30));
  replayed[6].translation() = Eigen::Vector3d(0, 0, -0.3);
  replayed[6].linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  ObjectError dropped = object_error(captured, replayed, 5);
  CHECK(dropped.dropped_frame == 7);
  CHECK(dropped.orientation_max_degrees == Approx(0.5 * 180 / M_PI));
  REQUIRE(dropped.position_rms_after_push_mm);
  CHECK(*dropped.position_rms_after_push_mm == Approx(300 / std::sqrt(5.0)));
  CHECK_THROWS_AS(object_error(captured, {}), Error);
  CHECK(!same.lifted);  // a capture that lifts nothing
  std::vector<Eigen::Isometry3d> lift = captured;
  lift[9].translation() = Eigen::Vector3d(0, 0, 0.05);
  CHECK(object_error(lift, captured).lifted == false);  // left lying while the capture lifts
  CHECK(object_error(lift, lift).lifted == true);
  CHECK(!same.before_lift_mm);
  // Pushed 15 mm aside on the approach, the frame before the capture raises it.
  std::vector<Eigen::Isometry3d> pushed = captured;
  pushed[8].translation() = Eigen::Vector3d(0.015, 0, 0);
  pushed[9].translation() = Eigen::Vector3d(0.03, 0, 0);
  REQUIRE(object_error(lift, pushed).before_lift_mm);
  CHECK(*object_error(lift, pushed).before_lift_mm == Approx(15));
}

TEST_CASE("a captured object pose is relative to where the model places the object") {
  RigObject object;
  object.X_WO.translation() = Eigen::Vector3d(0, 0, 0.035);
  const auto poses = captured_object_poses(object, {{0.1, 0, -0.01, 0, 0, 0, 1}});
  CHECK(poses[0].translation().isApprox(Eigen::Vector3d(0.1, 0, 0.025)));
  CHECK(poses[0].linear().isApprox(Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()));
  CHECK_THAT(test::error_text([&] {
               captured_object_poses(object, {{0, 0, 0, 2, 0, 0, 0}});
             }),
             Catch::Contains("row 1: the quaternion's norm is 2"));
}
