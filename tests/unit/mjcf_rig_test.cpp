// The MJCF import: MuJoCo's compiled model read out (lib/physics/mujoco_import.h) and built
// into a rig (lib/rig/mjcf_rig.h), on the small hand of tests/data/mjcf/finger.xml, and the
// end effectors' sites on that of tests/data/mjcf/tip_sites.xml.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "formats/mjcf_import_report.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/mujoco_model_check.h"
#include "lib/rig/forward_kinematics.h"
#include "lib/rig/mjcf_rig.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using Catch::Matchers::WithinAbs;
using sinew::test::error_text;

namespace {

const std::string kFinger = std::string(SINEW_SOURCE_DIR) + "/tests/data/mjcf/finger.xml";
const std::string kTips = std::string(SINEW_SOURCE_DIR) + "/tests/data/mjcf/tip_sites.xml";

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The fixture with `from` replaced by `to`, written to a scratch file; its path.
std::string edited_fixture(const std::string& from, const std::string& to) {
  std::string text = file_text(kFinger);
  std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  std::filesystem::path path = std::filesystem::temp_directory_path() / "sinew_mjcf_rig_test.xml";
  std::ofstream(path) << text;
  return path.string();
}

Rig finger_rig(MjcfRigOptions options = {}, MjcfRigReport* report = nullptr,
               const std::string& path = kFinger, WrapReference wrap = WrapReference::MidRange) {
  MjcfLoadOptions load;
  load.wrap_reference = wrap;
  return rig_from_mjcf(load_mjcf_model(path, load), options, report);
}

const MjcfSite& model_site(const MjcfModel& model, const std::string& name) {
  for (const MjcfSite& site : model.sites) {
    if (site.name == name) return site;
  }
  FAIL("no site " << name);
  return model.sites.front();
}

const MjcfBody& model_body(const MjcfModel& model, const std::string& name) {
  for (const MjcfBody& body : model.bodies) {
    if (body.name == name) return body;
  }
  FAIL("no body " << name);
  return model.bodies.front();
}

std::vector<Eigen::Vector3d> points(std::initializer_list<double> xyz) {
  std::vector<Eigen::Vector3d> out;
  for (auto it = xyz.begin(); it != xyz.end(); it += 3) out.emplace_back(it[0], it[1], it[2]);
  return out;
}

// The smallest distance from p to any of `candidates`.
double distance_to_nearest(const Eigen::Vector3d& p,
                           const std::vector<Eigen::Vector3d>& candidates) {
  double best = INFINITY;
  for (const Eigen::Vector3d& q : candidates) best = std::min(best, (p - q).norm());
  return best;
}

}  // namespace

TEST_CASE("MuJoCo's re-centred meshes come back to where the file put them, in the world") {
  MjcfModel model = load_mjcf_model(kFinger);
  CHECK(model.name == "two_fingers");
  CHECK(model.bodies.size() == 1 + 7);
  CHECK(model.joints.size() == 6);
  // The palm: at (0.005, 0.2, 1.005) turned 90° about z (x → y, y → −x). Its mesh vertices
  // in W are that pose applied to the file's vertices; MuJoCo's own copy is re-centred and
  // turned to the mesh's principal axes, so reading it without the geom's pose would miss.
  const MjcfBody& palm = model_body(model, "palm");
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.translation() = Eigen::Vector3d(0.005, 0.2, 1.005);
  X_WP.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CHECK((palm.X_WM.translation() - X_WP.translation()).norm() < 1e-12);
  CHECK((palm.X_WM.linear() - X_WP.linear()).norm() < 1e-12);
  const std::vector<Eigen::Vector3d> file_vertices =
      points({0.01, 0.01, 0,    0.05, 0.01, 0,    0.01, 0.06, 0,    0.05, 0.07, 0,
              0.01, 0.01, 0.02, 0.05, 0.01, 0.02, 0.01, 0.06, 0.02, 0.06, 0.07, 0.025});
  REQUIRE(palm.mesh_points_W.size() == file_vertices.size());
  for (const Eigen::Vector3d& v : file_vertices)
    CHECK(distance_to_nearest(X_WP * v, palm.mesh_points_W) < 1e-8);  // floats
  // The finger bone f1a carries both MCP hinges, anchored at (0.001, 0.002, 0) in its frame.
  int mcp_flexion = -1;
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    if (model.joints[j].name == "mcp1_flexion") mcp_flexion = static_cast<int>(j);
  }
  REQUIRE(mcp_flexion >= 0);
  const MjcfJoint& joint = model.joints[mcp_flexion];
  CHECK(model.bodies[joint.body].name == "f1a");
  CHECK((joint.p_MA_M - Eigen::Vector3d(0.001, 0.002, 0)).norm() < 1e-12);
  CHECK(joint.limited);
  CHECK(joint.upper == 1.5);     // from the finger class
  CHECK(joint.damping == 0.05);  // from the finger class
  // Actuators: the muscles' peak forces, the general actuator's force range, none for the motor.
  REQUIRE(model.actuators.size() == 4);
  CHECK(model.actuators[0].name == "EXT2");
  CHECK(*model.actuators[0].force == 20);
  CHECK_FALSE(model.actuators[1].force);
  CHECK(model.actuators[1].tendon == -1);
  CHECK(*model.actuators[2].force == 50);
}

TEST_CASE("the default root is the hand's base; bodies, joints and names follow the MJCF") {
  MjcfRigReport report;
  Rig rig = finger_rig({}, &report);
  CHECK(report.root == "palm");
  CHECK(report.root_joints == std::vector<std::string>{"wrist_deviation", "wrist_flexion"});
  CHECK(report.left_out_bodies == std::vector<std::string>{"arm"});
  REQUIRE(rig.bodies.size() == 6);
  std::vector<std::string> names;
  for (const Body& body : rig.bodies) names.push_back(body.name + (body.kinematic ? "*" : ""));
  CHECK(names == std::vector<std::string>{"palm*", "mc1*", "f1a", "f1b", "mc2*", "f2a"});
  REQUIRE(rig.joints.size() == 5);
  CHECK(rig.joints[0].name == "mc1");  // no joint: a weld named as its body
  CHECK(rig.joints[0].type == JointType::Fixed);
  const Joint& mcp = rig.joints[1];
  CHECK(mcp.name == "mcp1");  // two joints sharing "mcp1_": one joint, axes named by the rest
  CHECK(mcp.type == JointType::Spherical);
  REQUIRE(mcp.axes.size() == 2);
  CHECK(mcp.axes[0].name == "flexion");
  CHECK(mcp.axes[1].name == "abduction");
  CHECK(mcp.axes[1].lower == -0.3);
  CHECK(mcp.axes[0].stiffness == 0.1);  // the first joint along the finger: finger_stiffness(1)
  CHECK(mcp.axes[1].stiffness == 0.1);
  CHECK(mcp.axes[0].damping == RigBuildOptions().damping);  // the option's, not the model's 0.05
  CHECK(rig.joints[2].axes.at(0).stiffness == 0.05);        // the second
  CHECK(rig.joints[4].axes.at(0).stiffness == 0.1);         // the other finger's first
  CHECK(rig.joints[2].name == "pip1_flexion");              // one joint keeps its name
  CHECK(rig.joints[2].axes.at(0).name == "flexion");
  // J has W's axes: the MJCF axis (1, 0.1, 0), in f1b's frame, turned into W.
  const Eigen::Matrix3d R_WM = model_body(load_mjcf_model(kFinger), "f1b").X_WM.linear();
  CHECK((rig.joints[2].axes.at(0).axis_J - R_WM * Eigen::Vector3d(1, 0.1, 0).normalized()).norm() <
        1e-15);
  CHECK(rig.joints[2].X_WJ.linear().isIdentity(0));
  REQUIRE(report.coordinates.size() == 4);
  CHECK(report.coordinates[1].mjcf_joint == "mcp1_abduction");
  CHECK(rig.gravity == Eigen::Vector3d(0, 0, -9.81));
  // Muscles: the motor drives no tendon; the tendon no actuator drives is not a muscle.
  std::vector<std::string> muscles;
  for (const Muscle& muscle : rig.muscles) muscles.push_back(muscle.name);
  CHECK(muscles == std::vector<std::string>{"EXT2", "FLEX1", "EXT1"});
  CHECK(rig.find_muscle("FLEX1")->max_force == 50);
  CHECK(report.left_out_muscles == std::vector<std::string>{"WRIST: it drives no spatial tendon"});
  CHECK(report.points_moved_to_root == 2);  // the two origins on the arm
}

TEST_CASE("an imported rig moves in MuJoCo as the model does: sites, joints and tendons") {
  // Sites, exact; tendons without wrapping, exact. The rig's root (the palm) stays at rest,
  // and so do the wrist joints of the model.
  MjcfRigReport report;
  Rig rig = finger_rig({}, &report);
  const std::map<std::string, double> model_q = {{"mcp1_flexion", 0.4},
                                                 {"mcp1_abduction", -0.2},
                                                 {"pip1_flexion", 0.7},
                                                 {"mcp2_flexion", 1.1}};
  std::map<std::string, double> rig_q;
  for (const MjcfRigReport::Coordinate& c : report.coordinates) {
    rig_q[mjcf_joint_name(c.joint, c.axis)] = model_q.at(c.mjcf_joint);
  }
  MjcfSummary original = inspect_mjcf(file_text(kFinger), model_q);
  MjcfSummary imported = inspect_mjcf(rig_to_mjcf(rig), rig_q);
  const Muscle& extensor = *rig.find_muscle("EXT1");
  const std::vector<std::string> extensor_sites = {"arm_origin", "f1a_back", "f1b_back"};
  for (std::size_t l = 0; l < extensor_sites.size(); ++l) {
    CHECK((imported.sites_at.at(mjcf_site_name(extensor, 0, l)) -
           original.sites_at.at(extensor_sites[l]))
              .norm() < 1e-12);
  }
  CHECK((imported.joint_anchors.at("mcp1.flexion") - original.joint_anchors.at("mcp1_flexion"))
            .norm() < 1e-12);
  CHECK(
      (imported.joint_axes.at("mcp1.abduction") - original.joint_axes.at("mcp1_abduction")).norm() <
      1e-12);
  CHECK((imported.joint_axes.at("pip1_flexion.flexion") - original.joint_axes.at("pip1_flexion"))
            .norm() < 1e-12);
  CHECK_THAT(imported.tendon_lengths.at("EXT1.0"),
             WithinAbs(original.tendon_lengths.at("extensor1"), 1e-12));
  CHECK_THAT(imported.tendon_lengths.at("EXT2.0"),
             WithinAbs(original.tendon_lengths.at("extensor2"), 1e-12));
  // The flexor wraps around the MCP cylinder: at mid-range (the reference pose) its two
  // contact points became via points, and its length there is MuJoCo's wrapped length.
  std::map<std::string, double> mid_model = {{"mcp1_flexion", 0.75},
                                             {"mcp1_abduction", 0},
                                             {"pip1_flexion", 0.75},
                                             {"mcp2_flexion", 0.75}};
  std::map<std::string, double> mid_rig;
  for (const MjcfRigReport::Coordinate& c : report.coordinates)
    mid_rig[mjcf_joint_name(c.joint, c.axis)] = mid_model.at(c.mjcf_joint);
  CHECK(rig.find_muscle("FLEX1")->strands[0].size() == 7);  // five sites, two contact points
  CHECK(report.wrap_points == 2);
  // MuJoCo's path runs along the cylinder between them (an arc: the tendon lies in a plane
  // across the cylinder's axis), the rig's along the chord.
  const double wrapped = inspect_mjcf(file_text(kFinger), mid_model).tendon_lengths.at("flexor1");
  MjcfOptions straight;  // the export's own wrap cylinders left out: the rig's chord is measured
  straight.joint_wraps = false;
  MjcfSummary mid = inspect_mjcf(rig_to_mjcf(rig, straight), mid_rig);
  const double chord = (mid.sites_at.at("FLEX1.0.3") - mid.sites_at.at("FLEX1.0.4")).norm();
  const double radius = 0.004;
  const double arc = 2 * radius * std::asin(chord / (2 * radius));
  CHECK(chord > 0.0005);  // 0.88 mm: the wrap is engaged
  CHECK_THAT(mid.tendon_lengths.at("FLEX1.0") + (arc - chord), WithinAbs(wrapped, 1e-9));
}

TEST_CASE("every locator's tendon point is its MJCF point, and the wrap reference pose matters") {
  Rig at_rest = finger_rig({}, nullptr, kFinger, WrapReference::Rest);
  Rig at_mid = finger_rig({}, nullptr, kFinger, WrapReference::MidRange);
  // At rest the straight flexor misses the cylinder: no contact points.
  CHECK(at_rest.find_muscle("FLEX1")->strands[0].size() == 5);
  CHECK(at_mid.find_muscle("FLEX1")->strands[0].size() == 7);
  MjcfLoadOptions rest;
  rest.wrap_reference = WrapReference::Rest;
  MjcfModel model = load_mjcf_model(kFinger, rest);
  const MjcfTendon& flexor = model.tendons.front();
  const Muscle& muscle = *at_rest.find_muscle("FLEX1");
  for (std::size_t l = 0; l < muscle.strands[0].size(); ++l) {
    const MuscleLocator& locator = muscle.strands[0][l];
    const Body& body = *at_rest.find_body(locator.body);
    CHECK((body.X_WB * locator.tendon_point_B() - flexor.path[l].p_W).norm() < 1e-15);
    CHECK(locator.height >= 0);
  }
}

TEST_CASE("mass properties from the hulls at bone density, or the model's own") {
  Rig from_meshes = finger_rig();
  // The fixture's tip mesh: hull volume 1.05333 cm³ (the hull of its eight corners, summed
  // face by face by hand), 1900 kg/m³. MuJoCo keeps mesh vertices as floats (about 1e-9 m
  // here), so the volume agrees to about 1e-7 of itself. (MuJoCo's own mass for this mesh
  // at its default 1000 kg/m³ is 1.068 g, 1.4% off the hull's 1.0533 g.)
  const Body& tip = *from_meshes.find_body("f1b");
  CHECK_THAT(tip.mass.volume, WithinAbs(1.0533333333333332e-6, 1e-13));
  CHECK_THAT(tip.mass.mass, WithinAbs(1900 * 1.0533333333333332e-6, 1e-9));
  CHECK(tip.mass.center_of_mass.norm() == 0);  // B's origin is the centre of mass
  MjcfRigOptions options;
  options.inertia = MjcfRigOptions::Inertia::Model;
  Rig from_model = finger_rig(options);
  MjcfModel model = load_mjcf_model(kFinger);
  const MjcfBody& f1b = model_body(model, "f1b");
  const Body& body = *from_model.find_body("f1b");
  CHECK(body.mass.mass == f1b.mass);
  CHECK((body.X_WB.translation() - f1b.p_WCm).norm() < 1e-15);
  CHECK((body.mass.inertia - f1b.inertia_W).norm() < 1e-18);
}

TEST_CASE("forces: one F for every muscle, and factors for every muscle and one") {
  MjcfRigOptions options;
  options.force = 20;
  options.force_scale = 0.5;
  options.force_scales = {{"FLEX1", 3}};
  Rig rig = finger_rig(options);
  CHECK(rig.find_muscle("FLEX1")->max_force == Approx(30));
  CHECK(rig.find_muscle("EXT1")->max_force == Approx(10));
  options.force_scales = {{"FLEX9", 3}};
  options.force_scales_source = {"--force-scale", 0};
  CHECK(error_text([&] { finger_rig(options); }) ==
        "--force-scale: no actuator 'FLEX9' in the model");
}

TEST_CASE("options: root, kinematic bodies, forces, joint settings, end effector") {
  MjcfRigOptions options;
  options.root = "mc1";
  options.kinematic = std::vector<std::string>{"mc1", "f1a"};
  options.force_scale = 0.1;
  options.forces = {{"EXT1", 7, {"--force", 0}}};
  options.joint_settings = {
      {JointSetting::Kind::Range, "pip1_flexion", "flexion", 0, 45, 0, {"--limit", 0}}};
  options.end_effectors = {{"f1b"}};
  options.stiffness = 0.3;
  MjcfRigReport report;
  Rig rig = finger_rig(options, &report);
  REQUIRE(rig.bodies.size() == 3);
  CHECK(rig.find_joint("mcp1")->axes[1].stiffness == 0.3);  // one spring for every axis, given
  CHECK(rig.bodies[1].kinematic);
  CHECK_FALSE(rig.bodies[2].kinematic);
  CHECK(rig.find_muscle("FLEX1")->max_force == 5);
  CHECK(rig.find_muscle("EXT1")->max_force ==
        Approx(0.7));                         // its own F, times the scale as every F is
  CHECK(rig.find_muscle("EXT2") == nullptr);  // on the other finger, left out
  CHECK_THAT(rig.find_joint("pip1_flexion")->axes[0].upper, WithinAbs(M_PI / 4, 1e-15));
  REQUIRE(rig.end_effectors.size() == 1);
  CHECK(rig.end_effectors.front().chain_start_joint == "mcp1");
  // The tip: the vertex of f1b's hull farthest from its joint (its mesh's (0.003, 0.024, 0.003)),
  // for both of f1b's sites are tendons'.
  CHECK(rig.end_effectors.front().point == EndEffector::Point::FarthestHullVertex);
  REQUIRE(report.end_points.size() == 1);
  CHECK(report.end_points.front().candidate_sites.empty());
  CHECK(report.end_points.front().from_farthest_vertex == 0);
  const Body& tip = *rig.find_body("f1b");
  const Eigen::Vector3d p_BJ =
      tip.X_WB.inverse() * rig.find_joint("pip1_flexion")->X_WJ.translation();
  for (const Eigen::Vector3d& v : tip.hull.vertices)
    CHECK((v - p_BJ).norm() <= (rig.end_effectors.front().p_BE_B - p_BJ).norm());
  MjcfModel model = load_mjcf_model(kFinger);
  const MjcfBody& f1b = model_body(model, "f1b");
  CHECK(distance_to_nearest(f1b.X_WM * Eigen::Vector3d(0.003, 0.024, 0.003),
                            {tip.X_WB * rig.end_effectors.front().p_BE_B}) < 1e-6);
}

TEST_CASE("what the rig cannot hold is an error naming it") {
  CHECK(error_text([] {
          finger_rig({}, nullptr,
                     edited_fixture("<joint name=\"pip1_flexion\" axis=\"1 0.1 0\"/>",
                                    "<joint name=\"pip1_flexion\" type=\"ball\"/>"));
        }).find("joint 'pip1_flexion' of body 'f1b' is a ball or free joint") != std::string::npos);
  CHECK(error_text([] {
          finger_rig({}, nullptr,
                     edited_fixture("name=\"mcp1_abduction\" pos=\"0.001 0.002 0\"",
                                    "name=\"mcp1_abduction\" pos=\"0 0 0\""));
        }).find("the joints of body 'f1a' have different anchors") != std::string::npos);
  CHECK(error_text([] {
          finger_rig({}, nullptr,
                     edited_fixture("<joint name=\"pip1_flexion\" axis=\"1 0.1 0\"/>",
                                    "<joint name=\"pip1_flexion\" axis=\"1 0.1 0\" ref=\"0.2\"/>"));
        }).find("joint 'pip1_flexion' has a reference position (ref)") != std::string::npos);
  CHECK(error_text([] {
          finger_rig(
              {}, nullptr,
              edited_fixture(
                  "<geom type=\"mesh\" mesh=\"tip\"/>\n              <site name=\"f1b_insertion\"",
                  "<inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-8 1e-8 1e-8\"/>\n"
                  "              <site name=\"f1b_insertion\""));
        }).find("body 'f1b' has no geom to make a hull of") != std::string::npos);
  MjcfRigOptions unknown_root;
  unknown_root.root = "hand";
  CHECK(error_text([&] { finger_rig(unknown_root); }).find("the root: no body 'hand'") !=
        std::string::npos);
  MjcfRigOptions unknown_force;
  unknown_force.forces = {{"FLEX9", 3, {"--force", 0}}};
  CHECK(error_text([&] { finger_rig(unknown_force); }) ==
        "--force: no actuator 'FLEX9' in the model");
  MjcfRigOptions root_tip;
  root_tip.end_effectors = {{"palm"}};
  CHECK(error_text([&] { finger_rig(root_tip); }).find("'palm' is the root") != std::string::npos);
  CHECK(error_text([] {
          load_mjcf_model(edited_fixture("<worldbody>", "<worldbody><bogus/>"));
        }).find("MuJoCo: ") != std::string::npos);
}

TEST_CASE("the joints above the root become base joints that place the root as MuJoCo does") {
  Rig rig = finger_rig();
  REQUIRE(rig.base_joints.size() == 2);
  CHECK(rig.base_joints[0].name == "wrist_deviation");
  CHECK(rig.base_joints[0].parent == "arm");
  CHECK(rig.base_joints[0].child == "palm");
  CHECK(rig.base_joints[1].axes.at(0).name == "flexion");
  // The palm's site, on the rig's root, where MuJoCo puts it with the wrist turned.
  const double deviation = 0.3, flexion = -0.5;
  MjcfSummary original = inspect_mjcf(file_text(kFinger),
                                      {{"wrist_deviation", deviation}, {"wrist_flexion", flexion}});
  const Eigen::Isometry3d X_W_root = root_pose(rig, {{deviation}, {flexion}});
  const MuscleLocator& palm_via = rig.find_muscle("FLEX1")->strands[0][1];
  REQUIRE(palm_via.body == "palm");
  CHECK((X_W_root * palm_via.tendon_point_B() - original.sites_at.at("palm_via")).norm() < 1e-12);
}

TEST_CASE("an end effector's chain starts at the joint into its finger's first body") {
  MjcfRigOptions options;
  options.end_effectors = {{"f1b"}};
  Rig rig = finger_rig(options);
  CHECK(rig.end_effectors.front().chain_start_joint ==
        "mc1");  // the weld of the metacarpal to the palm
  options.end_effectors = {{"f2a"}};
  CHECK(finger_rig(options).end_effectors.front().chain_start_joint == "mc2");
}

TEST_CASE("only the fingers holding the bodies asked for are kept, with the base") {
  MjcfRigOptions options;
  options.fingers = {"f2a"};
  MjcfRigReport report;
  Rig rig = finger_rig(options, &report);
  std::vector<std::string> names;
  for (const Body& body : rig.bodies) names.push_back(body.name);
  CHECK(names ==
        std::vector<std::string>{"palm", "mc1", "mc2", "f2a"});  // mc1 stays, welded to the base
  std::vector<std::string> muscles;
  for (const Muscle& muscle : rig.muscles) muscles.push_back(muscle.name);
  CHECK(muscles == std::vector<std::string>{"EXT2"});
  CHECK(std::find(report.left_out_muscles.begin(), report.left_out_muscles.end(),
                  "FLEX1: its path runs over 'f1a', which the rig leaves out") !=
        report.left_out_muscles.end());
  options.fingers = {"thumb"};
  CHECK(error_text([&] { finger_rig(options); }).find("fingers: no body 'thumb'") !=
        std::string::npos);
}

TEST_CASE("finger joints are stiffer towards the palm") {
  CHECK(finger_stiffness(1) == 0.1);
  CHECK(finger_stiffness(2) == 0.05);
  CHECK(finger_stiffness(3) == 0.02);
  CHECK(finger_stiffness(4) == 0.02);
}

TEST_CASE("several end effectors, one chain each in the order given: both fingers in one rig") {
  MjcfRigOptions options;
  options.fingers = {"f2a", "f1b"};
  options.end_effectors = {{"f2a"}, {"f1b"}};
  const Rig rig = finger_rig(options);
  REQUIRE(rig.end_effectors.size() == 2);
  CHECK(rig.end_effectors[0].name == "f2a_tip");
  CHECK(rig.end_effectors[0].chain_start_joint == "mc2");
  CHECK(rig.end_effectors[1].name == "f1b_tip");
  CHECK(rig.end_effectors[1].chain_start_joint == "mc1");
  CHECK(rig.muscles.size() == finger_rig({}).muscles.size());  // both fingers' muscles
  options.end_effectors = {{"f1b"}, {"f1b"}};
  CHECK(error_text([&] { finger_rig(options); }).find("end effector: 'f1b' is given twice") !=
        std::string::npos);
}

TEST_CASE("the sites a tendon uses: its path's, and its wrapping geoms' side sites") {
  const MjcfModel model = load_mjcf_model(kFinger);
  CHECK(model.sites.size() == 11);
  CHECK(model_site(model, "f1b_back").on_tendon);
  CHECK(model_site(model, "mcp1_side").on_tendon);  // the MCP cylinder's side site
  CHECK(model.bodies[model_site(model, "f1b_back").body].name == "f1b");
  const MjcfModel tips = load_mjcf_model(kTips);
  CHECK_FALSE(model_site(tips, "tip1").on_tendon);
  CHECK(model_site(tips, "b1_insertion").on_tendon);
}

TEST_CASE("an end effector lies at its body's one site that no tendon uses, or at the site given") {
  const MjcfModel model = load_mjcf_model(kTips);
  MjcfRigOptions options;
  options.end_effectors = {{"b1"}};
  MjcfRigReport report;
  Rig rig = rig_from_mjcf(model, options, &report);
  REQUIRE(rig.end_effectors.size() == 1);
  const EndEffector& tip = rig.end_effectors.front();
  CHECK(tip.name == "b1_tip");
  CHECK(tip.point == EndEffector::Point::Site);
  CHECK(tip.site == "tip1");
  const Body& b1 = *rig.find_body("b1");
  CHECK((b1.X_WB * tip.p_BE_B - model_site(model, "tip1").p_W).norm() < 1e-15);
  // tip1 (0, 0.021, -0.002) from the farthest vertex (0.003, 0.024, 0.003), in b1's frame.
  CHECK_THAT(report.end_points.front().from_farthest_vertex,
             WithinAbs(std::sqrt(43.0) * 1e-3, 1e-8));
  CHECK(format_mjcf_import_report(model, rig, report)
            .find("end effector: b1_tip on b1, chain from mcp1_flexion, at site tip1, 6.557 mm "
                  "from the hull vertex farthest from "
                  "its joint\n") != std::string::npos);

  // The rig's MuJoCo export puts its end effector's site where the model has tip1, as b1 turns.
  std::map<std::string, double> model_q = {{"mcp1_flexion", 0.5}, {"pip1_flexion", 0.9}}, rig_q;
  for (const MjcfRigReport::Coordinate& c : report.coordinates) {
    if (model_q.count(c.mjcf_joint))
      rig_q[mjcf_joint_name(c.joint, c.axis)] = model_q.at(c.mjcf_joint);
  }
  CHECK((inspect_mjcf(rig_to_mjcf(rig), rig_q).sites_at.at("b1_tip") -
         inspect_mjcf(file_text(kTips), model_q).sites_at.at("tip1"))
            .norm() < 1e-12);

  // Given: a site on the body (even a tendon's), or on a body welded to it (the nail).
  for (const std::string site : {"b1_insertion", "nail1_top"}) {
    options.end_effectors = {{"b1", site}};
    const Rig given = rig_from_mjcf(model, options);
    CHECK(given.end_effectors.front().point == EndEffector::Point::Site);
    CHECK(given.end_effectors.front().site == site);
    CHECK((given.find_body("b1")->X_WB * given.end_effectors.front().p_BE_B -
           model_site(model, site).p_W)
              .norm() < 1e-15);
  }
}

TEST_CASE(
    "with several sites that no tendon uses, the end effector takes the farthest hull vertex and "
    "says so") {
  const MjcfModel model = load_mjcf_model(kTips);
  MjcfRigOptions options;
  options.end_effectors = {{"b2"}, {"b1"}};
  MjcfRigReport report;
  const Rig rig = rig_from_mjcf(model, options, &report);
  const EndEffector& tip = rig.end_effectors.front();
  CHECK(tip.point == EndEffector::Point::FarthestHullVertex);
  REQUIRE(report.end_points.size() == 2);
  CHECK(report.end_points[0].candidate_sites == std::vector<std::string>{"pad2", "nail2"});
  CHECK(report.end_points[0].from_farthest_vertex == 0);
  const Body& b2 = *rig.find_body("b2");
  const MjcfBody& mjcf = model_body(model, "b2");
  CHECK(distance_to_nearest(mjcf.X_WM * Eigen::Vector3d(0.003, 0.024, 0.003),
                            {b2.X_WB * tip.p_BE_B}) < 1e-6);
  CHECK(rig.end_effectors[1].site == "tip1");  // each end effector by its own body's sites
  CHECK(format_mjcf_import_report(model, rig, report)
            .find("end effector: b2_tip on b2, chain from mcp2_flexion, at the hull vertex "
                  "farthest from its joint, not "
                  "guessing among b2's 2 sites that no tendon uses (pad2, nail2): take one with "
                  "--end-effector b2:SITE\n") != std::string::npos);
  options.end_effectors = {{"b2", "nail2"}};
  CHECK(rig_from_mjcf(model, options).end_effectors.front().site == "nail2");
}

TEST_CASE("an end-effector site the model lacks, or on another body, is an error naming both") {
  const MjcfModel model = load_mjcf_model(kTips);
  MjcfRigOptions options;
  options.end_effectors = {{"b1", "tip9"}};
  CHECK(error_text([&] { rig_from_mjcf(model, options); }) ==
        kTips + ": end effector b1:tip9: no site 'tip9' in the model");
  options.end_effectors = {{"b1", "a1_via"}};  // on the bone before, across a joint
  CHECK(error_text([&] { rig_from_mjcf(model, options); }) ==
        kTips +
            ": end effector b1:a1_via: site 'a1_via' is on body 'a1', neither 'b1' nor a body "
            "welded to it");
  options.end_effectors = {{"b2", "tip1"}};
  CHECK(error_text([&] {
          rig_from_mjcf(model, options);
        }).find("site 'tip1' is on body 'b1', neither 'b2'") != std::string::npos);
}

TEST_CASE("the model's joint dynamics: every axis's damping and spring are the model's own") {
  MjcfRigOptions options;
  options.model_joint_dynamics = true;
  const Rig rig = finger_rig(options);
  const Joint* mcp = rig.find_joint("mcp1");
  REQUIRE(mcp);
  for (const JointAxis& axis : mcp->axes) {
    CHECK(axis.damping == 0.05);  // the finger class's
    CHECK(axis.stiffness == 0);
  }
  const Rig sinew = finger_rig();
  CHECK(sinew.find_joint("mcp1")->axes[0].damping == RigBuildOptions().damping);
  CHECK(sinew.find_joint("mcp1")->axes[0].stiffness == finger_stiffness(1));
}
