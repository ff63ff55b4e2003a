#include <catch2/catch.hpp>

#include "formats/bdy.h"
#include "lib/core/error.h"
#include "lib/geometry/mass_properties.h"
#include "lib/geometry/vertex_budget_hull.h"
#include "tests/unit/test_shapes.h"

using namespace sinew;

namespace {

double volume(const ConvexHull& hull) { return mass_properties(hull, 1).volume; }

// Checks a budget hull of `points` and returns its volume over that of their exact hull.
double check_budget_hull(const std::vector<Eigen::Vector3d>& points, int budget) {
  ConvexHull exact = convex_hull(points);
  ConvexHull small = hull_with_vertex_budget(exact, budget);
  CHECK(static_cast<int>(small.vertices.size()) <= budget);
  CHECK(small.vertices.size() >= 4);
  CHECK(hull_contains_all(small, points));
  CHECK(test::inside_all_planes(small, points, 1e-15));
  CHECK(test::wound_outward(small, mass_properties(small, 1).center_of_mass));
  return volume(small) / volume(exact);
}

}  // namespace

TEST_CASE("a budget hull encloses every point of a random cloud") {
  for (unsigned seed : {4u, 5u}) {
    for (bool on_sphere : {false, true}) {
      std::vector<Eigen::Vector3d> points = test::random_cloud(3000, seed, on_sphere);
      for (int budget : {4, 8, 16, 64}) {
        INFO("seed " << seed << (on_sphere ? ", sphere" : ", cube") << ", budget " << budget);
        CHECK(check_budget_hull(points, budget) >= 1);
      }
    }
  }
}

TEST_CASE("a budget hull gets tighter as the budget grows") {
  std::vector<Eigen::Vector3d> sphere = test::icosphere(0.01, 4);  // 2562 vertices
  double previous = check_budget_hull(sphere, 8);
  for (int budget : {16, 32, 64, 128, 255, 1000}) {
    double ratio = check_budget_hull(sphere, budget);
    INFO("budget " << budget << ": volume ratio " << ratio);
    CHECK(ratio < previous);
    previous = ratio;
  }
  CHECK(previous < 1.02);
  CHECK(check_budget_hull(sphere, 32) < 1.5);
}

TEST_CASE("a budget hull of the sample's bones encloses their vertices") {
  for (const BdyObject& object :
       read_bdy_file(SINEW_SOURCE_DIR "/samples/forefinger/forefinger.bdy")) {
    INFO(object.name);
    CHECK(check_budget_hull(object.vertices, 4) >= 1);
    CHECK(check_budget_hull(object.vertices, 6) >= 1);
  }
}

TEST_CASE("a hull within the budget comes back unchanged") {
  ConvexHull cube = convex_hull(test::cuboid_corners(1, 2, 3));
  ConvexHull same = hull_with_vertex_budget(cube, 8);
  CHECK(same.vertices == cube.vertices);
  CHECK(same.triangles == cube.triangles);
}

TEST_CASE("a budget below 4 is an error") {
  ConvexHull cube = convex_hull(test::cuboid_corners(1, 2, 3));
  CHECK_THROWS_WITH(hull_with_vertex_budget(cube, 3),
                    "a hull needs at least 4 vertices, the budget is 3");
}

TEST_CASE("a budget hull is the same on every run") {
  ConvexHull exact = convex_hull(test::random_cloud(500, 9));
  ConvexHull a = hull_with_vertex_budget(exact, 20);
  ConvexHull b = hull_with_vertex_budget(exact, 20);
  CHECK(a.vertices == b.vertices);
  CHECK(a.triangles == b.triangles);
}
