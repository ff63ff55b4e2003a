#include "formats/bone_meshes.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "formats/bdy.h"
#include "formats/fbx_meshes.h"
#include "formats/gltf.h"
#include "formats/obj.h"
#include "formats/off.h"
#include "formats/ply.h"
#include "formats/stl.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

std::string lower_case(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return text;
}

// The one mesh of a file that holds one, named after the file.
std::vector<BoneMesh> single_mesh(const std::string& path, std::vector<Eigen::Vector3d> points) {
  return {BoneMesh{std::filesystem::path(path).stem().string(), std::move(points), {path, 0}}};
}

std::vector<BoneMesh> parse_bone_meshes(const std::string& path, MeshFormat format,
                                        const std::string& bytes,
                                        std::vector<std::string>* warnings) {
  switch (format) {
    case MeshFormat::Bdy: {
      std::vector<BoneMesh> meshes;
      for (BdyObject& object : parse_bdy(path, bytes)) {
        meshes.push_back({std::move(object.name), std::move(object.vertices), object.source});
      }
      return meshes;
    }
    case MeshFormat::Obj:
      return single_mesh(path, parse_obj_points(path, bytes));
    case MeshFormat::Off:
      return single_mesh(path, parse_off_points(path, bytes));
    case MeshFormat::Ply:
      return single_mesh(path, parse_ply_points(path, bytes, warnings));
    case MeshFormat::Stl:
      return single_mesh(path, parse_stl_points(path, bytes));
    case MeshFormat::Gltf:
    case MeshFormat::Glb: {
      std::string folder = std::filesystem::path(path).parent_path().string();
      return parse_gltf_meshes(path, bytes, format == MeshFormat::Glb,
                               folder.empty() ? "." : folder);
    }
    case MeshFormat::Fbx:
      break;  // read from its path, by assimp
  }
  throw Error({path, 0}, "internal: unknown mesh format");
}

}  // namespace

MeshFormat mesh_format_of(const std::string& path) {
  if (path == "-") return MeshFormat::Bdy;
  std::string extension = lower_case(std::filesystem::path(path).extension().string());
  if (extension == ".bdy") return MeshFormat::Bdy;
  if (extension == ".obj") return MeshFormat::Obj;
  if (extension == ".off") return MeshFormat::Off;
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".stl") return MeshFormat::Stl;
  if (extension == ".gltf") return MeshFormat::Gltf;
  if (extension == ".glb") return MeshFormat::Glb;
  if (extension == ".fbx") return MeshFormat::Fbx;
  std::string what = extension.empty() ? std::string("no file extension")
                                       : "unknown extension '" + extension + "'";
  throw Error({path, 0}, what + ": hull-gen reads " + kMeshExtensions);
}

double default_metres_per_unit(MeshFormat format) {
  return format == MeshFormat::Bdy || format == MeshFormat::Fbx ? 0.01 : 1.0;
}

std::vector<BoneMesh> read_bone_meshes(const std::string& path,
                                       std::optional<double> metres_per_unit,
                                       std::vector<std::string>* warnings) {
  MeshFormat format = mesh_format_of(path);
  if (format == MeshFormat::Fbx) return read_fbx_meshes(path, metres_per_unit);  // in its unit
  std::string bytes = read_text_file(path);
  std::string file_name = path == "-" ? "<stdin>" : path;  // as messages name it
  if (std::all_of(bytes.begin(), bytes.end(), [](unsigned char c) { return std::isspace(c); })) {
    throw Error({file_name, 1}, "empty file");
  }
  std::vector<BoneMesh> meshes = parse_bone_meshes(file_name, format, bytes, warnings);
  double scale = metres_per_unit.value_or(default_metres_per_unit(format));
  for (BoneMesh& mesh : meshes) {
    for (Eigen::Vector3d& p : mesh.points) p *= scale;
  }
  return meshes;
}

}  // namespace sinew
