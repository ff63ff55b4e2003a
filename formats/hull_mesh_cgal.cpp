#include <algorithm>
#include <cctype>
#include <sstream>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include "formats/hull_mesh.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

// The half-edge checks: a closed, 2-manifold triangle mesh (what CGAL's polygon-soup-to-mesh
// conversion accepts, with no border edge), wound outward.
void check_mesh(const std::vector<Point>& points,
                const std::vector<std::vector<std::size_t>>& faces, const std::string& name) {
  Mesh mesh;
  if (!PMP::is_polygon_soup_a_polygon_mesh(faces))
    throw Error("hull '" + name + "': its triangles do not make a 2-manifold mesh");
  PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
  if (!CGAL::is_closed(mesh) || !CGAL::is_triangle_mesh(mesh))
    throw Error("hull '" + name + "': not a closed triangle mesh");
  if (!PMP::is_outward_oriented(mesh))
    throw Error("hull '" + name + "': its triangles are not wound outward");
}

}  // namespace

std::optional<MeshFileFormat> mesh_file_format(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "obj") return MeshFileFormat::Obj;
  if (lower == "off") return MeshFileFormat::Off;
  if (lower == "ply") return MeshFileFormat::Ply;
  if (lower == "stl") return MeshFileFormat::Stl;
  return std::nullopt;
}

std::string mesh_file_extension(MeshFileFormat format) {
  switch (format) {
    case MeshFileFormat::Off:
      return "off";
    case MeshFileFormat::Ply:
      return "ply";
    case MeshFileFormat::Stl:
      return "stl";
    case MeshFileFormat::Obj:
      break;
  }
  return "obj";
}

std::string format_hull_mesh(const ConvexHull& hull, MeshFileFormat format,
                             const std::string& name) {
  std::vector<Point> points;
  for (const Eigen::Vector3d& v : hull.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::vector<std::size_t>> faces;
  for (const std::array<int, 3>& t : hull.triangles)
    faces.push_back({static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                     static_cast<std::size_t>(t[2])});
  check_mesh(points, faces, name);
  std::ostringstream out;
  out.precision(17);  // every double back as it was
  bool written = false;
  switch (format) {
    case MeshFileFormat::Obj:
      written = CGAL::IO::write_OBJ(out, points, faces);
      break;
    case MeshFileFormat::Off:
      written = CGAL::IO::write_OFF(out, points, faces);
      break;
    case MeshFileFormat::Ply:
      written = CGAL::IO::write_PLY(out, points, faces);
      break;
    case MeshFileFormat::Stl:
      written = CGAL::IO::write_STL(out, points, faces);
      break;
  }
  if (!written) throw Error("hull '" + name + "': CGAL could not write it");
  return out.str();
}

}  // namespace sinew
