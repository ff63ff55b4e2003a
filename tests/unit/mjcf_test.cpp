#include <catch2/catch.hpp>

#include "lib/paths/muscle_paths.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_model_check.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using sinew::test::error_text;
using sinew::test::forefinger_rig;

namespace {

Eigen::Vector3d fingertip(const std::string& xml, const std::map<std::string, double>& q) {
  return inspect_mjcf(xml, q).sites_at.at("endEffectorPointLocator");
}

double tendon(const std::string& xml, const std::string& name,
              const std::map<std::string, double>& q) {
  return inspect_mjcf(xml, q).tendon_lengths.at(name);
}

}  // namespace

TEST_CASE("the sample rig's MJCF loads in MuJoCo with every body, joint axis, tendon and site") {
  RigBuildOptions options;
  options.couple_dip_pip = true;
  Rig rig = forefinger_rig(options);
  MjcfSummary model = inspect_mjcf(rig_to_mjcf(rig));
  CHECK(model.bodies == 1 + 5);      // the world and the five bones
  CHECK(model.joints == 2 + 1 + 1);  // MCP abduction and flexion, PIP, DIP; the wrist is welded
  CHECK(model.meshes == 5);
  CHECK(model.tendons == 8);
  // Every locator, the end effector, and a side site per wrap cylinder (the via-point model's).
  std::size_t wraps = 0;
  for (const TendonPath& path : muscle_paths(rig).strands) {
    for (const TendonCrossing& crossing : path.crossings) wraps += crossing.wrap.has_value();
  }
  CHECK(wraps == 14);
  CHECK(model.sites == 2 * (7 + 5 + 3) + 2 * 3 + 1 + static_cast<int>(wraps));
  CHECK(model.equalities == 1);
}

TEST_CASE("in MuJoCo the joints sit at the .jnt positions and the sites at the tendon points") {
  Rig rig = forefinger_rig();
  MjcfSummary model = inspect_mjcf(rig_to_mjcf(rig));
  for (const JointRecord& record : sinew::test::forefinger_joints()) {
    const Joint& joint = *rig.find_joint(record.name);
    for (const JointAxis& axis : joint.axes) {
      std::string name = mjcf_joint_name(joint.name, axis.name);
      INFO(name);
      CHECK((model.joint_anchors.at(name) - maya_translation(record.matrix) * 0.01).norm() < 1e-12);
      CHECK((model.joint_axes.at(name) - joint.X_WJ.linear() * axis.axis_J).norm() < 1e-12);
    }
  }
  for (const Muscle& muscle : rig.muscles) {
    const std::vector<MuscleLocator>& strand = muscle.strands.at(0);
    for (std::size_t l = 0; l < strand.size(); ++l) {
      Eigen::Vector3d p_W = rig.find_body(strand[l].body)->X_WB * strand[l].tendon_point_B();
      CHECK((model.sites_at.at(mjcf_site_name(muscle, 0, l)) - p_W).norm() < 1e-12);
    }
  }
}

TEST_CASE("positive flexion moves the fingertip to the palmar side, positive abduction to +z") {
  std::string xml = rig_to_mjcf(forefinger_rig());
  Eigen::Vector3d rest = fingertip(xml, {});
  for (const char* joint : {"MCPJnt.flexion", "PIPJnt.flexion", "DIPJnt.flexion"}) {
    INFO(joint);
    CHECK(fingertip(xml, {{joint, 0.3}}).y() < rest.y() - 1e-3);
    // Flexion stretches every extensor that crosses the joint and shortens its flexor.
    CHECK(tendon(xml, "muscleGrp_distalEXT.0", {{joint, 0.3}}) >
          tendon(xml, "muscleGrp_distalEXT.0", {}));
    CHECK(tendon(xml, "muscleGrp_distalFLEX.0", {{joint, 0.3}}) <
          tendon(xml, "muscleGrp_distalFLEX.0", {}));
  }
  CHECK(fingertip(xml, {{"MCPJnt.abduction", 0.2}}).z() > rest.z() + 1e-3);
  CHECK(tendon(xml, "muscleGrp_ABD.0", {{"MCPJnt.abduction", 0.2}}) <
        tendon(xml, "muscleGrp_ABD.0", {}));
  CHECK(tendon(xml, "muscleGrp_ADD.0", {{"MCPJnt.abduction", 0.2}}) >
        tendon(xml, "muscleGrp_ADD.0", {}));
}

TEST_CASE("a dynamic root floats on a free joint; a kinematic one is a mocap body") {
  RigBuildOptions options;
  options.kinematic = std::vector<std::string>{};
  std::string xml = rig_to_mjcf(forefinger_rig(options));
  CHECK(inspect_mjcf(xml).joints == 5);
  CHECK(xml.find("<freejoint name=\"WristBox.free\"/>") != std::string::npos);
  CHECK(rig_to_mjcf(forefinger_rig()).find("<body name=\"WristBox\" pos=") != std::string::npos);
  CHECK(rig_to_mjcf(forefinger_rig()).find("mocap=\"true\"") != std::string::npos);
}

TEST_CASE("MuJoCo's refusal is an error carrying its message") {
  std::string message =
      error_text([] { inspect_mjcf("<mujoco><worldbody><bogus/></worldbody></mujoco>"); });
  CHECK(message.rfind("MuJoCo: ", 0) == 0);
  CHECK(message.find("bogus") != std::string::npos);
  CHECK(error_text([] {
          inspect_mjcf("<mujoco/>", {{"MCPJnt.flexion", 1}});
        }) == "MuJoCo: no hinge or slide joint named 'MCPJnt.flexion'");
}

TEST_CASE("without muscle paths the MJCF has no sites or tendons; joined bones never collide") {
  MjcfOptions options;
  options.muscle_paths = false;
  const std::string xml = rig_to_mjcf(forefinger_rig(), options);
  MjcfSummary model = inspect_mjcf(xml);
  CHECK(model.tendons == 0);
  CHECK(model.sites == 0);
  CHECK(model.joints == 4);
  for (const char* pair : {"body1=\"WristBox\" body2=\"MetacarpalPhalange\"",
                           "body1=\"MetacarpalPhalange\" body2=\"ProximalPhalange\"",
                           "body1=\"InterPhalange\" body2=\"DistalPhalange\""}) {
    CHECK(xml.find(std::string("<exclude ") + pair + "/>") != std::string::npos);
  }
}

TEST_CASE("a d6jnt becomes slide and hinge joints, its locked axes left out") {
  std::vector<JointRecord> joints = sinew::test::forefinger_joints();
  joints[2].type = JointType::SixDof;  // PIPJnt
  RigBuildOptions options;
  options.joint_settings = {{JointSetting::Kind::Range, "PIPJnt", "x", -0.001, 0.001, 0, {}}};
  Rig rig = build_rig(sinew::test::forefinger_hulls(), joints, sinew::test::forefinger_muscles(),
                      sinew::test::forefinger_end(), options);
  std::string xml = rig_to_mjcf(rig);
  MjcfSummary model = inspect_mjcf(xml);
  CHECK(model.joints == 2 + 4 + 1);  // PIP: x, twist, abduction, flexion
  CHECK(xml.find("<joint name=\"PIPJnt.x\" type=\"slide\"") != std::string::npos);
  Eigen::Vector3d slid =
      inspect_mjcf(xml, {{"PIPJnt.x", 0.001}}).sites_at.at("endEffectorPointLocator");
  Eigen::Vector3d rest = model.sites_at.at("endEffectorPointLocator");
  CHECK(((slid - rest) - 0.001 * rig.find_joint("PIPJnt")->X_WJ.linear().col(0)).norm() < 1e-12);
}

TEST_CASE("with MuJoCo's own constraints the model keeps MuJoCo's default solver and limits") {
  sinew::MjcfOptions options;
  const std::string near_hard = sinew::rig_to_mjcf(forefinger_rig(), options);
  CHECK(near_hard.find("solver=\"PGS\"") != std::string::npos);
  CHECK(near_hard.find("solreflimit=") != std::string::npos);
  options.physics.constraints = sinew::Constraints::MuJoCo;
  const std::string mujoco = sinew::rig_to_mjcf(forefinger_rig(), options);
  CHECK(mujoco.find("solver=") == std::string::npos);
  CHECK(mujoco.find("solreflimit=") == std::string::npos);
  CHECK(mujoco.find("solimplimit=") == std::string::npos);
  CHECK_NOTHROW(sinew::inspect_mjcf(mujoco));
}

TEST_CASE("with constraint_rows a model without contacts has room for its limits and couplings") {
  RigBuildOptions couple;
  couple.couple_dip_pip = true;
  const Rig rig = forefinger_rig(couple);
  REQUIRE(rig.couplings.size() == 1);
  int rows = 1;  // the coupling
  for (const Joint& joint : rig.joints) {
    for (const JointAxis& axis : joint.axes) rows += axis.limited ? 1 : 0;
  }
  REQUIRE(rows > 1);
  MjcfOptions options;
  options.constraint_rows = true;
  CHECK(rig_to_mjcf(rig, options).find("<size njmax=\"" + std::to_string(rows) + "\"/>") !=
        std::string::npos);
  CHECK(inspect_mjcf(rig_to_mjcf(rig, options)).joints == 4);
  options.physics.collisions = true;  // contacts: MuJoCo's own room
  CHECK(rig_to_mjcf(rig, options).find("<size") == std::string::npos);
  CHECK(rig_to_mjcf(rig).find("<size") == std::string::npos);  // an export: a user may add contacts
}
