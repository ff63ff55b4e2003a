#include <catch2/catch.hpp>

#include "formats/obj.h"
#include "tests/unit/error_text.h"
#include "tests/unit/mesh_fixtures.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string obj_error(const std::string& text) {
  return error_text([&] { parse_obj_points("t.obj", text); });
}

}  // namespace

TEST_CASE("OBJ: the box fixture's vertices, whatever the face syntax") {
  std::vector<Eigen::Vector3d> points = parse_obj_points("box.obj", test::fixture("box.obj"));
  CHECK(points.size() == 8);
  CHECK(test::distinct(points) == test::box_corners());
  CHECK(points[0] == Eigen::Vector3d(1, -1, 0));
}

TEST_CASE("OBJ: w and vertex colours are allowed and not taken for coordinates") {
  std::vector<Eigen::Vector3d> points =
      parse_obj_points("t.obj", "v 1 2 3 1.0\nv 4 5 6 0.1 0.2 0.3\r\nv 7 8 9\n");
  REQUIRE(points.size() == 3);
  CHECK(points[0] == Eigen::Vector3d(1, 2, 3));
  CHECK(points[1] == Eigen::Vector3d(4, 5, 6));
}

TEST_CASE("OBJ: malformed input is an error at its line") {
  CHECK(obj_error("") == "t.obj:1: no vertices (an OBJ mesh has 'v x y z' lines)");
  CHECK(obj_error("# nothing\nvn 0 0 1\n") ==
        "t.obj:2: no vertices (an OBJ mesh has 'v x y z' lines)");
  CHECK(obj_error("v 0 0 0\nv 1 0") ==
        "t.obj:2: a vertex needs x y z (and optionally w, or r g b), found 2 values");
  CHECK(obj_error("v 0 0 0\nv 1 abc 0\n") == "t.obj:2: vertex: 'abc' is not a finite number");
  CHECK(obj_error("v nan 0 0\n") == "t.obj:1: vertex: 'nan' is not a finite number");
  CHECK(obj_error("v 0 inf 0\n") == "t.obj:1: vertex: 'inf' is not a finite number");
  CHECK(obj_error("v 0 0 0\nf 1 2 x\n") == "t.obj:2: vertex index: 'x' is not an integer");
  CHECK(obj_error("v 0 0 0\nf 1 0 1\n") == "t.obj:2: vertex index 0 (OBJ counts from 1)");
  CHECK(obj_error("v 0 0 0\nv 1 0 0\nf 1 2 3\n") ==
        "t.obj:3: vertex index 3 names no vertex (the file has 2)");
  CHECK(obj_error("v 0 0 0\nf -2 -1 -1\nv 1 0 0\n") ==
        "t.obj:2: vertex index -2 names no vertex (the file has 2)");
  CHECK(obj_error("v 0 0 0\nf\n") == "t.obj:2: 'f' without vertices");
}
