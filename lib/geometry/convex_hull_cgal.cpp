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

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// The triangles of `triangles` (outward, over the vertices `corners`) with each flat face made
// the same way every time: CGAL triangulates a face of four or more coplanar vertices by its
// internal order, which follows where its objects lie in memory, and may keep or leave a
// vertex on an edge. Each face (adjacent triangles coplanar by exact predicates) becomes its
// boundary polygon without the vertices on a straight part of it, fanned from its lowest
// vertex; a vertex inside a face or on an edge is in no triangle any more.
std::vector<std::array<int, 3>> canonical_faces(const std::vector<Point>& corners,
                                                const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> triangle_of_edge;  // directed edge: its triangle
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k)
      triangle_of_edge[{triangles[t][k], triangles[t][(k + 1) % 3]}] = static_cast<int>(t);
  }
  std::vector<int> face(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) face[t] = static_cast<int>(t);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const std::array<int, 3>& a = triangles[t];
    for (int k = 0; k < 3; ++k) {
      const auto other = triangle_of_edge.find({a[(k + 1) % 3], a[k]});
      if (other == triangle_of_edge.end()) continue;
      const std::array<int, 3>& b = triangles[static_cast<std::size_t>(other->second)];
      const int apex = b[0] + b[1] + b[2] - a[k] - a[(k + 1) % 3];
      if (CGAL::coplanar(corners[a[0]], corners[a[1]], corners[a[2]], corners[apex]))
        face[find_root(face, static_cast<int>(t))] = find_root(face, other->second);
    }
  }
  std::map<int, std::vector<int>> triangles_of_face;
  for (std::size_t t = 0; t < triangles.size(); ++t)
    triangles_of_face[find_root(face, static_cast<int>(t))].push_back(static_cast<int>(t));
  std::vector<std::array<int, 3>> result;
  for (const auto& [root, members] : triangles_of_face) {
    if (members.size() == 1) {
      result.push_back(triangles[static_cast<std::size_t>(members[0])]);
      continue;
    }
    std::map<int, int> next;  // the boundary, counter-clockwise seen from outside
    for (int t : members) {
      const std::array<int, 3>& a = triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k) {
        const auto other = triangle_of_edge.find({a[(k + 1) % 3], a[k]});
        if (other == triangle_of_edge.end() || find_root(face, other->second) != root)
          next[a[k]] = a[(k + 1) % 3];
      }
    }
    std::vector<int> polygon{next.begin()->first};  // from the lowest vertex
    while (polygon.size() <= next.size() && next.count(polygon.back()) &&
           next[polygon.back()] != polygon.front()) {
      polygon.push_back(next[polygon.back()]);
    }
    if (polygon.size() != next.size())
      throw Error("internal: a flat face of the convex hull has no single boundary");
    std::vector<int> kept;
    for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
      if (!CGAL::collinear(corners[polygon[(i + n - 1) % n]], corners[polygon[i]],
                           corners[polygon[(i + 1) % n]])) {
        kept.push_back(polygon[i]);
      }
    }
    std::rotate(kept.begin(), std::min_element(kept.begin(), kept.end()), kept.end());
    for (std::size_t i = 1; i + 1 < kept.size(); ++i)
      result.push_back({kept[0], kept[i], kept[i + 1]});
  }
  return result;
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

  std::map<Mesh::Vertex_index, int> index;
  std::vector<Point> corners;
  for (const auto& [input_index, v] : by_input) {
    index[v] = static_cast<int>(corners.size());
    corners.push_back(points[static_cast<std::size_t>(input_index)]);
  }
  std::vector<std::array<int, 3>> triangles;
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<int, 3> triangle{};
    int corner = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (corner < 3) triangle[corner] = index.at(v);
      ++corner;
    }
    if (corner != 3) throw Error("internal: the convex hull has a face that is not a triangle");
    triangles.push_back(triangle);
  }
  triangles = canonical_faces(corners, triangles);

  // The vertices the triangles use, in the same order; each triangle rotated (keeping the
  // winding) so that its lowest index comes first.
  std::vector<int> renumbered(corners.size(), -1);
  for (const std::array<int, 3>& t : triangles) {
    for (int v : t) renumbered[static_cast<std::size_t>(v)] = 0;
  }
  ConvexHull hull;
  for (std::size_t v = 0; v < corners.size(); ++v) {
    if (renumbered[v] < 0) continue;
    renumbered[v] = static_cast<int>(hull.vertices.size());
    hull.vertices.push_back(input[static_cast<std::size_t>(by_input[v].first)]);
  }
  for (std::array<int, 3> t : triangles) {
    for (int& v : t) v = renumbered[static_cast<std::size_t>(v)];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    hull.triangles.push_back(t);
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
