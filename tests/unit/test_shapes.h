#pragma once
// Solids with known mass properties for the geometry tests: cuboids, icospheres, regular
// prisms and pyramids, and random point clouds. Header-only; only tests include it.

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "lib/geometry/convex_hull.h"

namespace sinew::test {

// Frobenius-norm relative error |a − b| / |b| (b ≠ 0).
template <class A, class B>
double relative_error(const A& a, const B& b) {
  return (a - b).norm() / b.norm();
}
inline double relative_error(double a, double b) { return std::abs(a - b) / std::abs(b); }

// The 8 corners of the cuboid [0, w] × [0, h] × [0, d], moved by X.
inline std::vector<Eigen::Vector3d> cuboid_corners(
    double w, double h, double d, const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity()) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(X * Eigen::Vector3d((i & 1) * w, (i >> 1 & 1) * h, (i >> 2 & 1) * d));
  return corners;
}

// An icosphere of radius r: the icosahedron's vertices, each triangle split into four
// `levels` times, every new vertex pushed out onto the sphere. Level k's vertices include
// level k−1's, so each level's hull contains the one before.
inline std::vector<Eigen::Vector3d> icosphere(double r, int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Eigen::Vector3d& p : v) p = r * p.normalized();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      v.push_back(r * (v[a] + v[b]).normalized());
      return midpoints[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c] : faces) {
      int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    faces.swap(finer);
  }
  return v;
}

// A regular n-gon of circumradius r in the plane z, centred on the z axis.
inline std::vector<Eigen::Vector3d> regular_polygon(int n, double r, double z) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    double angle = 2 * M_PI * i / n;
    points.emplace_back(r * std::cos(angle), r * std::sin(angle), z);
  }
  return points;
}

// The polar second moment of area of that n-gon about its centre, over its area:
// J/A = r²(1 + 2cos²(π/n))/6 (r²/2 for a disc, as n → ∞).
inline double polygon_polar_moment_per_area(int n, double r) {
  double c = std::cos(M_PI / n);
  return r * r * (1 + 2 * c * c) / 6;
}

inline double polygon_area(int n, double r) { return n * r * r * std::sin(2 * M_PI / n) / 2; }

// `count` points drawn uniformly from the cube [-1, 1]³ (or, `on_sphere`, from the unit sphere).
inline std::vector<Eigen::Vector3d> random_cloud(int count, unsigned seed, bool on_sphere = false) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < count) {
    Eigen::Vector3d p(uniform(random), uniform(random), uniform(random));
    if (on_sphere) {
      if (p.norm() < 1e-3 || p.norm() > 1) continue;
      p.normalize();
    }
    points.push_back(p);
  }
  return points;
}

// Whether every triangle of `hull` faces away from `inside` (a point strictly inside it).
inline bool wound_outward(const ConvexHull& hull, const Eigen::Vector3d& inside) {
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    Eigen::Vector3d normal = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    if (normal.dot(a - inside) <= 0) return false;
  }
  return true;
}

// Whether every point lies inside `hull` or within `tolerance` (m) of it, in floating point:
// an independent check of hull_contains_all().
inline bool inside_all_planes(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points,
                              double tolerance) {
  for (const Eigen::Vector3d& p : points) {
    for (const auto& t : hull.triangles) {
      const Eigen::Vector3d& a = hull.vertices[t[0]];
      Eigen::Vector3d normal =
          (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
      if (normal.dot(p - a) > tolerance) return false;
    }
  }
  return true;
}

}  // namespace sinew::test
