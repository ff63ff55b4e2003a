#include <catch2/catch.hpp>

#include <cmath>

#include "lib/rig/rig_builder.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using sinew::test::error_text;
using sinew::test::forefinger_end;
using sinew::test::forefinger_hulls;
using sinew::test::forefinger_joints;
using sinew::test::forefinger_muscles;
using sinew::test::forefinger_rig;
using sinew::test::sample_path;

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

std::vector<std::string> body_names(const Rig& rig) {
  std::vector<std::string> names;
  for (const Body& body : rig.bodies) names.push_back(body.name);
  return names;
}

std::vector<std::string> axis_names(const Joint& joint) {
  std::vector<std::string> names;
  for (const JointAxis& axis : joint.axes) names.push_back(axis.name);
  return names;
}

const JointAxis& axis_of(const Rig& rig, const std::string& joint, const std::string& axis) {
  const Joint* found = rig.find_joint(joint);
  REQUIRE(found);
  for (const JointAxis& a : found->axes) {
    if (a.name == axis) return a;
  }
  FAIL("no axis " << joint << "." << axis);
  return found->axes.front();
}

JointSetting setting(JointSetting::Kind kind, const std::string& joint, const std::string& axis,
                     double lower = 0, double upper = 0) {
  JointSetting s;
  s.kind = kind;
  s.joint = joint;
  s.axis = axis;
  s.lower = lower;
  s.upper = upper;
  s.value = lower;
  s.source = {"t.limits", 7};
  return s;
}

std::string build_error(const std::vector<JointRecord>& joints,
                        const std::vector<MuscleGroupRecord>& muscles,
                        const std::optional<EndEffectorRecord>& end,
                        const RigBuildOptions& options = {}) {
  return error_text([&] { build_rig(forefinger_hulls(), joints, muscles, end, options); });
}

std::string options_error(const RigBuildOptions& options) {
  return build_error(forefinger_joints(), forefinger_muscles(), forefinger_end(), options);
}

}  // namespace

TEST_CASE("the sample's tree is walked from the root the .end implies") {
  Rig rig = forefinger_rig();
  CHECK(body_names(rig) == std::vector<std::string>{"WristBox", "MetacarpalPhalange",
                                                    "ProximalPhalange", "InterPhalange",
                                                    "DistalPhalange"});
  REQUIRE(rig.joints.size() == 4);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    CHECK(rig.joints[j].child == rig.bodies[j + 1].name);
    CHECK(rig.joints[j].parent == rig.bodies[j].name);
  }
  CHECK(rig.joints[0].name == "WristJnt");
  CHECK(rig.joints[3].name == "DIPJnt");  // its actor1 is the child
  CHECK(rig.joints[1].name == "MCPJnt");  // its actor1 is the parent
  CHECK(rig.name == "rig");
}

TEST_CASE("by default the root and the bodies welded to it are kinematic (§6.4)") {
  Rig rig = forefinger_rig();
  std::vector<bool> kinematic;
  for (const Body& body : rig.bodies) kinematic.push_back(body.kinematic);
  CHECK(kinematic == std::vector<bool>{true, true, false, false, false});
  RigBuildOptions options;
  options.kinematic = std::vector<std::string>{"ProximalPhalange"};
  Rig chosen = forefinger_rig(options);
  CHECK(chosen.find_body("ProximalPhalange")->kinematic);
  CHECK_FALSE(chosen.find_body("WristBox")->kinematic);
  options.kinematic = std::vector<std::string>{};
  for (const Body& body : forefinger_rig(options).bodies) CHECK_FALSE(body.kinematic);
  options.kinematic = std::vector<std::string>{"Nail"};
  CHECK(options_error(options) == "kinematic bodies: unknown body 'Nail'");
}

TEST_CASE("a body's frame has the world's axes and its origin at the centre of mass") {
  std::vector<BoneHull> hulls = forefinger_hulls();
  Rig rig = forefinger_rig();
  for (const BoneHull& hull : hulls) {
    const Body& body = *rig.find_body(hull.name);
    CHECK(body.X_WB.linear().isIdentity(0));
    CHECK(body.X_WB.translation() == hull.mass.center_of_mass);
    CHECK(body.mass.center_of_mass == Eigen::Vector3d::Zero());
    CHECK(body.mass.mass == hull.mass.mass);
    CHECK(body.mass.inertia == hull.mass.inertia);
    REQUIRE(body.hull.vertices.size() == hull.hull.vertices.size());
    for (std::size_t i = 0; i < hull.hull.vertices.size(); ++i) {
      CHECK((body.X_WB * body.hull.vertices[i] - hull.hull.vertices[i]).norm() < 1e-15);
    }
  }
}

TEST_CASE("joint frames reproduce the .jnt positions and axes, in metres") {
  Rig rig = forefinger_rig();
  for (const JointRecord& record : forefinger_joints()) {
    const Joint& joint = *rig.find_joint(record.name);
    INFO(record.name);
    CHECK(joint.X_WJ.translation() == maya_translation(record.matrix) * 0.01);
    for (int axis = 0; axis < 3; ++axis) {
      CHECK((joint.X_WJ.linear().col(axis) - maya_axis(record.matrix, axis).normalized()).norm() <
            1e-8);
    }
  }
}

TEST_CASE("joint axes by type, with eq. 4.1-4.4 and the springs as defaults") {
  Rig rig = forefinger_rig();
  CHECK(axis_names(*rig.find_joint("WristJnt")).empty());
  CHECK(axis_names(*rig.find_joint("MCPJnt")) == std::vector<std::string>{"abduction", "flexion"});
  CHECK(axis_names(*rig.find_joint("PIPJnt")) == std::vector<std::string>{"flexion"});
  const JointAxis& abduction = axis_of(rig, "MCPJnt", "abduction");
  CHECK(abduction.axis_J == Eigen::Vector3d::UnitY());
  CHECK(abduction.limited);
  CHECK_THAT(abduction.lower, Catch::Matchers::WithinAbs(-15 * kDegree, 1e-15));
  CHECK_THAT(axis_of(rig, "MCPJnt", "flexion").upper,
             Catch::Matchers::WithinAbs(90 * kDegree, 1e-15));
  CHECK_THAT(axis_of(rig, "PIPJnt", "flexion").upper,
             Catch::Matchers::WithinAbs(110 * kDegree, 1e-15));
  CHECK_THAT(axis_of(rig, "DIPJnt", "flexion").upper,
             Catch::Matchers::WithinAbs(90 * kDegree, 1e-15));
  CHECK(axis_of(rig, "DIPJnt", "flexion").axis_J == Eigen::Vector3d::UnitZ());
  CHECK(axis_of(rig, "DIPJnt", "flexion").stiffness == 0.02);
  CHECK(axis_of(rig, "DIPJnt", "flexion").damping == 0.02);
  CHECK(rig.couplings.empty());
}

TEST_CASE("without MCP/PIP/DIP in their names, joints take their role from their depth") {
  std::vector<JointRecord> joints = forefinger_joints();
  for (JointRecord& joint : joints) joint.name = "joint_" + std::to_string(joint.source.line);
  Rig rig = build_rig(forefinger_hulls(), joints, forefinger_muscles(), std::nullopt, [] {
    RigBuildOptions options;
    options.root = "WristBox";
    return options;
  }());
  // joint_14 was MCPJnt, joint_26 PIPJnt, joint_1 DIPJnt.
  CHECK_THAT(axis_of(rig, "joint_14", "abduction").upper,
             Catch::Matchers::WithinAbs(15 * kDegree, 1e-15));
  CHECK_THAT(axis_of(rig, "joint_26", "flexion").upper,
             Catch::Matchers::WithinAbs(110 * kDegree, 1e-15));
  CHECK_THAT(axis_of(rig, "joint_1", "flexion").upper,
             Catch::Matchers::WithinAbs(90 * kDegree, 1e-15));
}

TEST_CASE("settings override limits, springs and locks; 6-DoF joints lock their translations") {
  std::vector<JointRecord> joints = forefinger_joints();
  joints[2].type = JointType::SixDof;  // PIPJnt
  RigBuildOptions options;
  using Kind = JointSetting::Kind;
  options.joint_settings = {setting(Kind::Range, "MCPJnt", "flexion", -10, 100),
                            setting(Kind::Free, "MCPJnt", "abduction"),
                            setting(Kind::Range, "PIPJnt", "twist", 0, 0),
                            setting(Kind::Range, "PIPJnt", "abduction", 0, 0),
                            setting(Kind::Range, "PIPJnt", "x", -0.001, 0.002),
                            setting(Kind::Stiffness, "DIPJnt", "", 0.5),
                            setting(Kind::Damping, "DIPJnt", "", 0.05)};
  Rig rig = build_rig(forefinger_hulls(), joints, forefinger_muscles(), forefinger_end(), options);
  CHECK_THAT(axis_of(rig, "MCPJnt", "flexion").lower,
             Catch::Matchers::WithinAbs(-10 * kDegree, 1e-15));
  CHECK_FALSE(axis_of(rig, "MCPJnt", "abduction").limited);
  CHECK(axis_names(*rig.find_joint("PIPJnt")) == std::vector<std::string>{"x", "flexion"});
  CHECK(axis_of(rig, "PIPJnt", "x").kind == JointAxis::Kind::Translation);
  CHECK(axis_of(rig, "PIPJnt", "x").upper == 0.002);  // metres, as given
  CHECK(axis_of(rig, "PIPJnt", "x").stiffness == 0);
  CHECK(axis_of(rig, "DIPJnt", "flexion").stiffness == 0.5);
  CHECK(axis_of(rig, "DIPJnt", "flexion").damping == 0.05);
  // Eq. 4.5 for a middle finger: MCP abduction 0:0 leaves a hinge.
  options.joint_settings = {setting(Kind::Range, "MCPJnt", "abduction", 0, 0)};
  CHECK(axis_names(*forefinger_rig(options).find_joint("MCPJnt")) ==
        std::vector<std::string>{"flexion"});
}

TEST_CASE("settings naming what the rig lacks are errors at the setting") {
  using Kind = JointSetting::Kind;
  RigBuildOptions options;
  options.joint_settings = {setting(Kind::Range, "KnuckleJnt", "flexion", 0, 10)};
  CHECK(
      options_error(options) ==
      "t.limits:7: unknown joint 'KnuckleJnt' (the joints are: WristJnt, MCPJnt, PIPJnt, DIPJnt)");
  options.joint_settings = {setting(Kind::Range, "PIPJnt", "abduction", 0, 10)};
  CHECK(options_error(options) ==
        "t.limits:7: joint 'PIPJnt' has no axis 'abduction' (its axes: flexion)");
  options.joint_settings = {setting(Kind::Stiffness, "WristJnt", "", 1)};
  CHECK(options_error(options) ==
        "t.limits:7: joint 'WristJnt' is a fixjnt: it has no axes to limit or spring");
  options.joint_settings = {setting(Kind::Range, "PIPJnt", "flexion", 5, 5)};
  CHECK(options_error(options) ==
        "t.limits:7: PIPJnt.flexion: a range of one value other than 0 would hold the joint away "
        "from its rest pose; "
        "0:0 locks it at rest");
}

TEST_CASE("coupling (--couple-dip-pip) holds each DIP to its PIP (eq. 4.7)") {
  RigBuildOptions options;
  options.couple_dip_pip = true;
  Rig rig = forefinger_rig(options);
  REQUIRE(rig.couplings.size() == 1);
  CHECK(rig.couplings[0].joint == "DIPJnt");
  CHECK(rig.couplings[0].axis == "flexion");
  CHECK(rig.couplings[0].reference_joint == "PIPJnt");
  CHECK(rig.couplings[0].reference_axis == "flexion");
  CHECK(rig.couplings[0].ratio == 2.0 / 3.0);
  options.joint_settings = {setting(JointSetting::Kind::Range, "PIPJnt", "flexion", 0, 0)};
  CHECK(options_error(options) ==
        "the DIP-PIP coupling: no DIP joint has a PIP joint next to it towards the root");
}

TEST_CASE("the root: --root, else the .end, else an error") {
  RigBuildOptions options;
  options.root = "DistalPhalange";
  Rig reversed = forefinger_rig(options);
  CHECK(body_names(reversed).front() == "DistalPhalange");
  CHECK(reversed.find_joint("DIPJnt")->parent == "DistalPhalange");
  CHECK(reversed.find_joint("MCPJnt")->child == "MetacarpalPhalange");
  CHECK(reversed.bodies.front().kinematic);
  CHECK_FALSE(reversed.find_body("WristBox")->kinematic);
  CHECK(build_error(forefinger_joints(), forefinger_muscles(), std::nullopt) ==
        "cannot tell the root body: name it, or give an end-effector file");
  options.root = "Palm";
  CHECK(options_error(options) == "the root: unknown body 'Palm'");
  EndEffectorRecord end = forefinger_end();
  end.link_joint = "ElbowJnt";
  CHECK(build_error(forefinger_joints(), forefinger_muscles(), end) ==
        sample_path("forefinger.end") + ":2: linkID: unknown joint 'ElbowJnt'");
  end = forefinger_end();
  end.end_body = "Nail";
  CHECK(build_error(forefinger_joints(), forefinger_muscles(), end) ==
        sample_path("forefinger.end") +
            ":4: endlink: unknown body 'Nail' (the hulls are: WristBox, MetacarpalPhalange, "
            "ProximalPhalange, InterPhalange, DistalPhalange)");
}

TEST_CASE("a joint naming an unknown body, or joints that are no tree, are errors at their line") {
  std::vector<JointRecord> joints = forefinger_joints();
  joints[1].actor2 = "Nail";
  CHECK(build_error(joints, forefinger_muscles(), forefinger_end()) ==
        sample_path("forefinger.jnt") +
            ":18: joint 'MCPJnt': unknown body 'Nail' (the hulls are: WristBox, "
            "MetacarpalPhalange, ProximalPhalange, InterPhalange, DistalPhalange)");
  joints = forefinger_joints();
  for (int k : {0, 1, 2, 4, 5, 6}) joints[2].matrix[k] = 0;  // PIPJnt's x and y axes
  CHECK(build_error(joints, forefinger_muscles(), forefinger_end()) ==
        sample_path("forefinger.jnt") + ":26: joint 'PIPJnt': the matrix's axes span no frame");
  joints = forefinger_joints();
  JointRecord loop = joints[0];
  loop.name = "LoopJnt";
  loop.actor2 = "WristBox";
  loop.source = {"extra.jnt", 3};
  joints.push_back(loop);
  RigBuildOptions from_wrist;
  from_wrist.root = "WristBox";
  CHECK(build_error(joints, forefinger_muscles(), forefinger_end(), from_wrist) ==
        "extra.jnt:3: joint 'LoopJnt' closes a loop: 'DistalPhalange' and 'WristBox' are already "
        "joined; the joints "
        "must form a tree");
  joints = forefinger_joints();
  joints.erase(joints.begin());  // DIPJnt: the distal phalanx hangs free
  CHECK(build_error(joints, forefinger_muscles(), std::nullopt, from_wrist) ==
        sample_path("forefinger.bdy") +
            ":50: body 'DistalPhalange' is not joined to the root 'WristBox' by any joint");
  CHECK(build_error(joints, forefinger_muscles(), forefinger_end()) ==
        sample_path("forefinger.end") +
            ":2: linkID: joint 'WristJnt' is not connected to the endlink body 'DistalPhalange'");
}

TEST_CASE("muscles: locators on known bodies, heights and forces") {
  RigBuildOptions options;
  options.forces = {{"muscleGrp_ABD", 2.5, {"--force", 0}}};
  options.default_force = 12;
  options.default_height = 0.003;
  std::vector<MuscleGroupRecord> muscles = forefinger_muscles();
  muscles[0].strands[0].locators[2].height = 0.1;  // cm
  Rig rig = build_rig(forefinger_hulls(), forefinger_joints(), muscles, forefinger_end(), options);
  CHECK(rig.find_muscle("muscleGrp_ABD")->max_force == 2.5);
  CHECK(rig.find_muscle("muscleGrp_ADD")->max_force == 12);
  const std::vector<MuscleLocator>& path = rig.find_muscle("muscleGrp_distalEXT")->strands.at(0);
  CHECK(path[2].height == 0.1 * 0.01);
  CHECK(path[3].height == 0.003);
  CHECK(path[0].body == "MetacarpalPhalange");
  CHECK(path[6].body == "DistalPhalange");
  CHECK((path[3].tendon_point_B() - path[3].p_BL_B - 0.003 * path[3].normal_B).norm() < 1e-15);

  options.forces = {{"muscleGrp_lumbrical", 1, {"--force", 0}}};
  CHECK(options_error(options) == "--force: unknown muscle group 'muscleGrp_lumbrical'");
  muscles = forefinger_muscles();
  muscles[1].strands[0].locators[3].segment = "Nail";
  CHECK(build_error(forefinger_joints(), muscles, forefinger_end()) ==
        sample_path("forefinger.mus") + ":114: segment: unknown body 'Nail'");
}

TEST_CASE("a locator the ray cast cannot place is an error at its line") {
  std::vector<MuscleGroupRecord> muscles = forefinger_muscles();
  muscles[0].strands[0].locators[3].matrix[13] += 1;  // 1 cm above the proximal phalanx
  CHECK(build_error(forefinger_joints(), muscles, forefinger_end()) ==
        sample_path("forefinger.mus") +
            ":34: locator order=3 of 'muscleGrp_distalEXT' on 'ProximalPhalange': the "
            "locator's foot lies 9.57 mm outside the hull (tolerance 0.055 mm)");
}

TEST_CASE(
    "the extensors' locators lie on the dorsal faces, the flexors' on the palmar, ABD and ADD on "
    "the sides") {
  Rig rig = forefinger_rig();
  auto normals = [&](const std::string& muscle) {
    std::vector<Eigen::Vector3d> n;
    for (const MuscleLocator& locator : rig.find_muscle(muscle)->strands.at(0))
      n.push_back(locator.normal_B);
    return n;
  };
  for (const char* extensor : {"muscleGrp_distalEXT", "muscleGrp_interEXT", "muscleGrp_proxiEXT"}) {
    for (const Eigen::Vector3d& n : normals(extensor)) CHECK(n.y() > 0.68);
  }
  for (const char* flexor :
       {"muscleGrp_distalFLEX", "muscleGrp_interFLEX", "muscleGrp_proxiFLEX"}) {
    for (const Eigen::Vector3d& n : normals(flexor)) CHECK(n.y() < -0.68);
  }
  for (const Eigen::Vector3d& n : normals("muscleGrp_ABD")) CHECK(n.z() > 0.99);
  for (const Eigen::Vector3d& n : normals("muscleGrp_ADD")) CHECK(n.z() < -0.99);
}

TEST_CASE("the end effector is the .end point, in its body's frame") {
  Rig rig = forefinger_rig();
  REQUIRE(rig.end_effectors.size() == 1);
  CHECK(rig.end_effectors[0].name == "endEffectorPointLocator");
  CHECK(rig.end_effectors[0].body == "DistalPhalange");
  CHECK(rig.end_effectors[0].chain_start_joint == "WristJnt");
  Eigen::Vector3d p_WE = rig.find_body("DistalPhalange")->X_WB * rig.end_effectors[0].p_BE_B;
  CHECK((p_WE - Eigen::Vector3d(-12.88794707, 6.529908363, 1.065800936) * 0.01).norm() < 1e-15);
}
