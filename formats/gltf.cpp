#include "formats/gltf.h"

#include <Eigen/Geometry>

#include "formats/gltf_model.h"

namespace sinew {
namespace {

// Extensions that change where the positions are or what they mean: without them the file
// cannot be read right.
constexpr const char* kGeometryExtensions[] = {"KHR_draco_mesh_compression",
                                               "EXT_meshopt_compression", "KHR_mesh_quantization",
                                               "EXT_mesh_gpu_instancing"};

class GltfReader {
 public:
  explicit GltfReader(const GltfModel& gltf) : gltf_(gltf), model_(gltf.model()) {}

  std::vector<BoneMesh> meshes() {
    for (const std::string& used : model_.extensionsUsed) {
      for (const char* geometry : kGeometryExtensions) {
        if (used == geometry) gltf_.fail("uses " + used + ", which hull-gen does not read");
      }
    }
    std::vector<int> parents = gltf_.node_parents();
    std::vector<BoneMesh> meshes;
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      const tinygltf::Node& node = model_.nodes[i];
      if (node.mesh < 0) continue;
      BoneMesh mesh;
      mesh.name = node.name.empty() ? "node" + std::to_string(i) : node.name;
      mesh.source = {gltf_.file_name(), 0};
      std::string what = "node " + std::to_string(i) + " '" + mesh.name + "'";
      if (node.mesh >= static_cast<int>(model_.meshes.size())) {
        gltf_.fail(what + ": mesh " + std::to_string(node.mesh) + " does not exist");
      }
      // The specification ignores a skinned node's transform: its positions stay as given.
      Eigen::Affine3d X_WN = node.skin >= 0 ? Eigen::Affine3d::Identity()
                                            : world_transform(static_cast<int>(i), parents);
      for (const tinygltf::Primitive& primitive : model_.meshes[node.mesh].primitives) {
        auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end()) continue;
        std::vector<double> xyz =
            gltf_.accessor_values(position->second, TINYGLTF_TYPE_VEC3, false, what + ", POSITION");
        for (std::size_t k = 0; k + 2 < xyz.size(); k += 3)
          mesh.points.push_back(X_WN * Eigen::Vector3d(&xyz[k]));
      }
      if (mesh.points.empty()) gltf_.fail(what + ": its mesh has no POSITION data");
      meshes.push_back(std::move(mesh));
    }
    return meshes;
  }

 private:
  // X_PN: node N in its parent P, from `matrix` (column-major) or translation·rotation·scale.
  Eigen::Affine3d local_transform(const tinygltf::Node& node, const std::string& what) const {
    Eigen::Affine3d X = Eigen::Affine3d::Identity();
    if (gltf_.node_property(node.matrix, 16, "matrix", what)) {
      X.matrix() = Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());  // column-major, as glTF
      if (X.matrix().row(3) != Eigen::RowVector4d(0, 0, 0, 1))
        gltf_.fail(what + ": matrix's last row is not 0 0 0 1");
      return X;
    }
    if (gltf_.node_property(node.translation, 3, "translation", what)) {
      X.translate(Eigen::Vector3d(node.translation.data()));
    }
    if (gltf_.node_property(node.rotation, 4, "rotation", what)) {
      const std::vector<double>& q = node.rotation;  // x, y, z, w
      Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
      if (rotation.norm() == 0) gltf_.fail(what + ": rotation is the zero quaternion");
      X.rotate(rotation.normalized());
    }
    if (gltf_.node_property(node.scale, 3, "scale", what))
      X.scale(Eigen::Vector3d(node.scale.data()));
    return X;
  }

  // X_WN: the product of the node's and its ancestors' local transforms.
  Eigen::Affine3d world_transform(int node, const std::vector<int>& parents) const {
    Eigen::Affine3d X_WN = Eigen::Affine3d::Identity();
    for (int n = node; n >= 0; n = parents[n]) {
      X_WN = local_transform(model_.nodes[n], "node " + std::to_string(n)) * X_WN;
    }
    return X_WN;
  }

  const GltfModel& gltf_;
  const tinygltf::Model& model_;
};

}  // namespace

std::vector<BoneMesh> parse_gltf_meshes(const std::string& file_name, std::string_view bytes,
                                        bool binary, const std::string& base_dir) {
  GltfModel gltf(file_name, bytes, binary, base_dir);
  std::vector<BoneMesh> meshes = GltfReader(gltf).meshes();
  if (meshes.empty()) gltf.fail("no node has a mesh");
  return meshes;
}

}  // namespace sinew
