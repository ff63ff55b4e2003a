#include "formats/hull_block.h"

#include <string>

#include "formats/numbers.h"
#include "formats/tagged_fields.h"

namespace sinew {

void read_inertia_and_hull(TaggedReader& reader, double metres_per_unit, Eigen::Matrix3d& inertia, ConvexHull& hull) {
  reader.expect_tag("inertia");
  for (int row = 0; row < 3; ++row) {
    std::vector<double> values = reader.expect_numbers(3);
    for (int k = 0; k < 3; ++k) inertia(row, k) = values[k] * metres_per_unit * metres_per_unit;
  }
  reader.expect_end_tag("inertia");
  hull = ConvexHull();
  for (const std::vector<double>& row : expect_counted_rows(reader, "vertices", 3)) {
    hull.vertices.push_back(Eigen::Vector3d(row[0], row[1], row[2]) * metres_per_unit);
  }
  const TaggedLine& triangles_line = reader.peek();
  for (const std::vector<double>& row : expect_counted_rows(reader, "triangles", 3)) {
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      triangle[k] = static_cast<int>(row[k]);
      if (row[k] != triangle[k] || triangle[k] < 0 || triangle[k] >= static_cast<int>(hull.vertices.size())) {
        reader.fail(triangles_line, "triangles: " + format_double(row[k]) + " is not a vertex index");
      }
    }
    hull.triangles.push_back(triangle);
  }
}

void write_inertia_and_hull(TaggedWriter& out, const Eigen::Matrix3d& inertia, const ConvexHull& hull) {
  out.tag("inertia");
  for (int row = 0; row < 3; ++row) {
    double values[3] = {inertia(row, 0), inertia(row, 1), inertia(row, 2)};
    out.numbers(values, 3);
  }
  out.end_tag("inertia");
  out.tag("vertices", std::to_string(hull.vertices.size()));
  for (const Eigen::Vector3d& v : hull.vertices) out.numbers(v.data(), 3);
  out.end_tag("vertices");
  out.tag("triangles", std::to_string(hull.triangles.size()));
  for (const std::array<int, 3>& t : hull.triangles) {
    out.line(std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]));
  }
  out.end_tag("triangles");
}

}  // namespace sinew
