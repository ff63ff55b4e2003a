#include <cmath>

#include <catch2/catch.hpp>

#include "lib/paths/joint_wrap.h"

using namespace sinew;
using Eigen::Vector3d;

namespace {

const Vector3d kO = Vector3d::Zero();
const Vector3d kZ = Vector3d::UnitZ();

// (x, y) turned by `degrees` about z, at height z.
Vector3d turned(double x, double y, double z, double degrees) {
  const double t = degrees * M_PI / 180;
  return {std::cos(t) * x - std::sin(t) * y, std::sin(t) * x + std::cos(t) * y, z};
}

}  // namespace

TEST_CASE(
    "signed axis distance: the line's distance from the axis, positive with the axis on its left") {
  // y = −2 travelled towards +x: the axis (z through the origin) lies on the left.
  CHECK(signed_axis_distance({-3, -2, 0}, {4, -2, 0}, kO, kZ) == Approx(2));
  CHECK(signed_axis_distance({4, -2, 0}, {-3, -2, 0}, kO, kZ) == Approx(-2));
  CHECK(signed_axis_distance({-3, -2, 0}, {4, -2, 0}, kO, -kZ) == Approx(-2));
  // Heights along the axis do not matter; an axis elsewhere shifts the distance.
  CHECK(signed_axis_distance({-3, -2, 5}, {4, -2, -1}, kO, kZ) == Approx(2));
  CHECK(signed_axis_distance({-3, -2, 0}, {4, -2, 0}, {0, 1, 7}, kZ) == Approx(3));
  CHECK(signed_axis_distance({1, 1, 0}, {1, 1, 3}, kO, kZ) == 0);
}

TEST_CASE(
    "a segment over the convex side of a bent joint leaves the cylinder where the child's tangent "
    "touches it") {
  // An extensor: 1 above the axis at rest (R = 1), travelling +x with the axis on its right
  // (side −1); the child turned 90° clockwise (flexion) takes its locator from (2, 1) to (1, −2).
  // The tangent from (1, −2) touches the unit circle at (1, 0) (the line x = 1), and the
  // heights meet in proportion to the tangents' lengths, √(5 − 1) = 2 each: 0.1.
  const Vector3d a(-2, 1, 0.3), b = turned(2, 1, -0.1, -90);
  REQUIRE(b.isApprox(Vector3d(1, -2, -0.1)));
  REQUIRE(signed_axis_distance(a, b, kO, kZ) == Approx(std::sqrt(0.5)));
  const auto exit = wrap_exit_point(a, b, kO, kZ, 1, -1);
  REQUIRE(exit);
  CHECK(exit->isApprox(Vector3d(1, 0, 0.1)));
  // The pull on the child along (b → exit) turns it about the axis by R·T (times the cosine
  // of its slope along the axis, 0.2 in 2).
  const Vector3d pull = (*exit - b).normalized();
  CHECK(b.cross(pull).z() == Approx(1 / std::sqrt(1.01)));
}

TEST_CASE("a segment clear of the cylinder does not wrap") {
  // At rest the line is tangent (distance = R): straight. Bent the other way it lifts off.
  CHECK_FALSE(wrap_exit_point({-2, 1, 0}, {2, 1, 0}, kO, kZ, 1, -1));
  CHECK_FALSE(wrap_exit_point({-2, 1, 0}, turned(2, 1, 0, 20), kO, kZ, 1, -1));
  // A flexor (−1 below the axis, side +1) on the concave side bowstrings at first: at 30° its
  // line passes farther than R from the axis.
  const Vector3d a(-2, -1, 0), b = turned(2, -1, 0, -30);
  REQUIRE(signed_axis_distance(a, b, kO, kZ) > 1);
  CHECK_FALSE(wrap_exit_point(a, b, kO, kZ, 1, 1));
  // An end within the radius cannot wrap.
  CHECK_FALSE(wrap_exit_point({-2, -1, 0}, {0.5, 0.1, 0}, kO, kZ, 1, 1));
}

TEST_CASE(
    "a segment on the concave side whose line would swing through the axis is held at the radius") {
  // The flexor of the case above at 150°: its straight line would pass the axis on the other
  // side (distance −2.19). Its locator (−2.232, −0.134) lies √5 from the axis; the tangent on
  // the flexor's side touches the circle at 120°, (−0.5, 0.866).
  const Vector3d a(-2, -1, 0), b = turned(2, -1, 0, -150);
  REQUIRE(signed_axis_distance(a, b, kO, kZ) < -2);
  const auto exit = wrap_exit_point(a, b, kO, kZ, 1, 1);
  REQUIRE(exit);
  CHECK(exit->isApprox(Vector3d(-0.5, std::sqrt(3) / 2, 0), 1e-12));
  // The pull on the child still flexes it (clockwise about z), by exactly R·T.
  CHECK(b.cross((*exit - b).normalized()).z() == Approx(-1));
}

TEST_CASE("where wrapping begins, the pull does not jump") {
  // Convex side (an extensor): wrapping begins as soon as the joint flexes; the exit point is
  // then the straight segment's point nearest the axis, (0, 1) at the heights' midpoint.
  const Vector3d a(-2, 1, 0.2), b = turned(2, 1, -0.2, -1e-4);
  const auto exit = wrap_exit_point(a, b, kO, kZ, 1, -1);
  REQUIRE(exit);
  CHECK((*exit - Vector3d(0, 1, 0)).norm() < 1e-5);
  // Concave side (a flexor): where its line comes back to the radius, the pull on the child
  // keeps its direction in the plane normal to the axis (the exit point lies on the line).
  const Vector3d fa(-2, -1, 0), f_rest(3, -1, 0);
  double degrees = 30;
  while (signed_axis_distance(fa, turned(f_rest.x(), f_rest.y(), 0, -degrees), kO, kZ) > 1 - 1e-9)
    degrees += 1e-3;
  INFO("wrapping begins at " << degrees << "°");
  const Vector3d fb = turned(f_rest.x(), f_rest.y(), 0, -degrees);
  const auto f_exit = wrap_exit_point(fa, fb, kO, kZ, 1, 1);
  REQUIRE(f_exit);
  CHECK((*f_exit - fb).normalized().dot((fa - fb).normalized()) > 1 - 1e-6);
}

TEST_CASE("MuJoCo's wrap: a segment cutting into the cylinder runs along both tangents") {
  // The extensor of the convex case: from (−2, 1) the tangent on the tendon's side (+y) touches
  // the unit circle at (0, 1), from (1, −2) at (1, 0); the tangents are 2 long, the arc π/2, and
  // the heights (0.3 to −0.1) are shared out along the unrolled path.
  const Vector3d a(-2, 1, 0.3), b(1, -2, -0.1);
  const auto tangents = wrap_tangents(a, b, kO, kZ, 1, Vector3d::UnitY());
  REQUIRE(tangents);
  const double total = 4 + M_PI / 2;
  CHECK(tangents->from.isApprox(Vector3d(0, 1, 0.3 - 0.4 * 2 / total), 1e-12));
  CHECK(tangents->to.isApprox(Vector3d(1, 0, 0.3 - 0.4 * (2 + M_PI / 2) / total), 1e-12));
  // The other way round: towards −y the segment (its nearest point at (−0.5, −0.5)) also wraps,
  // below the axis.
  const auto below = wrap_tangents(a, b, kO, kZ, 1, -Vector3d::UnitY());
  REQUIRE(below);
  CHECK(below->from.head<2>().isApprox(Eigen::Vector2d(-0.8, -0.6), 1e-12));
  CHECK(below->to.head<2>().isApprox(Eigen::Vector2d(-0.6, -0.8), 1e-12));
}

TEST_CASE("MuJoCo's wrap: a segment passing the axis on the far side wraps round the side") {
  // y = 1 kept towards −y: around the bottom of the circle, from (−0.8, −0.6) to (0.8, −0.6).
  const auto tangents = wrap_tangents({-2, 1, 0}, {2, 1, 0}, kO, kZ, 1, -Vector3d::UnitY());
  REQUIRE(tangents);
  CHECK(tangents->from.isApprox(Vector3d(-0.8, -0.6, 0), 1e-12));
  CHECK(tangents->to.isApprox(Vector3d(0.8, -0.6, 0), 1e-12));
  // Kept towards +y it clears the cylinder (y = 1 at radius 0.9).
  CHECK_FALSE(wrap_tangents({-2, 1, 0}, {2, 1, 0}, kO, kZ, 0.9, Vector3d::UnitY()));
}

TEST_CASE("MuJoCo's wrap has no pulley: a segment clear of the cylinder runs straight") {
  // The flexor at 150° that wrap_exit_point holds at the radius: its segment's nearest point to
  // the axis, the middle, lies 2.2 from it on the flexor's side (−y), so MuJoCo leaves it straight.
  const Vector3d a(-2, -1, 0), b = turned(2, -1, 0, -150);
  REQUIRE(wrap_exit_point(a, b, kO, kZ, 1, 1));
  CHECK_FALSE(wrap_tangents(a, b, kO, kZ, 1, -Vector3d::UnitY()));
  // Nor does an end within the radius wrap.
  CHECK_FALSE(wrap_tangents({-2, -1, 0}, {0.5, 0.1, 0}, kO, kZ, 1, -Vector3d::UnitY()));
}

TEST_CASE("MuJoCo 2.2's side rule can take the long way round, and so does the replica") {
  // A segment cutting into the circle of radius 5.1 just inside x = 5.1, kept towards +x: the
  // short way round touches at (5.04, −0.78) and (5.10, −0.10), the long way, round −x, at
  // (0.24, −5.09) and (0, 5.1). MuJoCo 2.2 takes the pair whose touching points' middle lies
  // more towards the side site, and the long way's two touching points, nearly opposite,
  // have a middle a hair nearer +x (0.99973 against 0.99624). MuJoCo does this up to 3.5.0 at
  // least (the same touching points in 2.2.2 and, by hand, in the 3.3.0 and 3.5.0 wheels).
  const auto tangents =
      wrap_tangents({4.4, -4.9, 0}, {5.2, 5.1, 0}, kO, kZ, 5.1, Vector3d::UnitX());
  REQUIRE(tangents);
  CHECK(tangents->from.isApprox(Vector3d(0.238, -5.094, 0), 1e-3));
  CHECK(tangents->to.isApprox(Vector3d(0, 5.1, 0), 1e-3));
  CHECK(tangents->arc > M_PI * 5.1);
}
