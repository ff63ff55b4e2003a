#pragma once
// The mesh fixtures of tests/data/meshes/ (written by its make_fixtures.py) and what they hold.

#include <algorithm>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formats/text_file.h"

namespace sinew::test {

inline std::string fixture_path(const std::string& name) {
  return SINEW_SOURCE_DIR "/tests/data/meshes/" + name;
}
inline std::string fixture(const std::string& name) { return read_text_file(fixture_path(name)); }

// The points, each once, sorted lexicographically.
inline std::vector<Eigen::Vector3d> distinct(std::vector<Eigen::Vector3d> points) {
  auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::sort(points.begin(), points.end(), less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// The corners of the fixtures' box [1, 3] × [−1, 2] × [0, 4], sorted.
inline std::vector<Eigen::Vector3d> box_corners() {
  std::vector<Eigen::Vector3d> corners;
  for (double x : {1, 3}) {
    for (double y : {-1, 2}) {
      for (double z : {0, 4}) corners.emplace_back(x, y, z);
    }
  }
  return corners;
}

}  // namespace sinew::test
