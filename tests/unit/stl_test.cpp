#include <catch2/catch.hpp>

#include "formats/stl.h"
#include "tests/unit/error_text.h"
#include "tests/unit/mesh_fixtures.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string stl_error(const std::string& bytes) {
  return error_text([&] { parse_stl_points("t.stl", bytes); });
}

const std::string kFacet =
    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";

}  // namespace

TEST_CASE("STL: the box fixtures' corners, ASCII and binary") {
  for (const char* name : {"box_ascii.stl", "box_binary.stl"}) {
    INFO(name);
    std::vector<Eigen::Vector3d> points = parse_stl_points(name, test::fixture(name));
    CHECK(points.size() == 36);
    CHECK(test::distinct(points) == test::box_corners());
  }
}

TEST_CASE("STL: keywords in any case, several solids") {
  std::string text = "SOLID a\n" + kFacet + "ENDSOLID a\nsolid b\n" + kFacet + "endsolid\n";
  CHECK(parse_stl_points("t.stl", text).size() == 6);
}

TEST_CASE("STL: malformed ASCII input is an error at its line") {
  CHECK(stl_error("") == "t.stl:1: unexpected end of file, expected 'solid'");
  CHECK(stl_error("solid a\nendsolid a\n") == "t.stl:2: no triangles");
  CHECK(stl_error("solid a\n" + kFacet) ==
        "t.stl:8: unexpected end of file, expected 'facet' or 'endsolid'");
  CHECK(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n") ==
        "t.stl:5: unexpected end of file, expected 'vertex'");
  CHECK(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 q 0\n") ==
        "t.stl:5: vertex: 'q' is not a finite number");
  CHECK(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 inf\n") ==
        "t.stl:5: vertex: 'inf' is not a finite number");
  CHECK(stl_error("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n") ==
        "t.stl:4: expected 'vertex x y z'");
  CHECK(stl_error("solid a\nfacet normal 0 0 1\nloop\n") ==
        "t.stl:3: expected 'outer loop', found 'loop'");
  CHECK(stl_error("hello\n") == "t.stl:1: expected 'solid', found 'hello'");
}

TEST_CASE("STL: a binary file whose size disagrees with its triangle count is an error") {
  std::string binary = test::fixture("box_binary.stl");
  CHECK(stl_error(binary.substr(0, binary.size() - 7)) ==
        "t.stl: a binary STL whose header declares 12 triangles has 684 bytes, the file 677 "
        "(truncated?)");
  std::string none(84, '\0');
  CHECK(stl_error(none) == "t.stl: no triangles");
  std::string bad = binary;
  float inf = INFINITY;
  bad.replace(84 + 12, 4, reinterpret_cast<const char*>(&inf), 4);
  CHECK(stl_error(bad) == "t.stl: triangle 1 of 12: a corner is not finite");
}
