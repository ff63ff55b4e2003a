// The convex hull through CGAL (Quickhull's role in §4.2.4). CGAL stays in this file: it
// is costly to compile and must not leak into headers.

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include "lib/core/error.h"
#include "lib/geometry/convex_hull.h"

namespace sinew {
namespace {

// Exact predicates on the input doubles; the hull constructs no new points, so nothing is
// rounded.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

Point to_point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

// Throws unless the points span a volume, judged exactly by CGAL's predicates.
void require_volume(const std::vector<Point>& points) {
  std::vector<Point> distinct(points);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 4) {
    throw Error("the points span no volume: " + std::to_string(distinct.size()) +
                " distinct point" + (distinct.size() == 1 ? "" : "s") + " of " +
                std::to_string(points.size()) + ", a hull needs at least 4 not on one plane");
  }
  const Point& a = distinct[0];
  const Point& b = distinct[1];
  std::size_t c = 0;
  for (std::size_t i = 2; i < distinct.size() && c == 0; ++i) {
    if (!CGAL::collinear(a, b, distinct[i])) c = i;
  }
  if (c == 0)
    throw Error("the points span no volume: all " + std::to_string(points.size()) +
                " lie on one line");
  for (std::size_t i = 2; i < distinct.size(); ++i) {
    if (!CGAL::coplanar(a, b, distinct[c], distinct[i])) return;
  }
  throw Error("the points span no volume: all " + std::to_string(points.size()) +
              " lie on one plane");
}

}  // namespace

ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& input) {
  std::vector<Point> points;
  points.reserve(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    if (!input[i].allFinite()) throw Error("point " + std::to_string(i + 1) + " is not finite");
    points.push_back(to_point(input[i]));
  }
  require_volume(points);

  Mesh mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);

  // Number the hull's vertices in the order the input first names them, so that the output
  // does not depend on CGAL's internal order.
  std::map<Point, int> first_index;
  for (std::size_t i = 0; i < points.size(); ++i)
    first_index.emplace(points[i], static_cast<int>(i));
  std::vector<std::pair<int, Mesh::Vertex_index>> by_input;
  for (Mesh::Vertex_index v : mesh.vertices())
    by_input.emplace_back(first_index.at(mesh.point(v)), v);
  std::sort(by_input.begin(), by_input.end());

  ConvexHull hull;
  std::map<Mesh::Vertex_index, int> index;
  for (const auto& [input_index, v] : by_input) {
    index[v] = static_cast<int>(hull.vertices.size());
    hull.vertices.push_back(input[input_index]);
  }
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<int, 3> triangle{};
    int corner = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (corner < 3) triangle[corner] = index.at(v);
      ++corner;
    }
    if (corner != 3) throw Error("internal: the convex hull has a face that is not a triangle");
    // Rotate (keeping the winding) so that the lowest index comes first.
    std::rotate(triangle.begin(), std::min_element(triangle.begin(), triangle.end()),
                triangle.end());
    hull.triangles.push_back(triangle);
  }
  std::sort(hull.triangles.begin(), hull.triangles.end());
  return hull;
}

bool hull_contains_all(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points) {
  std::vector<Point> corners;
  corners.reserve(hull.vertices.size());
  for (const Eigen::Vector3d& v : hull.vertices) corners.push_back(to_point(v));
  for (const Eigen::Vector3d& p : points) {
    Point q = to_point(p);
    for (const std::array<int, 3>& t : hull.triangles) {
      // POSITIVE: q is on the side that (b−a)×(c−a) points to, outside an outward triangle.
      if (CGAL::orientation(corners[t[0]], corners[t[1]], corners[t[2]], q) == CGAL::POSITIVE)
        return false;
    }
  }
  return true;
}

}  // namespace sinew
