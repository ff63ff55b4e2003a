#include <catch2/catch.hpp>

#include "formats/ply.h"
#include "tests/unit/error_text.h"
#include "tests/unit/mesh_fixtures.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::string ply_error(const std::string& bytes) {
  return error_text([&] { parse_ply_points("t.ply", bytes); });
}

std::string header(const std::string& format, int vertices, bool faces) {
  std::string text =
      "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(vertices) + "\n";
  text += "property float x\nproperty float y\nproperty float z\n";
  if (faces) text += "element face 1\nproperty list uchar int vertex_indices\n";
  return text + "end_header\n";
}

}  // namespace

TEST_CASE("PLY: the box fixtures' vertices in ASCII and both binary byte orders") {
  for (const char* name : {"box_ascii.ply", "box_le.ply", "box_be.ply"}) {
    INFO(name);
    std::vector<Eigen::Vector3d> points = parse_ply_points(name, test::fixture(name));
    CHECK(points.size() == 8);
    CHECK(test::distinct(points) == test::box_corners());
  }
}

TEST_CASE("PLY: malformed ASCII input is an error at its line") {
  CHECK(ply_error("") == "t.ply:1: not a PLY file (it must start with a line 'ply')");
  CHECK(ply_error("plyx\n") == "t.ply:1: not a PLY file (it must start with a line 'ply')");
  CHECK(ply_error("ply\nformat ascii 1.0\nelement vertex 1\n") ==
        "t.ply:3: truncated: the PLY header has no end_header line");
  CHECK(ply_error("ply\nformat ascii 2.0\nend_header\n") ==
        "t.ply:2: expected 'format <encoding> 1.0'");
  CHECK(ply_error("ply\nformat ascii 1.0\nelement face 0\nend_header\n") ==
        "t.ply:1: the PLY header declares no vertex element");
  CHECK(ply_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float "
                  "y\nend_header\n0 0\n") ==
        "t.ply:3: the vertex element has no scalar property z");
  CHECK(ply_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n") ==
        "t.ply:4: unknown property type 'quad'");
  CHECK(ply_error(header("ascii", 3, false) + "0 0 0\n1 0 0\n") ==
        "t.ply:9: truncated: the file ends before element 'vertex' 3 of 3");
  CHECK(ply_error(header("ascii", 1, false) + "0 0 0\n1 0 0\n") ==
        "t.ply:9: more lines than the header declares");
  CHECK(ply_error(header("ascii", 1, false) + "0 x 0\n") ==
        "t.ply:8: y: 'x' is not a finite number");
  CHECK(ply_error(header("ascii", 1, false) + "0 0 nan\n") ==
        "t.ply:8: z: 'nan' is not a finite number");
  CHECK(ply_error(header("ascii", 1, false) + "0 0\n") ==
        "t.ply:8: element 'vertex' 1 of 1: too few values");
  CHECK(ply_error(header("ascii", 1, false) + "0 0 0 0\n") ==
        "t.ply:8: element 'vertex' 1 of 1: too many values");
  CHECK(ply_error(header("ascii", 1, true) + "0 0 0\n3 0 0\n") ==
        "t.ply:11: element 'face' 1 of 1: too few values");
  // A face names vertices the file has (found by bench-mesh_readers_cgal: read before).
  CHECK(ply_error(header("ascii", 1, true) + "0 0 0\n3 0 0 99\n") ==
        "t.ply:11: element 'face' 1 of 1: vertex index 99 is not one of the file's 1 vertices");
  CHECK(ply_error(header("ascii", 1, true) + "0 0 0\n3 0 0 -1\n") ==
        "t.ply:11: element 'face' 1 of 1: vertex index -1 is not one of the file's 1 vertices");
}

TEST_CASE("PLY: malformed binary input is an error at its byte") {
  std::string vertex(12, '\0');
  CHECK(ply_error(header("binary_little_endian", 2, false) + vertex + "\1\2\3") ==
        "t.ply: truncated: the file ends at byte 130, inside element 'vertex' 2 of 2");
  CHECK(ply_error(header("binary_little_endian", 1, false) + vertex + "\1") ==
        "t.ply: 1 bytes after the last element the header declares");
  float nan = std::nanf("");
  std::string bad(reinterpret_cast<const char*>(&nan), 4);
  CHECK(ply_error(header("binary_little_endian", 1, false) + std::string(8, '\0') + bad) ==
        "t.ply: element 'vertex' 1 of 1: z is not a finite number");
  CHECK(ply_error(header("binary_little_endian", 1, true) + vertex + "\3" + std::string(8, '\0')) ==
        "t.ply: truncated: the file ends at byte 190, inside element 'face' 1 of 1");
  const std::string two("\2\0\0\0", 4);  // int 2, little-endian
  CHECK(ply_error(header("binary_little_endian", 1, true) + vertex + "\3" + std::string(8, '\0') +
                  two) ==
        "t.ply: element 'face' 1 of 1: vertex index 2 is not one of the file's 1 vertices");
}
