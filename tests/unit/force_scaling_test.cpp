#include <catch2/catch.hpp>

#include "lib/muscle/force_scaling.h"

using namespace sinew;
using Eigen::Vector3d;

TEST_CASE("eq. 5.40: a muscle's tension is its activation times F") {
  CHECK(muscle_tension(0.5, 10) == 5);
  CHECK(muscle_tension(0, 10) == 0);
  CHECK(muscle_tension(1, 2.5) == 2.5);
}

TEST_CASE("eq. 4.11: a group's strands share its tension and add up to a·F") {
  const double group = muscle_tension(0.6, 10);  // 6 N
  CHECK(strand_tension(group, 3) == Approx(2));
  CHECK(3 * strand_tension(group, 3) == Approx(group));
  CHECK(strand_tension(group, 1) == group);
}

TEST_CASE("eq. 4.10: the tangent points from a locator to the one before it") {
  CHECK(tangent_to_preceding(Vector3d(1, 0, 0), Vector3d(0, 0, 0)).isApprox(Vector3d(-1, 0, 0)));
  CHECK(
      tangent_to_preceding(Vector3d(0, 3, 0), Vector3d(0, 0, 4)).isApprox(Vector3d(0, -0.6, 0.8)));
  CHECK(tangent_to_preceding(Vector3d(1, 2, 3), Vector3d(1, 2, 3)) == Vector3d::Zero());
}

TEST_CASE("eq. 4.12: the thesis's locator force is tension·(n̂ + t̂)") {
  CHECK(
      thesis_locator_force(2, Vector3d(0, 1, 0), Vector3d(-1, 0, 0)).isApprox(Vector3d(-2, 2, 0)));
  // At the origin there is no tangent: the normal alone.
  CHECK(thesis_locator_force(3, Vector3d(0, 0, 1), Vector3d::Zero()).isApprox(Vector3d(0, 0, 3)));
  CHECK(thesis_locator_force(0, Vector3d(0, 0, 1), Vector3d(1, 0, 0)) == Vector3d::Zero());
}

TEST_CASE("a via-point segment pulls its far end towards its near end") {
  CHECK(via_point_pull(3, Vector3d(0, 0, 0), Vector3d(0, 4, 0)).isApprox(Vector3d(0, -3, 0)));
  CHECK(via_point_pull(5, Vector3d(1, 1, 1), Vector3d(4, 5, 1)).isApprox(Vector3d(-3, -4, 0)));
  CHECK(via_point_pull(5, Vector3d(1, 1, 1), Vector3d(1, 1, 1)) == Vector3d::Zero());
}
