#include <catch2/catch.hpp>

#include "formats/bdy.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string bdy_error(const std::string& text) {
  return error_text([&] { parse_bdy("t.bdy", text); });
}

const std::string kHead = "<OBJECT>\nNAME=A\nNUMVERTS=4\n";
const std::string kPoints = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

}  // namespace

TEST_CASE(".bdy: the sample forefinger has the thesis's five bones") {
  std::vector<BdyObject> objects =
      read_bdy_file(SINEW_SOURCE_DIR "/samples/forefinger/forefinger.bdy");
  REQUIRE(objects.size() == 5);
  CHECK(objects[0].name == "WristBox");
  CHECK(objects[4].name == "DistalPhalange");
  for (const BdyObject& object : objects) CHECK(object.vertices.size() == 8);
  CHECK(objects[0].vertices[0] == Eigen::Vector3d(5.751612273, 10.05044714, 1.855332545));
  CHECK(objects[1].source.line == 13);
}

TEST_CASE(".bdy: write, read, same data") {
  std::vector<BdyObject> objects(2);
  objects[0].name = "First";
  objects[0].vertices = {{0.1, -2.5e-17, 3}, {1.0 / 3, 2.0 / 3, -12.88794707}};
  objects[1].name = "Second bone";
  objects[1].vertices = {{1e300, -5e-324, 0}};
  std::string text = format_bdy(objects);
  std::vector<BdyObject> back = parse_bdy("round.bdy", text);
  REQUIRE(back.size() == 2);
  for (int i = 0; i < 2; ++i) {
    CHECK(back[i].name == objects[i].name);
    CHECK(back[i].vertices == objects[i].vertices);
  }
  CHECK(back[1].source.line == 7);
  CHECK(format_bdy(back) == text);
}

TEST_CASE(".bdy: malformed input is an error at its line") {
  CHECK(bdy_error("") == "t.bdy:1: empty file");
  CHECK(bdy_error("\n \n") == "t.bdy:2: empty file");
  CHECK(bdy_error(kHead + "0 0 0\n1 0 0\n") ==
        "t.bdy:5: unexpected end of file: 'A' has 2 of NUMVERTS=4 vertices and no </OBJECT>");
  CHECK(bdy_error(kHead + "0 0 0\n1 0 0\n0 1") == "t.bdy:6: expected 3 numbers, found 2 values");
  CHECK(bdy_error(kHead + kPoints) ==
        "t.bdy:7: unexpected end of file: 'A' has 4 of NUMVERTS=4 vertices and no </OBJECT>");
  CHECK(bdy_error(kHead + kPoints + "<OBJECT>\n") ==
        "t.bdy:8: expected a vertex or </OBJECT> of 'A', found <OBJECT>");
  CHECK(bdy_error(kHead + kPoints + "</OBJ>\n") ==
        "t.bdy:8: expected a vertex or </OBJECT> of 'A', found </OBJ>");
  CHECK(bdy_error("</OBJECT>\n") == "t.bdy:1: expected <OBJECT>, found </OBJECT>");
  CHECK(bdy_error("NAME=A\n") == "t.bdy:1: expected <OBJECT>, found NAME=A");
  CHECK(bdy_error(kHead + kPoints + "</OBJECT>\nNAME=B\n") ==
        "t.bdy:9: expected <OBJECT>, found NAME=B");
  CHECK(bdy_error("<OBJECT>\nNUMVERTS=4\n" + kPoints + "</OBJECT>\n") ==
        "t.bdy:2: expected NAME=..., found NUMVERTS=4");
  CHECK(bdy_error("<OBJECT>\nNAME=\nNUMVERTS=0\n</OBJECT>\n") == "t.bdy:1: object without a NAME");
  CHECK(bdy_error("<OBJECT>\nNAME=A\n" + kPoints) ==
        "t.bdy:3: expected NUMVERTS=..., found '0 0 0'");
  CHECK(bdy_error("<OBJECT>\nNAME=A\nNUMVERTS=5\n" + kPoints + "</OBJECT>\n") ==
        "t.bdy:8: 'A' has 4 vertices but NUMVERTS=5");
  CHECK(bdy_error("<OBJECT>\nNAME=A\nNUMVERTS=3\n" + kPoints + "</OBJECT>\n") ==
        "t.bdy:7: 'A' has more vertices than NUMVERTS=3");
  CHECK(bdy_error("<OBJECT>\nNAME=A\nNUMVERTS=-1\n</OBJECT>\n") ==
        "t.bdy:3: NUMVERTS: negative count");
  CHECK(bdy_error("<OBJECT>\nNAME=A\nNUMVERTS=4.5\n") ==
        "t.bdy:3: NUMVERTS: '4.5' is not an integer");
  CHECK(bdy_error(kHead + "0 0 0\n1 x 0\n") == "t.bdy:5: number: 'x' is not a finite number");
  CHECK(bdy_error(kHead + "0 0 0\n1 nan 0\n") == "t.bdy:5: number: 'nan' is not a finite number");
  CHECK(bdy_error(kHead + "0 0 -inf\n") == "t.bdy:4: number: '-inf' is not a finite number");
  CHECK(bdy_error(kHead + "0 0 1e400\n") == "t.bdy:4: number: '1e400' is not a finite number");
  CHECK(bdy_error(kHead + "0 0 0 0\n") == "t.bdy:4: expected 3 numbers, found 4 values");
  CHECK(bdy_error(kHead + kPoints + "</OBJECT>\n" + kHead + kPoints + "</OBJECT>\n") ==
        "t.bdy:9: a second object named 'A'");
}

TEST_CASE(".bdy: tags and keys in any case, CRLF line ends, blank lines") {
  std::vector<BdyObject> objects =
      parse_bdy("t.bdy", "<object>\r\nname=A\r\n\r\nnumverts=1\r\n1 2 3\r\n</Object>\r\n");
  REQUIRE(objects.size() == 1);
  CHECK(objects[0].vertices[0] == Eigen::Vector3d(1, 2, 3));
}
