#include <catch2/catch.hpp>

#include "lib/core/error.h"
#include "lib/geometry/convex_hull.h"
#include "lib/geometry/mass_properties.h"
#include "tests/unit/test_shapes.h"

using namespace sinew;

namespace {

std::string hull_error(const std::vector<Eigen::Vector3d>& points) {
  try {
    convex_hull(points);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("every point of a random cloud lies inside its hull, which is wound outward") {
  for (unsigned seed : {1u, 2u, 3u}) {
    for (bool on_sphere : {false, true}) {
      std::vector<Eigen::Vector3d> points = test::random_cloud(2000, seed, on_sphere);
      ConvexHull hull = convex_hull(points);
      CHECK(hull_contains_all(hull, points));
      CHECK(test::inside_all_planes(hull, points, 1e-12));
      CHECK(test::wound_outward(hull, mass_properties(hull, 1).center_of_mass));
      CHECK(mass_properties(hull, 1).volume > 0);
      // Euler: a closed triangulated sphere has 2V − 4 triangles.
      CHECK(hull.triangles.size() == 2 * hull.vertices.size() - 4);
      if (on_sphere) CHECK(hull.vertices.size() == points.size());  // every point is extreme
    }
  }
}

TEST_CASE("hull_contains_all tells points outside from points on the boundary") {
  ConvexHull cube = convex_hull(test::cuboid_corners(1, 1, 1));
  CHECK(hull_contains_all(cube, {{0.5, 0.5, 0.5}, {0, 0, 0}, {1, 0.5, 0.5}, {0.25, 0.75, 1}}));
  CHECK_FALSE(hull_contains_all(cube, {{0.5, 0.5, 0.5}, {1 + 1e-15, 0.5, 0.5}}));
  CHECK_FALSE(hull_contains_all(cube, {{0.5, -1e-300, 0.5}}));
}

TEST_CASE("the hull's output is canonical: input order of vertices, sorted triangles") {
  std::vector<Eigen::Vector3d> points = test::cuboid_corners(2, 3, 4);
  points.insert(points.begin(), Eigen::Vector3d(1, 1.5, 2));  // an interior point first
  ConvexHull hull = convex_hull(points);
  REQUIRE(hull.vertices.size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(hull.vertices[i] == points[i + 1]);
  CHECK(std::is_sorted(hull.triangles.begin(), hull.triangles.end()));
  for (const auto& t : hull.triangles) CHECK((t[0] < t[1] && t[0] < t[2]));
  std::vector<Eigen::Vector3d> reversed(points.rbegin(), points.rend());
  CHECK(convex_hull(reversed).vertices.front() == points.back());
}

TEST_CASE("a flat face is triangulated the same way whatever the points around it") {
  // A box with points inside its faces and on its edges: CGAL may keep or drop those, and
  // triangulate a face by its own order; the hull is the 8 corners, each face fanned from its
  // lowest corner, whatever else is in the input and in whichever order.
  const std::vector<Eigen::Vector3d> corners = test::cuboid_corners(2, 3, 4);
  std::vector<Eigen::Vector3d> crowded = corners;
  for (double t : {0.25, 0.5, 0.75}) {
    crowded.emplace_back(2 * t, 0, 0);      // on an edge
    crowded.emplace_back(2 * t, 3 * t, 0);  // inside the bottom face
    crowded.emplace_back(0, 3 * t, 4 * t);  // inside a side face
    crowded.emplace_back(2, 3, 4 * t);      // on another edge
  }
  const ConvexHull bare = convex_hull(corners);
  REQUIRE(bare.vertices.size() == 8);
  CHECK(bare.triangles.size() == 12);
  const ConvexHull full = convex_hull(crowded);
  CHECK(full.vertices == bare.vertices);
  CHECK(full.triangles == bare.triangles);
  std::vector<Eigen::Vector3d> shuffled(crowded.rbegin(), crowded.rend());
  std::rotate(shuffled.begin(), shuffled.begin() + 5, shuffled.end());
  const ConvexHull reordered = convex_hull(shuffled);
  REQUIRE(reordered.vertices.size() == 8);
  CHECK(reordered.triangles.size() == 12);
  CHECK(mass_properties(reordered, 1).volume == Approx(24).epsilon(1e-14));
  CHECK(test::wound_outward(reordered, mass_properties(reordered, 1).center_of_mass));
}

TEST_CASE("a flat face of many vertices is fanned from its lowest vertex") {
  // A prism over a 12-gon, its rings in shuffled order: each cap's triangles all meet at the
  // cap's lowest-numbered vertex (CGAL's own triangulation of a cap follows its internal order).
  std::vector<Eigen::Vector3d> points;
  for (int k : {7, 2, 11, 0, 5, 9, 3, 10, 1, 6, 8, 4}) {
    const double angle = 2 * M_PI * k / 12;
    points.emplace_back(std::cos(angle), std::sin(angle), 0);
    points.emplace_back(std::cos(angle), std::sin(angle), 2);
  }
  const ConvexHull hull = convex_hull(points);
  REQUIRE(hull.vertices.size() == 24);
  for (double z : {0.0, 2.0}) {
    int lowest = -1, on_cap = 0;
    for (int v = 0; v < 24 && lowest < 0; ++v) {
      if (hull.vertices[v].z() == z) lowest = v;
    }
    for (const std::array<int, 3>& t : hull.triangles) {
      if (hull.vertices[t[0]].z() != z || hull.vertices[t[1]].z() != z ||
          hull.vertices[t[2]].z() != z) {
        continue;
      }
      ++on_cap;
      CHECK(t[0] == lowest);  // rotated so that the lowest index comes first
    }
    CHECK(on_cap == 10);
  }
  CHECK(test::wound_outward(hull, mass_properties(hull, 1).center_of_mass));
}

TEST_CASE("points that span no volume give a clear error") {
  CHECK(hull_error({}) ==
        "the points span no volume: 0 distinct points of 0, a hull needs at least 4 not on one "
        "plane");
  CHECK(hull_error({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}) ==
        "the points span no volume: 3 distinct points of 3, a hull needs at least 4 not on one "
        "plane");
  CHECK(
      hull_error({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}}) ==
      "the points span no volume: 1 distinct point of 5, a hull needs at least 4 not on one plane");
  CHECK(hull_error({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {-1, -1, -1}}) ==
        "the points span no volume: all 5 lie on one line");
  // Coplanar, even on a tilted plane and with a repeated point.
  std::vector<Eigen::Vector3d> plane;
  for (int i = 0; i < 10; ++i) plane.emplace_back(i, i * i, 0.5 * i - 0.25 * i * i);
  plane.push_back(plane[3]);
  CHECK(hull_error(plane) == "the points span no volume: all 11 lie on one plane");
  CHECK(hull_error({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}}) ==
        "point 4 is not finite");
  CHECK(hull_error({{0, 0, 0}, {1, 0, 0}, {0, INFINITY, 0}, {0, 0, 1}}) == "point 3 is not finite");
}

TEST_CASE("a barely non-flat set of points still makes a hull") {
  std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, 1e-12}};
  ConvexHull hull = convex_hull(points);
  CHECK(hull.vertices.size() == 4);
  CHECK(mass_properties(hull, 1).volume == Approx(1e-12 / 6).epsilon(1e-6));
}
