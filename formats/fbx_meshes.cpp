#include "formats/fbx_meshes.h"

#include <algorithm>
#include <map>

#include <Eigen/Geometry>

#include "lib/core/error.h"

#if SINEW_HAVE_ASSIMP
#include "formats/fbx_scene.h"
#endif

namespace sinew {

#if SINEW_HAVE_ASSIMP

namespace {

class MeshReader {
 public:
  MeshReader(const aiScene& scene, const std::string& path, double scale)
      : scene_(scene), path_(path), scale_(scale) {}

  std::vector<BoneMesh> read() {
    add_node(*scene_.mRootNode, Eigen::Affine3d::Identity());
    std::vector<BoneMesh> meshes;
    for (const std::string& name : order_) {
      BoneMesh& mesh = by_name_.at(name);
      // Sorted, so that the hull's sums do not round by the order assimp gives the vertices in.
      std::sort(mesh.points.begin(), mesh.points.end(),
                [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
                  return std::lexicographical_compare(a.data(), a.data() + 3, b.data(),
                                                      b.data() + 3);
                });
      if (mesh.points.size() >= 4) meshes.push_back(std::move(mesh));
    }
    if (meshes.empty()) throw Error({path_, 0}, "no mesh with four vertices to make a hull of");
    return meshes;
  }

 private:
  void add_node(const aiNode& node, const Eigen::Affine3d& X_WP) {
    const Eigen::Affine3d X_WN = X_WP * to_affine(node.mTransformation);
    for (unsigned k = 0; k < node.mNumMeshes; ++k) {
      const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[k]];
      if (mesh.HasBones()) {
        add_skinned(mesh, X_WN);
      } else {
        for (unsigned v = 0; v < mesh.mNumVertices; ++v)
          add_point(node.mName.C_Str(), X_WN, mesh.mVertices[v]);
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) add_node(*node.mChildren[c], X_WN);
  }

  // Each vertex to the bone that weighs it most.
  void add_skinned(const aiMesh& mesh, const Eigen::Affine3d& X_WN) {
    const std::vector<int> bone_of = bone_of_vertices(mesh);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      if (bone_of[v] >= 0)
        add_point(mesh.mBones[bone_of[v]]->mName.C_Str(), X_WN, mesh.mVertices[v]);
    }
  }

  void add_point(const std::string& name, const Eigen::Affine3d& X_WN, const aiVector3D& p) {
    auto [it, added] = by_name_.try_emplace(name);
    if (added) {
      order_.push_back(name);
      it->second.name = name;
      it->second.source = {path_, 0};
    }
    const Eigen::Vector3d p_W = X_WN * Eigen::Vector3d(p.x, p.y, p.z);
    if (!p_W.allFinite()) throw Error({path_, 0}, "mesh '" + name + "': a vertex is not finite");
    it->second.points.push_back(scale_ * p_W);
  }

  const aiScene& scene_;
  std::string path_;
  double scale_;
  std::map<std::string, BoneMesh> by_name_;
  std::vector<std::string> order_;  // first seen first
};

}  // namespace

std::vector<BoneMesh> read_fbx_meshes(const std::string& path,
                                      std::optional<double> metres_per_unit) {
  const FbxScene fbx(path);
  const double scale = metres_per_unit ? *metres_per_unit : 1 / fbx.units_per_metre().value_or(100);
  return MeshReader(fbx.scene(), path, scale).read();
}

#else

std::vector<BoneMesh> read_fbx_meshes(const std::string& path, std::optional<double>) {
  throw Error(
      {path, 0},
      "this sinew was built without assimp, which it reads FBX with (install libassimp-dev)");
}

#endif

}  // namespace sinew
