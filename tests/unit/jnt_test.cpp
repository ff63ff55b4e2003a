#include <catch2/catch.hpp>

#include "formats/jnt.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string jnt_error(const std::string& text) {
  return error_text([&] { parse_jnt("t.jnt", text); });
}

const char* kJoint =
    "<jnt>\nname=J\ntype=revjnt\nactor1=A\nactor2=B\n<matrix>\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 2 3 "
    "1\n</matrix>\n</jnt>\n";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kJoint;
  text.replace(text.find(from), from.size(), to);
  return text;
}

bool same(const JointRecord& a, const JointRecord& b) {
  return a.name == b.name && a.type == b.type && a.actor1 == b.actor1 && a.actor2 == b.actor2 &&
         a.matrix == b.matrix;
}

}  // namespace

TEST_CASE("the appendix C joint file parses, its actors as written") {
  std::vector<JointRecord> joints = sinew::test::forefinger_joints();
  REQUIRE(joints.size() == 4);
  CHECK(joints[0].name == "DIPJnt");
  CHECK(joints[0].type == JointType::Revolute);
  CHECK(joints[0].actor1 == "DistalPhalange");  // child first here ...
  CHECK(joints[1].name == "MCPJnt");
  CHECK(joints[1].type == JointType::Spherical);
  CHECK(joints[1].actor1 == "MetacarpalPhalange");  // ... parent first there
  CHECK(joints[3].type == JointType::Fixed);
  CHECK(joints[2].matrix[9] == 1.734723476e-17);
  CHECK(joints[0].matrix[12] == -11.40712835);
  CHECK(joints[0].source.line == 1);
  CHECK(joints[1].source.line == 14);
  CHECK(joints[1].actor2_source.line == 18);
}

TEST_CASE("a joint file written and read again gives the same joints") {
  std::vector<JointRecord> joints = sinew::test::forefinger_joints();
  joints[2].type = JointType::SixDof;
  std::vector<JointRecord> again = parse_jnt("again.jnt", format_jnt(joints));
  REQUIRE(again.size() == joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) CHECK(same(joints[i], again[i]));
  CHECK(format_jnt(again) == format_jnt(joints));
}

TEST_CASE("joint fields may come in any order; type names ignore case") {
  std::vector<JointRecord> joints =
      parse_jnt("t.jnt", with("type=revjnt\nactor1=A\n", "actor1=A\nTYPE=D6JNT\n"));
  REQUIRE(joints.size() == 1);
  CHECK(joints[0].type == JointType::SixDof);
  CHECK(joints[0].actor1 == "A");
  CHECK(joints[0].matrix[14] == 3);
}

TEST_CASE("malformed joint files are errors at their line") {
  CHECK(jnt_error("") == "t.jnt:1: empty file");
  CHECK(jnt_error("\n\n") == "t.jnt:1: empty file");
  CHECK(jnt_error(with("revjnt", "hingejnt")) ==
        "t.jnt:3: unknown joint type 'hingejnt' (known: revjnt, sphjnt, fixjnt, d6jnt)");
  CHECK(jnt_error(with("1 2 3 1", "1 2 nan 1")) ==
        "t.jnt:10: number: 'nan' is not a finite number");
  CHECK(jnt_error(with("1 2 3 1", "1 2 inf 1")) ==
        "t.jnt:10: number: 'inf' is not a finite number");
  CHECK(jnt_error(with("1 2 3 1", "1 2 three 1")) ==
        "t.jnt:10: number: 'three' is not a finite number");
  CHECK(jnt_error(with("1 2 3 1", "1 2 3")) == "t.jnt:10: expected 4 numbers, found 3 values");
  CHECK(jnt_error(with("</jnt>\n", "")) ==
        "t.jnt:11: unexpected end of file: expected </jnt> (for the <jnt> of line 1)");
  CHECK(jnt_error(with("</jnt>\n", "<jnt>\n")) ==
        "t.jnt:12: expected name=, type=, actor1=, actor2=, <matrix>, or </jnt> (for the <jnt> of "
        "line 1), found <jnt>");
  CHECK(jnt_error(with("</matrix>\n", "")) == "t.jnt:11: expected </matrix>, found </jnt>");
  CHECK(jnt_error(with("0 0 1 0\n1 2 3 1\n", "0 0 1 0\n")) ==
        "t.jnt:10: expected 4 numbers, found </matrix>");
  CHECK(jnt_error(with("type=revjnt\n", "")) == "t.jnt:1: <jnt> without type=");
  CHECK(jnt_error(with("actor2=B\n", "actor2=\n")) == "t.jnt:5: actor2= is empty");
  CHECK(jnt_error(with("actor2=B\n", "actor2=A\n")) == "t.jnt:5: joint 'J' joins 'A' to itself");
  CHECK(jnt_error(with("name=J\n", "name=J\nname=K\n")) == "t.jnt:3: a second name= in this <jnt>");
  CHECK(jnt_error(with("<matrix>\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 2 3 1\n</matrix>\n", "")) ==
        "t.jnt:1: <jnt> without a <matrix>");
  CHECK(jnt_error(std::string(kJoint) + kJoint) == "t.jnt:13: a second joint named 'J'");
  CHECK(jnt_error("name=J\n") == "t.jnt:1: expected <jnt>, found name=J");
}
