#include "formats/gltf.h"

#include <map>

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
      const std::string name = node_name(static_cast<int>(i));
      std::string what = "node " + std::to_string(i) + " '" + name + "'";
      if (node.mesh >= static_cast<int>(model_.meshes.size())) {
        gltf_.fail(what + ": mesh " + std::to_string(node.mesh) + " does not exist");
      }
      if (node.skin >= 0) {
        add_skinned_meshes(node, what, meshes);
        continue;
      }
      BoneMesh mesh;
      mesh.name = name;
      mesh.source = {gltf_.file_name(), 0};
      const Eigen::Affine3d X_WN = world_transform(static_cast<int>(i), parents);
      for (const tinygltf::Primitive& primitive : model_.meshes[node.mesh].primitives) {
        for (const Eigen::Vector3d& p : gltf_.positions(primitive, what))
          mesh.points.push_back(X_WN * p);
      }
      if (mesh.points.empty()) gltf_.fail(what + ": its mesh has no POSITION data");
      meshes.push_back(std::move(mesh));
    }
    return meshes;
  }

 private:
  std::string node_name(int index) const {
    const std::string& name = model_.nodes[static_cast<std::size_t>(index)].name;
    return name.empty() ? "node" + std::to_string(index) : name;
  }

  // A skinned mesh is the skin's bones: one mesh per joint, of the vertices whose largest
  // weight is that joint's, named after the joint's node, in the skin's joint order. The
  // specification ignores a skinned node's transform: the positions stay as given (the bind
  // pose). A joint with fewer than four such vertices has no solid to give and no mesh.
  void add_skinned_meshes(const tinygltf::Node& node, const std::string& what,
                          std::vector<BoneMesh>& meshes) const {
    std::map<int, std::vector<Eigen::Vector3d>> points_of = gltf_.points_by_joint(node, what);
    const std::size_t before = meshes.size();
    for (int joint : model_.skins[static_cast<std::size_t>(node.skin)].joints) {
      auto found = points_of.find(joint);
      if (found == points_of.end() || found->second.size() < 4) continue;
      meshes.push_back({node_name(joint), std::move(found->second), {gltf_.file_name(), 0}});
      points_of.erase(found);  // a joint listed twice is one bone
    }
    if (meshes.size() == before) gltf_.fail(what + ": no joint of its skin has four vertices");
  }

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
