#include <catch2/catch.hpp>

#include "formats/rig_file.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;
using sinew::test::error_text;
using sinew::test::forefinger_rig;

namespace {

std::string rig_error(const std::string& text) {
  return error_text([&] { parse_rig("t.rig", text); });
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The 1-based number of the line where `what` first starts in `text`.
int line_of(const std::string& text, const std::string& what) {
  std::size_t at = text.find(what);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

Rig full_rig() {
  RigBuildOptions options;
  options.couple_dip_pip = true;
  options.joint_settings.push_back({JointSetting::Kind::Free, "MCPJnt", "abduction", 0, 0, 0, {}});
  Rig rig = forefinger_rig(options);
  rig.joints[2].X_WJ.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return rig;
}

}  // namespace

TEST_CASE("a rig file round-trips exactly") {
  Rig rig = full_rig();
  std::string text = format_rig(rig);
  Rig again = parse_rig("again.rig", text);
  CHECK(format_rig(again) == text);
  CHECK(again.name == rig.name);
  CHECK(again.gravity == rig.gravity);
  REQUIRE(again.bodies.size() == rig.bodies.size());
  for (std::size_t i = 0; i < rig.bodies.size(); ++i) {
    CHECK(again.bodies[i].name == rig.bodies[i].name);
    CHECK(again.bodies[i].kinematic == rig.bodies[i].kinematic);
    CHECK(again.bodies[i].X_WB.matrix() == rig.bodies[i].X_WB.matrix());
    CHECK(again.bodies[i].hull.vertices == rig.bodies[i].hull.vertices);
    CHECK(again.bodies[i].hull.triangles == rig.bodies[i].hull.triangles);
    CHECK(again.bodies[i].mass.inertia == rig.bodies[i].mass.inertia);
  }
  CHECK(again.joints[2].X_WJ.matrix() == rig.joints[2].X_WJ.matrix());
  CHECK_FALSE(again.find_joint("MCPJnt")->axes[0].limited);
  CHECK(again.find_joint("PIPJnt")->axes[0].upper == rig.find_joint("PIPJnt")->axes[0].upper);
  REQUIRE(again.muscles.size() == 8);
  CHECK(again.muscles[7].strands[0][2].p_BL_B == rig.muscles[7].strands[0][2].p_BL_B);
  CHECK(again.muscles[7].strands[0][2].height == rig.muscles[7].strands[0][2].height);
  REQUIRE(again.couplings.size() == 1);
  CHECK(again.couplings[0].ratio == 2.0 / 3.0);
  REQUIRE(again.end_effectors.size() == 1);
  CHECK(again.end_effectors[0].p_BE_B == rig.end_effectors[0].p_BE_B);
}

TEST_CASE("a rig without muscles, couplings or end effector round-trips too") {
  Rig rig = full_rig();
  rig.muscles.clear();
  rig.couplings.clear();
  rig.end_effectors.clear();
  std::string text = format_rig(rig);
  CHECK(format_rig(parse_rig("again.rig", text)) == text);
}

TEST_CASE("base joints round-trip, and must each move something") {
  Rig rig = full_rig();
  Joint wrist = rig.joints[1];
  wrist.name = "wrist_flexion";
  wrist.parent = "radius";
  wrist.child = rig.bodies[0].name;
  rig.base_joints = {wrist};
  std::string text = format_rig(rig);
  Rig again = parse_rig("again.rig", text);
  CHECK(format_rig(again) == text);
  REQUIRE(again.base_joints.size() == 1);
  CHECK(again.base_joints[0].parent == "radius");  // need not be a body of the rig
  CHECK(again.base_joints[0].X_WJ.matrix() == wrist.X_WJ.matrix());
  const std::string block = text.substr(text.find("<basejoint>"));
  std::string bare = text;
  bare.replace(bare.find("<basejoint>"), block.find("</basejoint>") + 13,
               "<basejoint>\nname=w\ntype=revjnt\nparent=a\nchild=b\n<matrix>\n1 0 0 0\n0 1 0 0\n0 "
               "0 1 0\n0 0 0 1\n</matrix>\n</basejoint>\n");
  CHECK(rig_error(bare) == "t.rig:" + std::to_string(line_of(text, "<basejoint>")) +
                               ": base joint 'w' has no axis: it would place nothing");
  CHECK(rig_error(replaced(text, "name=wrist_flexion", "name=PIPJnt"))
            .find("base joint 'PIPJnt' is named as a joint") != std::string::npos);
}

TEST_CASE("malformed rig files are errors at their line") {
  std::string text = format_rig(full_rig());
  int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  CHECK(rig_error("") == "t.rig:1: empty file");
  std::string truncated = text.substr(0, text.find("</strand>"));
  CHECK(rig_error(truncated) ==
        "t.rig:" + std::to_string(std::count(truncated.begin(), truncated.end(), '\n')) +
            ": expected </strand>, found end of file");
  CHECK(rig_error(replaced(text, "body=ProximalPhalange", "body=Nail")) ==
        "t.rig:" + std::to_string(line_of(text, "body=ProximalPhalange")) +
            ": unknown body 'Nail'");
  CHECK(rig_error(replaced(text, "child=ProximalPhalange", "child=DistalPhalange")) ==
        "t.rig:" + std::to_string(line_of(text, "<joint>\nname=MCPJnt")) +
            ": joint 'MCPJnt': joint 2 must move body 2 'ProximalPhalange' (the bodies come parent "
            "first, the root first)");
  CHECK(rig_error(replaced(text, "parent=InterPhalange", "parent=DistalPhalange")) ==
        "t.rig:" + std::to_string(line_of(text, "<joint>\nname=DIPJnt")) +
            ": joint 'DIPJnt': its parent 'DistalPhalange' must be a body before its child");
  CHECK(rig_error(replaced(text, "<matrix>\n1 0 0 0", "<matrix>\n2 0 0 0")) ==
        "t.rig:7: the <matrix> is not a rigid transform (rotation rows, translation in the last "
        "row)");
  CHECK(rig_error(replaced(text, "kinematic=1", "kinematic=yes")) ==
        "t.rig:6: kinematic: 'yes' is not 0 or 1");
  CHECK(rig_error(replaced(text, "motion=rotation", "motion=twist"))
            .find("'twist' is not rotation or translation") != std::string::npos);
  CHECK(rig_error(replaced(text, "gravity=0 -9.81 0", "gravity=0 nan 0")) ==
        "t.rig:3: gravity: 'nan' is not a finite number");
  CHECK(rig_error(replaced(text, "referencejoint=PIPJnt", "referencejoint=KnuckleJnt")) ==
        "t.rig:" + std::to_string(line_of(text, "<coupling>")) + ": unknown joint 'KnuckleJnt'");
  CHECK(rig_error(text + "<rig>\n") ==
        "t.rig:" + std::to_string(lines + 1) + ": text after </rig>");
}

TEST_CASE("a rig with several end effectors writes them in order and reads them back") {
  const Rig rig = test::two_box_fingers();
  const std::string text = format_rig(rig);
  const Rig again = parse_rig("hand.rig", text);
  REQUIRE(again.end_effectors.size() == 2);
  CHECK(again.end_effectors[0].name == "tip");
  CHECK(again.end_effectors[1].name == "tip2");
  CHECK(again.end_effectors[1].body == "Distal2");
  CHECK(again.end_effectors[1].chain_start_joint == "MCP2");
  CHECK(again.end_effectors[1].p_BE_B == rig.end_effectors[1].p_BE_B);
  CHECK(format_rig(again) == text);
  const std::string twice = replaced(text, "name=tip2", "name=tip");
  CHECK(rig_error(twice) ==
        "t.rig:" + std::to_string(line_of(twice, "<endeffector>\nname=tip\nbody=Distal2")) +
            ": a second end effector named 'tip'");
}

TEST_CASE(
    "an end effector's point round-trips; a rig that does not say reads and writes as before") {
  CHECK(forefinger_rig().end_effectors.front().point ==
        EndEffector::Point::EndFile);  // the thesis's route
  CHECK(format_rig(forefinger_rig()).find("\npoint=end-file\nchainstart=WristJnt\n") !=
        std::string::npos);
  Rig rig = test::two_box_fingers();
  rig.end_effectors[0].point = EndEffector::Point::Site;
  rig.end_effectors[0].site = "IFtip";
  rig.end_effectors[1].point = EndEffector::Point::FarthestHullVertex;
  const std::string text = format_rig(rig);
  CHECK(text.find("\npoint=site IFtip\nchainstart=") != std::string::npos);
  CHECK(text.find("\npoint=farthest-hull-vertex\n") != std::string::npos);
  const Rig again = parse_rig("hand.rig", text);
  CHECK(again.end_effectors[0].point == EndEffector::Point::Site);
  CHECK(again.end_effectors[0].site == "IFtip");
  CHECK(again.end_effectors[1].point == EndEffector::Point::FarthestHullVertex);
  CHECK(again.end_effectors[1].site.empty());
  CHECK(format_rig(again) == text);
  // An older rig, without point=.
  const std::string old =
      replaced(replaced(text, "point=site IFtip\n", ""), "point=farthest-hull-vertex\n", "");
  const Rig unrecorded = parse_rig("old.rig", old);
  CHECK(unrecorded.end_effectors[0].point == EndEffector::Point::Unrecorded);
  CHECK(unrecorded.end_effectors[0].p_BE_B == rig.end_effectors[0].p_BE_B);
  CHECK(format_rig(unrecorded) == old);
  // rig-import skeleton's: a skeleton joint's name, spaces and all (a BVH End Site's).
  rig.end_effectors[1].point = EndEffector::Point::SkeletonJoint;
  rig.end_effectors[1].site = "DIPJnt End Site";
  const std::string skeleton = format_rig(rig);
  CHECK(skeleton.find("\npoint=skeleton-joint DIPJnt End Site\n") != std::string::npos);
  const Rig from_skeleton = parse_rig("hand.rig", skeleton);
  CHECK(from_skeleton.end_effectors[1].point == EndEffector::Point::SkeletonJoint);
  CHECK(from_skeleton.end_effectors[1].site == "DIPJnt End Site");
  CHECK(rig_error(replaced(text, "point=site IFtip", "point=nearest")) ==
        "t.rig:" + std::to_string(line_of(text, "point=site IFtip")) +
            ": point: 'nearest' is not end-file, farthest-hull-vertex, site NAME or skeleton-joint "
            "NAME");
  CHECK(
      rig_error(replaced(text, "point=site IFtip", "point=site")).find("'site' is not end-file") !=
      std::string::npos);
}

namespace {

// The box finger with its flexor kept as a model muscle: two sites, a cylinder wrap with a
// side site, and a sphere wrap without.
Rig rig_with_model_muscle() {
  Rig rig = test::box_finger();
  ModelMuscle model;
  model.tendon = "flexor_tendon";
  model.tendon_stiffness = 0.5;
  model.tendon_damping = 0.1;
  model.spring_length = -1;
  model.time_constants = {0.01, 0.04};
  model.range = {0.75, 1.05};
  model.scale = 200;
  model.lmin = 0.5;
  model.lmax = 1.6;
  model.vmax = 1.5;
  model.fpmax = 1.3;
  model.fvmax = 1.2;
  model.length_range = {0.1 / 3, 0.081234567890123};
  auto site = [](const std::string& name, const std::string& body, Eigen::Vector3d p) {
    ModelTendonPoint point;
    point.site = ModelTendonSite{name, body, p};
    return point;
  };
  ModelTendonWrap cylinder;
  cylinder.name = "mcp_wrap";
  cylinder.body = "Proximal";
  cylinder.shape = ModelTendonWrap::Shape::Cylinder;
  cylinder.radius = 0.0055;
  cylinder.half_length = 0.01;
  cylinder.X_BG.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  cylinder.X_BG.translation() = Eigen::Vector3d(0.0191, -0.003, 1.0 / 7);
  cylinder.side = ModelTendonSite{"mcp_side", "Base", Eigen::Vector3d(0.001, -0.02, 0.1 / 3)};
  ModelTendonWrap sphere;
  sphere.name = "pip_condyle";
  sphere.body = "Middle";
  sphere.shape = ModelTendonWrap::Shape::Sphere;
  sphere.radius = 0.004;
  sphere.X_BG.translation() = Eigen::Vector3d(0.02, -0.001, 0);
  ModelTendonPoint cylinder_point, sphere_point;
  cylinder_point.wrap = cylinder;
  sphere_point.wrap = sphere;
  model.path = {site("flexor_origin", "Base", Eigen::Vector3d(0.01, -0.006, 0)), cylinder_point,
                site("flexor_via", "Proximal", Eigen::Vector3d(-0.01, -0.0061, 0.0001)),
                sphere_point, site("flexor_insertion", "Distal", Eigen::Vector3d(0, -0.005, 0))};
  rig.muscles[0].model = model;
  return rig;
}

}  // namespace

TEST_CASE("a model muscle round-trips exactly at the end of its <muscle>") {
  const Rig rig = rig_with_model_muscle();
  const std::string text = format_rig(rig);
  CHECK(text.find("</strand>\n<model>\ntendon=flexor_tendon\n") != std::string::npos);
  CHECK(text.find("</model>\n</muscle>") != std::string::npos);
  const Rig again = parse_rig("model.rig", text);
  CHECK(format_rig(again) == text);
  REQUIRE(again.muscles.size() == 2);
  CHECK_FALSE(again.muscles[1].model);
  REQUIRE(again.muscles[0].model);
  const ModelMuscle& a = *again.muscles[0].model;
  const ModelMuscle& b = *rig.muscles[0].model;
  CHECK(again.muscles[0].max_force == rig.muscles[0].max_force);
  CHECK(a.tendon == b.tendon);
  CHECK(a.tendon_stiffness == b.tendon_stiffness);
  CHECK(a.tendon_damping == b.tendon_damping);
  CHECK(a.spring_length == b.spring_length);
  CHECK(a.time_constants == b.time_constants);
  CHECK(a.range == b.range);
  CHECK(a.scale == b.scale);
  CHECK(a.lmin == b.lmin);
  CHECK(a.lmax == b.lmax);
  CHECK(a.vmax == b.vmax);
  CHECK(a.fpmax == b.fpmax);
  CHECK(a.fvmax == b.fvmax);
  CHECK(a.length_range == b.length_range);
  REQUIRE(a.path.size() == b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    REQUIRE(a.path[i].site.has_value() == b.path[i].site.has_value());
    REQUIRE(a.path[i].wrap.has_value() == b.path[i].wrap.has_value());
    if (b.path[i].site) {
      CHECK(a.path[i].site->name == b.path[i].site->name);
      CHECK(a.path[i].site->body == b.path[i].site->body);
      CHECK(a.path[i].site->p_B == b.path[i].site->p_B);
    } else {
      const ModelTendonWrap& wa = *a.path[i].wrap;
      const ModelTendonWrap& wb = *b.path[i].wrap;
      CHECK(wa.name == wb.name);
      CHECK(wa.body == wb.body);
      CHECK(wa.shape == wb.shape);
      CHECK(wa.radius == wb.radius);
      CHECK(wa.half_length == wb.half_length);
      CHECK(wa.X_BG.matrix() == wb.X_BG.matrix());
      REQUIRE(wa.side.has_value() == wb.side.has_value());
      if (wb.side) {
        CHECK(wa.side->name == wb.side->name);
        CHECK(wa.side->body == wb.side->body);
        CHECK(wa.side->p_B == wb.side->p_B);
      }
    }
  }
  CHECK(a.path[1].wrap->side);
  CHECK_FALSE(a.path[3].wrap->side);
  CHECK(a.path[3].wrap->shape == ModelTendonWrap::Shape::Sphere);
  // Without the model, the text is the box finger's as before.
  CHECK(format_rig(test::box_finger()) ==
        text.substr(0, text.find("<model>")) + text.substr(text.find("</model>\n") + 9));
}

TEST_CASE("a bad <model> is an error at its line") {
  const std::string text = format_rig(rig_with_model_muscle());
  CHECK(rig_error(replaced(text, "sidebody=Base", "sidebody=Nail")) ==
        "t.rig:" + std::to_string(line_of(text, "sidebody=Base")) + ": unknown body 'Nail'");
  // The origin site taken out: the path starts with the cylinder.
  const std::string origin = text.substr(text.find("<site>\nname=flexor_origin"));
  const std::string wrap_first = replaced(text, origin.substr(0, origin.find("</site>\n") + 8), "");
  CHECK(rig_error(wrap_first) ==
        "t.rig:" + std::to_string(line_of(wrap_first, "<wrap>\nname=mcp_wrap")) +
            ": a <model>'s path must start with a <site>, not a <wrap> (MuJoCo's spatial tendon "
            "starts and ends at a site)");
  CHECK(rig_error(replaced(text, "radius=0.0055", "radius=0")) ==
        "t.rig:" + std::to_string(line_of(text, "radius=0.0055")) + ": radius must be positive");
  // And a few more of the rules.
  const std::string via = text.substr(text.find("<site>\nname=flexor_via"));
  const std::string two_wraps = replaced(text, via.substr(0, via.find("</site>\n") + 8), "");
  CHECK(rig_error(two_wraps) ==
        "t.rig:" + std::to_string(line_of(two_wraps, "<wrap>\nname=pip_condyle")) +
            ": a <wrap> must lie between two <site>s, not after a <wrap>");
  const std::string insertion = text.substr(text.find("<site>\nname=flexor_insertion"));
  const std::string wrap_last =
      replaced(text, insertion.substr(0, insertion.find("</site>\n") + 8), "");
  CHECK(rig_error(wrap_last).find(": a <model>'s path must end with a <site>") !=
        std::string::npos);
  CHECK(rig_error(replaced(text, "halflength=0.01", "halflength=0"))
            .find("halflength: a cylinder's must be positive") != std::string::npos);
  CHECK(rig_error(replaced(text, "shape=sphere", "shape=box"))
            .find("shape: 'box' is not sphere or cylinder") != std::string::npos);
  CHECK(rig_error(replaced(text, "timeconst=0.01 0.04", "timeconst=0 0.04"))
            .find("timeconst: both time constants must be positive") != std::string::npos);
  CHECK(rig_error(replaced(text, "range=0.75 1.05", "range=1.05 0.75"))
            .find("range: the first must be below the second") != std::string::npos);
  CHECK(rig_error(replaced(text, "vmax=1.5", "vmax=-1.5")).find("vmax must not be negative") !=
        std::string::npos);
}
