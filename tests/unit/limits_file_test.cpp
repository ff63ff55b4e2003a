#include <catch2/catch.hpp>

#include "formats/limits_file.h"
#include "formats/option_text.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string limits_error(const std::string& text) {
  return error_text([&] { parse_limits("t.limits", text); });
}

}  // namespace

TEST_CASE("a limits file holds ranges, free axes, stiffness and damping per joint") {
  std::vector<JointSetting> settings =
      parse_limits("t.limits",
                   "<limits>\nMCPJnt.flexion=-10:95.5\nMCP.Jnt.twist=free\nPIPJnt.stiffness=0."
                   "05\nPIPJnt.damping=0.003\n</limits>\n");
  REQUIRE(settings.size() == 4);
  CHECK(settings[0].kind == JointSetting::Kind::Range);
  CHECK(settings[0].joint == "MCPJnt");
  CHECK(settings[0].axis == "flexion");
  CHECK(settings[0].lower == -10);
  CHECK(settings[0].upper == 95.5);
  CHECK(settings[0].source.line == 2);
  CHECK(settings[1].kind == JointSetting::Kind::Free);
  CHECK(settings[1].joint == "MCP.Jnt");  // the axis follows the last '.'
  CHECK(settings[2].kind == JointSetting::Kind::Stiffness);
  CHECK(settings[2].value == 0.05);
  CHECK(settings[3].kind == JointSetting::Kind::Damping);
  CHECK(settings[3].source.line == 5);
  std::string text = format_limits(settings);
  CHECK(format_limits(parse_limits("again.limits", text)) == text);
}

TEST_CASE("malformed limits files are errors at their line") {
  CHECK(limits_error("") == "t.limits:1: empty file");
  CHECK(limits_error("<limits>\nMCPJnt.flexion=0:90\n") ==
        "t.limits:2: expected JOINT.AXIS=LO:HI, JOINT.stiffness=K, JOINT.damping=C or </limits>, "
        "found end of file");
  CHECK(limits_error("<limits>\nMCPJnt.flexion=0:nan\n</limits>\n") ==
        "t.limits:2: MCPJnt.flexion: 'nan' is not a finite number");
  CHECK(limits_error("<limits>\nMCPJnt.flexion=90:0\n</limits>\n") ==
        "t.limits:2: MCPJnt.flexion: the lower limit 90 is above the upper 0");
  CHECK(limits_error("<limits>\nMCPJnt.flexion=90\n</limits>\n") ==
        "t.limits:2: MCPJnt.flexion: '90' is not LO:HI or free");
  CHECK(limits_error("<limits>\nMCPJnt=0:90\n</limits>\n") ==
        "t.limits:2: 'MCPJnt' is not of the form JOINT.AXIS, JOINT.stiffness or JOINT.damping");
  CHECK(limits_error("<limits>\nMCPJnt.stiffness=-1\n</limits>\n") ==
        "t.limits:2: MCPJnt.stiffness: must not be negative");
  CHECK(limits_error("<limits>\n0 90\n</limits>\n") ==
        "t.limits:2: expected JOINT.AXIS=LO:HI, JOINT.stiffness=K, JOINT.damping=C or </limits>, "
        "found '0 90'");
}

TEST_CASE("option texts: NAME=NUMBER, JOINT=VALUE and JOINT.AXIS=LO:HI") {
  NamedNumber force = parse_named_number("muscleGrp_ABD=2.5", {"--force", 0});
  CHECK(force.name == "muscleGrp_ABD");
  CHECK(force.value == 2.5);
  JointSetting spring =
      parse_joint_spring(JointSetting::Kind::Damping, "DIPJnt=0.01", {"--joint-damping", 0});
  CHECK(spring.kind == JointSetting::Kind::Damping);
  CHECK(spring.joint == "DIPJnt");
  CHECK(spring.value == 0.01);
  JointSetting limit = parse_joint_limit("MCPJnt.abduction=-20:20", {"--limit", 0});
  CHECK(limit.axis == "abduction");
  CHECK(limit.lower == -20);
  CHECK(format_joint_setting(limit) == "MCPJnt.abduction=-20:20");
  CHECK(error_text([] {
          parse_named_number("muscleGrp_ABD", {"--force", 0});
        }) == "--force: 'muscleGrp_ABD' is not of the form NAME=NUMBER");
  CHECK(error_text([] {
          parse_named_number("G=ten", {"--force", 0});
        }) == "--force: G: 'ten' is not a finite number");
  CHECK(error_text([] {
          parse_joint_spring(JointSetting::Kind::Stiffness, "J=-1", {"--joint-stiffness", 0});
        }) == "--joint-stiffness: J: must not be negative");
  CHECK(error_text([] {
          parse_joint_limit("MCPJnt.damping=1", {"--limit", 0});
        }) ==
        "--limit: 'MCPJnt.damping=1' is not a limit: use --joint-stiffness or --joint-damping");
}
