#include <catch2/catch.hpp>

#include "lib/geometry/bone_hull.h"
#include "lib/geometry/mass_properties.h"
#include "tests/unit/test_shapes.h"

using namespace sinew;

TEST_CASE("a bone hull holds the hull and its mass properties at the density") {
  BoneMesh mesh{"Box", test::cuboid_corners(0.1, 0.2, 0.3), {"box.obj", 0}};
  HullOptions options;
  options.density = 1000;
  BoneHull bone = make_bone_hull(mesh, options);
  CHECK(bone.name == "Box");
  CHECK(bone.density == 1000);
  CHECK(bone.hull.vertices.size() == 8);
  CHECK(bone.mass.mass == Approx(1000 * 0.1 * 0.2 * 0.3).epsilon(1e-12));
  CHECK(HullOptions().density == 1900);
}

TEST_CASE("with a vertex budget, the hull shrinks but the mass stays the exact hull's") {
  BoneMesh mesh{"Ball", test::icosphere(0.01, 3), {"ball.obj", 0}};
  HullOptions exact;
  HullOptions budget;
  budget.max_vertices = 20;
  BoneHull a = make_bone_hull(mesh, exact);
  BoneHull b = make_bone_hull(mesh, budget);
  CHECK(a.hull.vertices.size() == mesh.points.size());
  CHECK(b.hull.vertices.size() <= 20);
  CHECK(hull_contains_all(b.hull, mesh.points));
  CHECK(b.mass.volume == a.mass.volume);
  CHECK(b.mass.inertia == a.mass.inertia);
  CHECK(mass_properties(b.hull, 1).volume > a.mass.volume);
}

TEST_CASE("bone hull errors name the bone and its place") {
  BoneMesh flat{"Flat", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {"bones.bdy", 12}};
  try {
    make_bone_hull(flat, HullOptions{});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.describe() ==
          "bones.bdy:12: 'Flat': the points span no volume: all 4 lie on one plane");
  }
}

TEST_CASE("two bones of one name are an error at the second") {
  std::vector<BoneMesh> meshes = {{"Box", test::cuboid_corners(1, 1, 1), {"a.bdy", 1}},
                                  {"Other", test::cuboid_corners(1, 2, 1), {"a.bdy", 12}},
                                  {"Box", test::cuboid_corners(2, 1, 1), {"Box.stl", 0}}};
  try {
    make_bone_hulls(meshes, HullOptions{});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.describe() == "Box.stl: a second bone named 'Box' (the first is at a.bdy:1)");
  }
  meshes.pop_back();
  CHECK(make_bone_hulls(meshes, HullOptions{}).size() == 2);
}

TEST_CASE("points made slightly non-flat by a unit conversion are still no volume") {
  // Exactly on the plane z = 1 + x/2 in centimetres; scaled to metres, rounding lifts some
  // off it by about 1e-18 m.
  BoneMesh flat{
      "Flat", {{0, 0, 1}, {1, 0, 1.5}, {0, 1, 1}, {1, 1, 1.5}, {0.5, 0.25, 1.25}}, {"flat.bdy", 1}};
  CHECK_THROWS_WITH(make_bone_hull(flat, HullOptions{}),
                    "'Flat': the points span no volume: all 5 lie on one plane");
  for (Eigen::Vector3d& p : flat.points) p *= 0.01;
  CHECK_THROWS_WITH(make_bone_hull(flat, HullOptions{}),
                    Catch::StartsWith("'Flat': the points span almost no volume for their extent"));
  // A thin but real plate (40 × 10 × 0.1 mm) is a bone.
  BoneMesh plate{"Plate", test::cuboid_corners(0.04, 0.01, 0.0001), {"plate.stl", 0}};
  CHECK(make_bone_hull(plate, HullOptions{}).mass.volume == Approx(4e-8));
}

TEST_CASE("a density that is not a positive finite number is an error") {
  BoneMesh box{"Box", test::cuboid_corners(1, 1, 1), {"box.obj", 0}};
  for (double density : {0.0, -1.0, std::nan(""), HUGE_VAL}) {
    HullOptions options;
    options.density = density;
    CHECK_THROWS_WITH(make_bone_hull(box, options),
                      Catch::StartsWith("the density must be a positive finite number"));
  }
}
