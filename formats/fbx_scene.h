#pragma once
// An FBX file loaded through assimp, as sinew's FBX readers share it (the animation,
// formats/fbx_animation.h; the meshes, formats/fbx_meshes.h): the checks before assimp sees
// the file (an empty file; formats/fbx_precheck.h: what would crash assimp), assimp's
// import with pivots folded into the nodes, and the unit the file declares. Only built with
// assimp (SINEW_HAVE_ASSIMP).

#include <optional>
#include <string>
#include <vector>

#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

namespace sinew {

class FbxScene {
 public:
  // Loads `path`; an unreadable or malformed file is a sinew::Error naming it.
  explicit FbxScene(const std::string& path);
  FbxScene(const FbxScene&) = delete;
  FbxScene& operator=(const FbxScene&) = delete;

  const aiScene& scene() const { return *scene_; }
  const std::string& path() const { return path_; }
  // How many file units make a metre, from FBX's UnitScaleFactor (centimetres per unit);
  // unset where the file gives none. A factor that is no length is an Error.
  std::optional<double> units_per_metre() const;

 private:
  std::string path_;
  Assimp::Importer importer_;
  const aiScene* scene_ = nullptr;
};

// assimp's 4×4 matrix (row-major) as an Eigen transform.
Eigen::Affine3d to_affine(const aiMatrix4x4& m);

// Per vertex of `mesh`, the index of the bone that weighs it most (of equal weights the bone
// whose name sorts first: assimp's order of a mesh's bones follows where they lie in memory),
// −1 where no bone weighs it.
std::vector<int> bone_of_vertices(const aiMesh& mesh);

}  // namespace sinew
