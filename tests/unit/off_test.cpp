#include <catch2/catch.hpp>

#include "formats/off.h"
#include "tests/unit/error_text.h"
#include "tests/unit/mesh_fixtures.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string off_error(const std::string& text) {
  return error_text([&] { parse_off_points("t.off", text); });
}

const std::string kTetra = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";

}  // namespace

TEST_CASE("OFF: the box fixture's vertices, colours ignored") {
  std::vector<Eigen::Vector3d> points = parse_off_points("box.off", test::fixture("box.off"));
  CHECK(points.size() == 8);
  CHECK(test::distinct(points) == test::box_corners());
}

TEST_CASE("OFF: counts on the header line, comments, no faces") {
  std::vector<Eigen::Vector3d> points =
      parse_off_points("t.off", "OFF 4 0 0 # counts here\n" + kTetra);
  REQUIRE(points.size() == 4);
  CHECK(points[3] == Eigen::Vector3d(0, 0, 1));
}

TEST_CASE("OFF: malformed input is an error at its line") {
  CHECK(off_error("") == "t.off:1: empty file");
  CHECK(off_error("PLY\n") == "t.off:1: expected the OFF header, found 'PLY'");
  CHECK(off_error("4OFF\n") ==
        "t.off:1: '4OFF': only 3-D OFF (optionally ST, C, N) is supported, not 4OFF or nOFF");
  CHECK(off_error("OFF BINARY\n") == "t.off:1: binary OFF is not supported");
  CHECK(off_error("OFF\n4\n") == "t.off:2: expected the counts 'vertices faces [edges]'");
  CHECK(off_error("OFF\n4 x 0\n") == "t.off:2: face count: 'x' is not an integer");
  CHECK(off_error("OFF\n-4 0 0\n") == "t.off:2: vertex count: negative count");
  CHECK(off_error("OFF\n4 1 0\n0 0 0\n1 0 0\n") ==
        "t.off:4: truncated: the header declares 4 vertices and 1 faces, the file ends after 2 "
        "vertices");
  CHECK(off_error("OFF\n4 1 0\n" + kTetra) ==
        "t.off:6: truncated: the header declares 4 vertices and 1 faces, the file ends after 0 "
        "faces");
  CHECK(off_error("OFF\n3 0 0\n" + kTetra) ==
        "t.off:6: more lines than the header declares 3 vertices and 0 faces");
  CHECK(off_error("OFF\n4 0 0\n0 0 0\n1 abc 0\n") ==
        "t.off:4: vertex: 'abc' is not a finite number");
  CHECK(off_error("OFF\n4 0 0\n0 0 nan\n") == "t.off:3: vertex: 'nan' is not a finite number");
  CHECK(off_error("OFF\n4 0 0\n0 0\n") == "t.off:3: a vertex needs x y z, found 2 values");
  CHECK(off_error("OFF\n4 1 0\n" + kTetra + "3 0 1 4\n") ==
        "t.off:7: vertex index 4 names no vertex (the file has 4)");
  CHECK(off_error("OFF\n4 1 0\n" + kTetra + "3 0 1\n") ==
        "t.off:7: the face has 3 corners, the line names 2");
}
