#include <catch2/catch.hpp>

#include "formats/hull_mesh.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

// The unit tetrahedron, wound outward.
ConvexHull tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

}  // namespace

TEST_CASE("a hull as OBJ, OFF, PLY and STL, after CGAL's half-edge checks") {
  CHECK(format_hull_mesh(tetrahedron(), MeshFileFormat::Off, "t").find("OFF\n4 4 0") !=
        std::string::npos);
  CHECK(format_hull_mesh(tetrahedron(), MeshFileFormat::Obj, "t").find("f  1 3 2") !=
        std::string::npos);
  CHECK(format_hull_mesh(tetrahedron(), MeshFileFormat::Ply, "t").find("element face 4") !=
        std::string::npos);
  CHECK(format_hull_mesh(tetrahedron(), MeshFileFormat::Stl, "t").find("facet normal") !=
        std::string::npos);
  CHECK(mesh_file_format("PLY") == MeshFileFormat::Ply);
  CHECK(!mesh_file_format("fbx"));
  ConvexHull inward = tetrahedron();
  for (std::array<int, 3>& t : inward.triangles) std::swap(t[1], t[2]);
  CHECK(error_text([&] { format_hull_mesh(inward, MeshFileFormat::Obj, "t"); }) ==
        "hull 't': its triangles are not wound outward");
  ConvexHull open = tetrahedron();
  open.triangles.pop_back();
  CHECK(error_text([&] { format_hull_mesh(open, MeshFileFormat::Obj, "t"); }) ==
        "hull 't': not a closed triangle mesh");
  ConvexHull pinched = tetrahedron();
  pinched.triangles.push_back({0, 2, 1});
  CHECK(error_text([&] { format_hull_mesh(pinched, MeshFileFormat::Obj, "t"); }) ==
        "hull 't': its triangles do not make a 2-manifold mesh");
}
