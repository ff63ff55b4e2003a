#include <catch2/catch.hpp>

#include <cmath>

#include "lib/geometry/convex_hull.h"
#include "lib/geometry/ray_hull.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using Catch::Matchers::WithinAbs;
using sinew::test::error_text;

namespace {

// The box [0, 2] × [0, 1] × [0, 1].
ConvexHull box() {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) corners.emplace_back(2.0 * (i & 1), (i >> 1) & 1, (i >> 2) & 1);
  return convex_hull(corners);
}

}  // namespace

TEST_CASE("hull size and distance outside, on a box") {
  ConvexHull hull = box();
  CHECK_THAT(hull_size(hull), WithinAbs(std::sqrt(6.0), 1e-15));
  CHECK_THAT(distance_outside(hull, {1, 0.5, 0.5}), WithinAbs(-0.5, 1e-15));
  CHECK_THAT(distance_outside(hull, {1, 1.25, 0.5}), WithinAbs(0.25, 1e-15));
  CHECK_THAT(distance_outside(hull, {1, 1, 0.5}), WithinAbs(0, 1e-15));
  CHECK_THAT(distance_outside(hull, {0.25, 0.5, 0.9}), WithinAbs(-0.1, 1e-15));
}

TEST_CASE("a line leaves a box where the hand computation says") {
  ConvexHull hull = box();
  CHECK_THAT(*line_hull_exit(hull, {1, 0.5, 0.5}, {0, 1, 0}, 0), WithinAbs(0.5, 1e-15));
  CHECK_THAT(*line_hull_exit(hull, {1, 0.5, 0.5}, {0, -1, 0}, 0), WithinAbs(0.5, 1e-15));
  // Along (1, 1, 0)/√2 from the centre, y = 1 comes first (at x = 1.5): t = 0.5·√2.
  CHECK_THAT(*line_hull_exit(hull, {1, 0.5, 0.5}, Eigen::Vector3d(1, 1, 0).normalized(), 0),
             WithinAbs(std::sqrt(0.5), 1e-15));
  // A line, not a ray: from below the box it still leaves through the top.
  CHECK_THAT(*line_hull_exit(hull, {1, -3, 0.5}, {0, 1, 0}, 0), WithinAbs(4, 1e-15));
  CHECK_FALSE(line_hull_exit(hull, {3, 0.5, 0.5}, {0, 1, 0}, 0.1));  // beside the box
  CHECK_FALSE(line_hull_exit(hull, {5, -1, 0.5}, Eigen::Vector3d(-1, 1, 0).normalized(),
                             0));  // past its corner
}

TEST_CASE("eq. 4.13-4.16 move a locator along its y axis onto the hull") {
  ConvexHull hull = box();
  // A foot on the surface stays; the y axis may have any length.
  HullLocator on = project_locator_onto_hull(hull, {1, 1, 0.5}, {0, 2, 0}, 1e-3);
  CHECK((on.point - Eigen::Vector3d(1, 1, 0.5)).norm() < 1e-15);
  CHECK((on.normal - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
  // A foot inside moves out to the face the y axis points to.
  HullLocator inside = project_locator_onto_hull(hull, {0.5, 0.2, 0.5}, {0, 0, -1}, 1e-3);
  CHECK((inside.point - Eigen::Vector3d(0.5, 0.2, 0)).norm() < 1e-15);
  // Slanted: from (1, 0.5, 0.5) along (1, 1, 0) it leaves at (1.5, 1, 0.5).
  HullLocator slanted = project_locator_onto_hull(hull, {1, 0.5, 0.5}, {1, 1, 0}, 1e-3);
  CHECK((slanted.point - Eigen::Vector3d(1.5, 1, 0.5)).norm() < 1e-15);
  // A foot just outside, within the tolerance, comes back onto the face.
  HullLocator above = project_locator_onto_hull(hull, {1, 1 + 4e-4, 0.5}, {0, 1, 0}, 1e-3);
  CHECK((above.point - Eigen::Vector3d(1, 1, 0.5)).norm() < 1e-15);
  HullLocator below = project_locator_onto_hull(hull, {1, -4e-4, 0.5}, {0, 1, 0}, 1e-3);
  CHECK((below.point - Eigen::Vector3d(1, 1, 0.5)).norm() < 1e-15);
}

TEST_CASE("a locator the ray cast cannot place is an error saying why") {
  ConvexHull hull = box();
  CHECK(error_text([&] {
          project_locator_onto_hull(hull, {1, 1.1, 0.5}, {0, 1, 0}, 1e-3);
        }) == "the locator's foot lies 100 mm outside the hull (tolerance 1 mm)");
  CHECK(error_text([&] {
          project_locator_onto_hull(hull, {1, 1, 0.5}, {0, 0, 0}, 1e-3);
        }) == "the locator's y axis has zero length");
  // Just outside the edge x = 2, y = 1, along (1, 1, 0): the foot is 0.4 mm from each face but
  // 0.4·√2 mm beyond the edge along the ray.
  CHECK(error_text([&] {
          project_locator_onto_hull(hull, {2 + 4e-4, 1 + 4e-4, 0.5}, {1, 1, 0}, 5e-4);
        }) ==
        "the locator's foot lies 0.566 mm beyond the hull along its y axis (tolerance 0.5 mm)");
  HullLocator edge = project_locator_onto_hull(hull, {2 + 5e-4, 1 + 5e-4, 0.5}, {1, 1, 0}, 1e-3);
  CHECK((edge.point - Eigen::Vector3d(2, 1, 0.5)).norm() < 1e-15);
}

TEST_CASE("every projected locator of the sample lies on its hull") {
  Rig rig = sinew::test::forefinger_rig();
  int locators = 0;
  for (const Muscle& muscle : rig.muscles) {
    for (const std::vector<MuscleLocator>& strand : muscle.strands) {
      for (const MuscleLocator& locator : strand) {
        const Body& body = *rig.find_body(locator.body);
        double size = hull_size(body.hull);
        INFO(muscle.name << " on " << locator.body);
        CHECK(std::abs(distance_outside(body.hull, locator.p_BL_B)) <= 1e-6 * size);
        CHECK(std::abs(locator.normal_B.norm() - 1) < 1e-12);
        ++locators;
      }
    }
  }
  CHECK(rig.muscles.size() == 8);
  CHECK(locators == 2 * (7 + 5 + 3) + 2 * 3);
}

TEST_CASE("the nearest surface point of a box, from outside and from a face") {
  ConvexHull hull = box();
  CHECK((nearest_surface_point(hull, {1, 3, 0.5}) - Eigen::Vector3d(1, 1, 0.5)).norm() <
        1e-15);  // above a face
  CHECK((nearest_surface_point(hull, {3, 2, 0.5}) - Eigen::Vector3d(2, 1, 0.5)).norm() <
        1e-15);  // beside an edge
  CHECK((nearest_surface_point(hull, {-1, -1, -1}) - Eigen::Vector3d(0, 0, 0)).norm() <
        1e-15);  // off a corner
  CHECK((nearest_surface_point(hull, {1.5, 0.5, 1}) - Eigen::Vector3d(1.5, 0.5, 1)).norm() <
        1e-15);  // on a face
}

TEST_CASE("a tendon point becomes a locator whose tendon point it is again") {
  ConvexHull hull = box();
  // Outside beside an edge: foot on the edge, normal towards the point, height the distance.
  HullTendonLocator edge = locator_for_tendon_point(hull, {3, 2, 0.5}, 1e-6);
  CHECK((edge.point - Eigen::Vector3d(2, 1, 0.5)).norm() < 1e-15);
  CHECK((edge.normal - Eigen::Vector3d(1, 1, 0).normalized()).norm() < 1e-15);
  CHECK_THAT(edge.height, WithinAbs(std::sqrt(2.0), 1e-15));
  // Inside: the point itself, height 0, the normal of the nearest face (z = 1, 0.1 away).
  HullTendonLocator inside = locator_for_tendon_point(hull, {0.5, 0.5, 0.9}, 1e-6);
  CHECK((inside.point - Eigen::Vector3d(0.5, 0.5, 0.9)).norm() == 0);
  CHECK(inside.height == 0);
  CHECK((inside.normal - Eigen::Vector3d(0, 0, 1)).norm() < 1e-15);
  // Within the tolerance outside counts as on the surface.
  HullTendonLocator near = locator_for_tendon_point(hull, {0.5, 1 + 1e-7, 0.5}, 1e-6);
  CHECK(near.height == 0);
  CHECK((near.normal - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(3, 2, 0.5), Eigen::Vector3d(-0.3, 0.2, 1.7),
                                   Eigen::Vector3d(1, 0.5, 0.5)}) {
    HullTendonLocator locator = locator_for_tendon_point(hull, p, 1e-6);
    CHECK((locator.point + locator.height * locator.normal - p).norm() < 1e-15);
    CHECK_THAT(locator.normal.norm(), WithinAbs(1, 1e-15));
  }
}

TEST_CASE("a ray meets a box where it enters, or from inside where it leaves") {
  const ConvexHull hull = box();
  const Eigen::Vector3d up(0, 0, 1);
  const std::optional<double> outside = ray_hull_hit(hull, {1, 0.5, -1}, up);
  REQUIRE(outside);
  CHECK_THAT(*outside, WithinAbs(1, 1e-15));
  const std::optional<double> inside = ray_hull_hit(hull, {1, 0.5, 0.25}, up);
  REQUIRE(inside);
  CHECK_THAT(*inside, WithinAbs(0.75, 1e-15));
  CHECK_FALSE(ray_hull_hit(hull, {1, 0.5, 2}, up));   // the box is behind the ray
  CHECK_FALSE(ray_hull_hit(hull, {3, 0.5, -1}, up));  // beside it
}
