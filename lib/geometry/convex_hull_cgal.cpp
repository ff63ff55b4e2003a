// The convex hull through CGAL (Quickhull's role in §4.2.4). CGAL stays in this file: it
// is costly to compile and must not leak into headers.

#include <map>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include "lib/core/error.h"
#include "lib/geometry/convex_hull.h"

namespace sinew {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// Throws unless the points span a volume, judged exactly by CGAL's predicates.
void require_volume(const std::vector<Point>& points) {
  std::vector<Point> distinct(points);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 4) {
    throw Error("the points span no volume: " + std::to_string(distinct.size()) +
                " distinct point(s), a hull needs at least 4 not on one plane");
  }
  const Point& a = distinct[0];
  std::size_t b = 1;
  std::size_t c = 0;
  for (std::size_t i = 2; i < distinct.size() && c == 0; ++i) {
    if (!CGAL::collinear(a, distinct[b], distinct[i])) c = i;
  }
  if (c == 0) throw Error("the points span no volume: all lie on one line");
  for (std::size_t i = 1; i < distinct.size(); ++i) {
    if (!CGAL::coplanar(a, distinct[b], distinct[c], distinct[i])) return;
  }
  throw Error("the points span no volume: all lie on one plane");
}

}  // namespace

ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& input) {
  std::vector<Point> points;
  points.reserve(input.size());
  for (const Eigen::Vector3d& p : input) points.emplace_back(p.x(), p.y(), p.z());
  require_volume(points);

  Mesh mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);

  ConvexHull hull;
  std::map<Mesh::Vertex_index, int> index;
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    index[v] = static_cast<int>(hull.vertices.size());
    hull.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (Mesh::Face_index f : mesh.faces()) {
    std::array<int, 3> triangle{};
    int corner = 0;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (corner < 3) triangle[corner] = index[v];
      ++corner;
    }
    if (corner != 3) throw Error("internal: the convex hull has a face that is not a triangle");
    hull.triangles.push_back(triangle);
  }
  return hull;
}

}  // namespace sinew
