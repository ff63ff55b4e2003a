#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"

using namespace sinew;
using Catch::Matchers::WithinAbs;

namespace {

const double kPi = std::acos(-1.0);
double deg(double degrees) { return degrees * kPi / 180; }

// A 4-link chain like those of §5.7: link lengths `lengths`, each link bent by bends[i]
// (rad, towards −y) from the one before, the first along x; then the whole chain turned by
// R_WR and moved to `origin`. The chain carries R_WR as its root frame.
VectorChain linkage(const std::vector<double>& lengths, const std::vector<double>& bends,
                    const Eigen::Matrix3d& R_WR = Eigen::Matrix3d::Identity(),
                    const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  std::vector<Eigen::Vector3d> points{origin};
  double angle = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if (i > 0) angle += bends[i - 1];
    Eigen::Vector3d direction(std::cos(angle), -std::sin(angle), 0);
    points.push_back(points.back() + R_WR * (lengths[i] * direction));
  }
  VectorChain chain = make_vector_chain(0, points, {}, "test chain");
  chain.R_WR = R_WR;
  return chain;
}

const std::vector<double> kLengths{4, 2.5, 1.5, 1.2};
const std::vector<double> kBends{deg(10), deg(20), deg(30)};
const double kDelta = 0.15;

}  // namespace

TEST_CASE("direction angles are eq. 5.17-5.19 of hand-computed vectors") {
  Eigen::Vector3d a = direction_angles({1, 1, 0});
  CHECK_THAT(a.x(), WithinAbs(kPi / 4, 1e-15));
  CHECK_THAT(a.y(), WithinAbs(kPi / 4, 1e-15));
  CHECK_THAT(a.z(), WithinAbs(kPi / 2, 1e-15));
  Eigen::Vector3d b = direction_angles({0, 0, -3});
  CHECK_THAT(b.x(), WithinAbs(kPi / 2, 1e-15));
  CHECK_THAT(b.z(), WithinAbs(kPi, 1e-15));
  // Appendix C's first vector (coords from its pos fields) against its dcosines.
  Eigen::Vector3d c = direction_angles({10.2684, 1.21229, 2.85501});
  CHECK_THAT(c.x(), WithinAbs(0.29335, 2e-5));
  CHECK_THAT(c.y(), WithinAbs(1.45754, 2e-5));
  CHECK_THAT(c.z(), WithinAbs(1.30139, 2e-5));
  CHECK_THROWS_AS(direction_angles(Eigen::Vector3d::Zero()), Error);
}

TEST_CASE("epsilon prime and the RMS differential follow eq. 5.22-5.24") {
  CHECK(epsilon_prime(angle_differences({1, 1, 1}, {1.1, 0.7, 1.2})) == Approx(0.3));
  double a[3] = {1, 1, 1}, b[3] = {1.1, 0.7, 1.2};
  CHECK(epsilon_prime_squared(a, b) == Approx(0.09));
  std::vector<Eigen::Vector3d> zero{{0, 0, 0}, {0, 0, 0}};
  std::vector<Eigen::Vector3d> other{{0.3, 0, 0}, {0, -0.4, 0}};
  CHECK(rms_differential(zero, other) == Approx(std::sqrt(0.125)));
  CHECK(rms_differential(other, other) == 0);
  CHECK(same_pose(0.15, 0.15));
  CHECK_FALSE(same_pose(0.1500001, 0.15));
}

TEST_CASE("chains of different lengths and zero-length vectors are errors") {
  std::vector<Eigen::Vector3d> three(3, Eigen::Vector3d::Zero()), four(4, Eigen::Vector3d::Zero());
  CHECK_THROWS_WITH(rms_differential(three, four), Catch::Contains("different lengths: 3 and 4"));
  CHECK_THROWS_AS(rms_differential({}, {}), Error);
  CHECK_THROWS_WITH(
      make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}, {"a", "b", "c"}, "chain 0"),
      "chain 0: vector 1 (b to c) has zero length");
  VectorChain chain = linkage(kLengths, kBends);
  chain.vectors[2].coords.setZero();
  CHECK_THROWS_AS(chain_angles(chain, PoseSpace::Global), Error);
}

TEST_CASE("table 5.3 case 1: identical chains are the same pose") {
  double rms =
      chain_differential(linkage(kLengths, kBends), linkage(kLengths, kBends), PoseSpace::Global);
  CHECK(rms == 0);
  CHECK(same_pose(rms, kDelta));
}

TEST_CASE("table 5.3 case 2: same proportions, different pose are different poses") {
  // Planar chain: vector k points at its cumulative bend α_k below x, so θ = α_k,
  // ω = π/2 + α_k, φ = π/2, and ε_prime = |Δα_k|. Cumulative angles 0, 10, 30, 60 degrees
  // against 0, 25, 55, 80: ε_prime = 0, 15, 25, 20 degrees, RMS = √312.5 degrees.
  VectorChain other = linkage(kLengths, {deg(25), deg(30), deg(25)});
  double rms = chain_differential(linkage(kLengths, kBends), other, PoseSpace::Global);
  CHECK(rms == Approx(deg(std::sqrt(312.5))));
  CHECK_FALSE(same_pose(rms, kDelta));
}

TEST_CASE("table 5.3 case 3: different proportions, same pose are the same pose") {
  VectorChain other = linkage({6, 2, 2.5, 0.7}, kBends, Eigen::Matrix3d::Identity(), {3, -1, 2});
  double rms = chain_differential(linkage(kLengths, kBends), other, PoseSpace::Global);
  CHECK(rms < 1e-12);
  CHECK(same_pose(rms, kDelta));
}

TEST_CASE("table 5.3 case 4: different proportions and pose are different poses") {
  VectorChain other = linkage({6, 2, 2.5, 0.7}, {deg(25), deg(30), deg(25)});
  CHECK_FALSE(
      same_pose(chain_differential(linkage(kLengths, kBends), other, PoseSpace::Global), kDelta));
}

TEST_CASE(
    "table 5.4: the same local pose under another global rotation is the same in local space "
    "only") {
  Eigen::Matrix3d R(Eigen::AngleAxisd(deg(50), Eigen::Vector3d(1, 0.3, 1).normalized()));
  VectorChain chain = linkage(kLengths, kBends);
  for (const std::vector<double>& lengths : {kLengths, std::vector<double>{6, 2, 2.5, 0.7}}) {
    VectorChain turned = linkage(lengths, kBends, R, {1, 2, 3});
    CHECK_FALSE(same_pose(chain_differential(chain, turned, PoseSpace::Global), kDelta));
    double local = chain_differential(chain, turned, PoseSpace::LocalRootFrame);
    CHECK(local < 1e-12);
    CHECK(same_pose(local, kDelta));
  }
  // Turned 30 degrees about z in its plane, every vector's α grows by 30 degrees.
  VectorChain about_z = linkage(
      kLengths, kBends, Eigen::Matrix3d(Eigen::AngleAxisd(deg(-30), Eigen::Vector3d::UnitZ())));
  CHECK(chain_differential(chain, about_z, PoseSpace::Global) == Approx(deg(30)));
}

TEST_CASE(
    "the root-vector basis is orthonormal Gram-Schmidt on the root vector and Y, or Z near Y") {
  Eigen::Matrix3d M = root_vector_basis({-2, 0, 0});
  Eigen::Matrix3d expected;
  expected << -1, 0, 0,  //
      0, 1, 0,           //
      0, 0, -1;
  CHECK(M.isApprox(expected, 1e-15));
  Eigen::Matrix3d near_y = root_vector_basis({0.1, 1, 0});  // |e1·Y| = 0.995: switches to Z
  CHECK(near_y.col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
  for (const Eigen::Vector3d& v :
       {Eigen::Vector3d(0.3, -0.2, 0.9), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, -1)}) {
    Eigen::Matrix3d B = root_vector_basis(v);
    CHECK((B.transpose() * B).isApprox(Eigen::Matrix3d::Identity(), 1e-14));
    CHECK(B.determinant() == Approx(1));
    CHECK(B.col(0).isApprox(v.normalized(), 1e-15));
  }
  CHECK_THROWS_AS(root_vector_basis(Eigen::Vector3d::Zero()), Error);
}

TEST_CASE(
    "the root-vector local space ignores turns about global Y, and the root frame is needed "
    "otherwise") {
  VectorChain chain = linkage(kLengths, kBends);
  Eigen::Matrix3d about_y(Eigen::AngleAxisd(deg(70), Eigen::Vector3d::UnitY()));
  VectorChain turned = linkage(kLengths, kBends, about_y);
  CHECK_FALSE(same_pose(chain_differential(chain, turned, PoseSpace::Global), kDelta));
  CHECK(chain_differential(chain, turned, PoseSpace::LocalRootVector) < 1e-12);
  turned.R_WR.reset();
  CHECK_THROWS_WITH(chain_differential(chain, turned, PoseSpace::LocalRootFrame),
                    Catch::Contains("no root frame"));
}

TEST_CASE(
    "segments in their parent's frame see the bend at each joint, whatever the chain's "
    "orientation") {
  // In F_(i-1), v_i leans by bend i−1 below the parent's x axis: angles (b, π/2 + b, π/2).
  std::vector<Eigen::Vector3d> angles = chain_angles_in_parent_frames(linkage(kLengths, kBends));
  REQUIRE(angles.size() == 4);
  CHECK(angles[0].isApprox(Eigen::Vector3d(0, kPi / 2, kPi / 2), 1e-12));
  for (int i = 1; i < 4; ++i) {
    CHECK(angles[i].isApprox(Eigen::Vector3d(kBends[i - 1], kPi / 2 + kBends[i - 1], kPi / 2),
                             1e-12));
  }
  Eigen::Matrix3d R(Eigen::AngleAxisd(deg(80), Eigen::Vector3d(-1, 2, 0.5).normalized()));
  std::vector<Eigen::Vector3d> turned = chain_angles_in_parent_frames(linkage(kLengths, kBends, R));
  for (int i = 1; i < 4; ++i) CHECK(turned[i].isApprox(angles[i], 1e-12));
  // Only the last joint moves: only the last segment's angles change.
  std::vector<Eigen::Vector3d> moved =
      chain_angles_in_parent_frames(linkage(kLengths, {deg(10), deg(20), deg(45)}));
  for (int i = 0; i < 3; ++i) CHECK(moved[i].isApprox(angles[i], 1e-12));
  CHECK(moved[3].x() == Approx(deg(45)));
}
