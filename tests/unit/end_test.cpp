#include <catch2/catch.hpp>

#include "formats/end.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

const std::string kEnd =
    "<endeffectorpoint>\nlinkID=WristJnt\nname=tip\nendlink=DistalPhalange\n<matrix>\n1 0 0 0\n0 1 "
    "0 0\n0 0 1 0\n"
    "-12.5 6.5 1 1\n</matrix>\n</endeffectorpoint>\n";

std::string end_error(const std::string& text) {
  return error_text([&] { parse_end("t.end", text); });
}

std::string with(const std::string& from, const std::string& to) {
  std::string text = kEnd;
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("the appendix C end-effector file parses") {
  EndEffectorRecord end = sinew::test::forefinger_end();
  CHECK(end.name == "endEffectorPointLocator");
  CHECK(end.link_joint == "WristJnt");
  CHECK(end.end_body == "DistalPhalange");
  CHECK(end.matrix[12] == -12.88794707);
  CHECK(end.matrix[14] == 1.065800936);
  CHECK(end.link_source.line == 2);
  CHECK(end.end_source.line == 4);
}

TEST_CASE("an end-effector file written and read again gives the same point") {
  EndEffectorRecord end = sinew::test::forefinger_end();
  EndEffectorRecord again = parse_end("again.end", format_end(end));
  CHECK(again.name == end.name);
  CHECK(again.link_joint == end.link_joint);
  CHECK(again.end_body == end.end_body);
  CHECK(again.matrix == end.matrix);
  CHECK(format_end(again) == format_end(end));
}

TEST_CASE("malformed end-effector files are errors at their line") {
  CHECK(end_error("") == "t.end:1: empty file");
  CHECK(end_error(with("</endeffectorpoint>\n", "")) ==
        "t.end:10: unexpected end of file: expected </endeffectorpoint> (for the "
        "<endeffectorpoint> of line 1)");
  CHECK(end_error(with("-12.5 6.5 1 1", "-12.5 6.5 nan 1")) ==
        "t.end:9: number: 'nan' is not a finite number");
  CHECK(end_error(with("endlink=DistalPhalange\n", "")) ==
        "t.end:1: <endeffectorpoint> without endlink=");
  CHECK(end_error(with("name=tip", "name=tip\nlinkid=PIPJnt")) ==
        "t.end:4: a second linkid= in this <endeffectorpoint>");
  CHECK(end_error(kEnd + kEnd) ==
        "t.end:12: text after </endeffectorpoint>: a rig has one end effector");
}
