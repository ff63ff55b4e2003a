#include <catch2/catch.hpp>

#include "formats/hulls_file.h"
#include "lib/geometry/mass_properties.h"
#include "tests/unit/error_text.h"
#include "tests/unit/test_shapes.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

std::vector<BoneHull> two_bones() {
  HullOptions options;
  BoneMesh box{"Box", test::cuboid_corners(0.02, 0.01, 0.045), {}};
  BoneMesh ball{"Ball bone", test::icosphere(0.007, 1), {}};
  for (Eigen::Vector3d& p : ball.points) p += Eigen::Vector3d(0.1, -0.2, 1.0 / 3);
  return make_bone_hulls({box, ball}, options);
}

std::string hulls_error(const std::string& text) {
  return error_text([&] { parse_hulls("t.hulls", text); });
}

// The hulls file of one 1 m cube, `unit` and the lines from <inertia> on as given.
std::string cube_file(const std::string& head, const std::string& tail) {
  std::string text = "<hulls>\nunit=m\n<hull>\nname=Cube\n" + head;
  text += "centerofmass=0.5 0.5 0.5\n<inertia>\n1 0 0\n0 1 0\n0 0 1\n</inertia>\n";
  text += "<vertices=4>\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n</vertices>\n";
  return text + tail;
}

const std::string kMass = "density=1000\nvolume=1\nmass=1000\n";
const std::string kTriangles =
    "<triangles=4>\n0 2 1\n0 1 3\n0 3 2\n1 2 3\n</triangles>\n</hull>\n</hulls>\n";

}  // namespace

TEST_CASE(".hulls: write, read, same data") {
  std::vector<BoneHull> bones = two_bones();
  std::string text = format_hulls(bones);
  std::vector<BoneHull> back = parse_hulls("t.hulls", text);
  REQUIRE(back.size() == 2);
  for (std::size_t i = 0; i < bones.size(); ++i) {
    CHECK(back[i].name == bones[i].name);
    CHECK(back[i].density == bones[i].density);
    CHECK(back[i].mass.volume == bones[i].mass.volume);
    CHECK(back[i].mass.mass == bones[i].mass.mass);
    CHECK(back[i].mass.center_of_mass == bones[i].mass.center_of_mass);
    CHECK(back[i].mass.inertia == bones[i].mass.inertia);
    CHECK(back[i].hull.vertices == bones[i].hull.vertices);
    CHECK(back[i].hull.triangles == bones[i].hull.triangles);
  }
  CHECK(format_hulls(back) == text);
}

TEST_CASE(".hulls: a file in centimetres reads in metres") {
  std::vector<BoneHull> bones = parse_hulls("t.hulls", cube_file(kMass, kTriangles));
  std::string text = cube_file(kMass, kTriangles);
  text.replace(text.find("unit=m"), 6, "unit=cm");
  text.replace(text.find("volume=1"), 8, "volume=1e6");
  std::vector<BoneHull> cm = parse_hulls("t.hulls", text);
  REQUIRE(cm.size() == 1);
  CHECK(cm[0].mass.volume == Approx(1));
  CHECK(cm[0].mass.center_of_mass.isApprox(Eigen::Vector3d(0.005, 0.005, 0.005)));
  CHECK(cm[0].mass.inertia.isApprox(1e-4 * Eigen::Matrix3d::Identity()));
  CHECK(cm[0].hull.vertices[1] == Eigen::Vector3d(0.01, 0, 0));
  CHECK(bones[0].hull.vertices[1] == Eigen::Vector3d(1, 0, 0));
}

TEST_CASE(".hulls: malformed input is an error at its line") {
  CHECK(hulls_error("") == "t.hulls:1: empty file");
  CHECK(hulls_error("<hulls>\nunit=in\n</hulls>\n") ==
        "t.hulls:2: unit: 'in' is not one of m, cm, mm");
  CHECK(hulls_error(cube_file(kMass, "")) == "t.hulls:19: expected <triangles>, found end of file");
  CHECK(hulls_error(cube_file("density=1000\nvolume=1\nmass=999\n", kTriangles)) ==
        "t.hulls:7: mass: 999 is not density·volume = 1000");
  CHECK(hulls_error(cube_file("density=-1\nvolume=1\nmass=1\n", kTriangles)) ==
        "t.hulls:5: density must be positive");
  std::string bad_index = kTriangles;
  bad_index.replace(bad_index.find("1 2 3"), 5, "1 2 4");
  CHECK(hulls_error(cube_file(kMass, bad_index)) ==
        "t.hulls:24: triangles: 4 is not a vertex index");
  bad_index.replace(bad_index.find("1 2 4"), 5, "1 2 1e300");
  CHECK(hulls_error(cube_file(kMass, bad_index)) ==
        "t.hulls:24: triangles: 1e+300 is not a vertex index");
  bad_index.replace(bad_index.find("1 2 1e300"), 9, "1 2 0.5");
  CHECK(hulls_error(cube_file(kMass, bad_index)) ==
        "t.hulls:24: triangles: 0.5 is not a vertex index");
  bad_index.replace(bad_index.find("1 2 0.5"), 7, "1 2 2");
  CHECK(hulls_error(cube_file(kMass, bad_index)) ==
        "t.hulls:24: triangles: a triangle names one vertex twice");
  std::string short_block = kTriangles;
  short_block.replace(short_block.find("<triangles=4>"), 13, "<triangles=5>");
  CHECK(hulls_error(cube_file(kMass, short_block)) ==
        "t.hulls:25: triangles: the header says 5, found 4");
  std::string long_block = kTriangles;
  long_block.replace(long_block.find("<triangles=4>"), 13, "<triangles=3>");
  CHECK(hulls_error(cube_file(kMass, long_block)) ==
        "t.hulls:24: expected </triangles> after the 3 rows the header says, found '1 2 3'");
  CHECK(hulls_error(cube_file(kMass, kTriangles + "x\n")) == "t.hulls:28: text after </hulls>");
}
