#include "formats/gltf.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Geometry>
#include <tiny_gltf.h>  // Debian ships tinygltf compiled: no TINYGLTF_IMPLEMENTATION here

namespace sinew {
namespace {

constexpr std::size_t kPositionSize = 12;  // VEC3 of float32

// Extensions that change where the positions are or what they mean: without them the file
// cannot be read right.
constexpr const char* kGeometryExtensions[] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                               "KHR_mesh_quantization", "EXT_mesh_gpu_instancing"};

class GltfReader {
 public:
  GltfReader(const std::string& file_name, const tinygltf::Model& model) : file_name_(file_name), model_(model) {}

  std::vector<BoneMesh> meshes() {
    for (const std::string& used : model_.extensionsUsed) {
      for (const char* geometry : kGeometryExtensions) {
        if (used == geometry) fail("uses " + used + ", which hull-gen does not read");
      }
    }
    std::vector<int> parents = parent_of_each_node();
    std::vector<BoneMesh> meshes;
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      const tinygltf::Node& node = model_.nodes[i];
      if (node.mesh < 0) continue;
      BoneMesh mesh;
      mesh.name = node.name.empty() ? "node" + std::to_string(i) : node.name;
      mesh.source = {file_name_, 0};
      std::string what = "node " + std::to_string(i) + " '" + mesh.name + "'";
      if (node.mesh >= static_cast<int>(model_.meshes.size())) {
        fail(what + ": mesh " + std::to_string(node.mesh) + " does not exist");
      }
      // The specification ignores a skinned node's transform: its positions stay as given.
      Eigen::Affine3d X_WN =
          node.skin >= 0 ? Eigen::Affine3d::Identity() : world_transform(static_cast<int>(i), parents);
      for (const tinygltf::Primitive& primitive : model_.meshes[node.mesh].primitives) {
        auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end()) continue;
        for (const Eigen::Vector3d& p_N : positions(position->second, what)) mesh.points.push_back(X_WN * p_N);
      }
      if (mesh.points.empty()) fail(what + ": its mesh has no POSITION data");
      meshes.push_back(std::move(mesh));
    }
    return meshes;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw Error({file_name_, 0}, message); }

  // Each node's parent (-1 for roots); a node with two parents is an Error.
  std::vector<int> parent_of_each_node() const {
    std::vector<int> parents(model_.nodes.size(), -1);
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      for (int child : model_.nodes[i].children) {
        if (child < 0 || child >= static_cast<int>(model_.nodes.size())) {
          fail("node " + std::to_string(i) + ": child " + std::to_string(child) + " does not exist");
        }
        if (parents[child] >= 0 || child == static_cast<int>(i)) {
          fail("node " + std::to_string(child) + " has two parents or is its own ancestor");
        }
        parents[child] = static_cast<int>(i);
      }
    }
    return parents;
  }

  // X_PN: node N in its parent P, from `matrix` (column-major) or translation·rotation·scale.
  Eigen::Affine3d local_transform(const tinygltf::Node& node, const std::string& what) const {
    Eigen::Affine3d X = Eigen::Affine3d::Identity();
    auto sized = [&](const std::vector<double>& values, std::size_t size, const char* name) {
      if (!values.empty() && values.size() != size) {
        fail(what + ": " + name + " needs " + std::to_string(size) + " numbers");
      }
      for (double v : values) {
        if (!std::isfinite(v)) fail(what + ": " + name + " is not finite");
      }
      return !values.empty();
    };
    if (sized(node.matrix, 16, "matrix")) {
      X.matrix() = Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());  // column-major, as glTF
      if (X.matrix().row(3) != Eigen::RowVector4d(0, 0, 0, 1)) fail(what + ": matrix's last row is not 0 0 0 1");
      return X;
    }
    if (sized(node.translation, 3, "translation")) X.translate(Eigen::Vector3d(node.translation.data()));
    if (sized(node.rotation, 4, "rotation")) {
      const std::vector<double>& q = node.rotation;  // x, y, z, w
      Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
      if (rotation.norm() == 0) fail(what + ": rotation is the zero quaternion");
      X.rotate(rotation.normalized());
    }
    if (sized(node.scale, 3, "scale")) X.scale(Eigen::Vector3d(node.scale.data()));
    return X;
  }

  // X_WN: the product of the node's and its ancestors' local transforms.
  Eigen::Affine3d world_transform(int node, const std::vector<int>& parents) const {
    Eigen::Affine3d X_WN = Eigen::Affine3d::Identity();
    std::size_t depth = 0;
    for (int n = node; n >= 0; n = parents[n]) {
      if (++depth > model_.nodes.size()) fail("the node hierarchy has a cycle");
      X_WN = local_transform(model_.nodes[n], "node " + std::to_string(n)) * X_WN;
    }
    return X_WN;
  }

  const tinygltf::BufferView& buffer_view(int index, const std::string& what) const {
    if (index < 0 || index >= static_cast<int>(model_.bufferViews.size())) {
      fail(what + ": buffer view " + std::to_string(index) + " does not exist");
    }
    return model_.bufferViews[index];
  }

  // The bytes of buffer view `index` from `offset` on, at least `needed` of them.
  const unsigned char* view_bytes(int index, std::size_t offset, std::size_t needed, const std::string& what) const {
    const tinygltf::BufferView& view = buffer_view(index, what);
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size())) {
      fail(what + ": buffer " + std::to_string(view.buffer) + " does not exist");
    }
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
      fail(what + ": buffer view " + std::to_string(index) + " reaches past the end of its buffer");
    }
    if (offset > view.byteLength || needed > view.byteLength - offset) {
      fail(what + ": the data reaches past the end of buffer view " + std::to_string(index));
    }
    return data.data() + view.byteOffset + offset;
  }

  static Eigen::Vector3d position_at(const unsigned char* bytes) {
    float xyz[3];
    std::memcpy(xyz, bytes, sizeof xyz);  // little-endian, as glTF
    return {xyz[0], xyz[1], xyz[2]};
  }

  // The positions of accessor `index` (VEC3 float, strided or sparse), as a point set: an
  // accessor without a buffer view contributes its zero base value once.
  std::vector<Eigen::Vector3d> positions(int index, const std::string& node) const {
    std::string what = node + ", POSITION accessor " + std::to_string(index);
    if (index < 0 || index >= static_cast<int>(model_.accessors.size())) fail(what + " does not exist");
    const tinygltf::Accessor& accessor = model_.accessors[index];
    if (accessor.type != TINYGLTF_TYPE_VEC3 || accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      fail(what + ": hull-gen reads positions of type VEC3 and component type FLOAT (5126) only, found type " +
           std::to_string(accessor.type) + ", component type " + std::to_string(accessor.componentType));
    }
    std::vector<Eigen::Vector3d> points;
    if (accessor.bufferView >= 0) {
      const tinygltf::BufferView& view = buffer_view(accessor.bufferView, what);
      std::size_t stride = view.byteStride == 0 ? kPositionSize : view.byteStride;
      if (stride < kPositionSize || stride % 4 != 0) {
        fail(what + ": byte stride " + std::to_string(stride) + " is not valid");
      }
      if (accessor.count > 0) {
        // Bytes from the first position's start to the last one's end (more than any view
        // holds when the count is absurd, without overflowing).
        std::size_t span = accessor.count - 1 > view.byteLength / stride
                               ? std::numeric_limits<std::size_t>::max()
                               : stride * (accessor.count - 1) + kPositionSize;
        const unsigned char* bytes = view_bytes(accessor.bufferView, accessor.byteOffset, span, what);
        for (std::size_t i = 0; i < accessor.count; ++i) points.push_back(position_at(bytes + i * stride));
      }
    } else if (!accessor.sparse.isSparse) {
      fail(what + ": no buffer view and no sparse values");
    } else if (static_cast<std::size_t>(accessor.sparse.count) < accessor.count) {
      points.push_back(Eigen::Vector3d::Zero());
    }
    if (accessor.sparse.isSparse) substitute_sparse(accessor, what, points);
    for (const Eigen::Vector3d& p : points) {
      if (!p.allFinite()) fail(what + ": a position is not finite");
    }
    return points;
  }

  // Replaces the sparse accessor's indexed values (or, without a base buffer view, appends them).
  void substitute_sparse(const tinygltf::Accessor& accessor, const std::string& what,
                         std::vector<Eigen::Vector3d>& points) const {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > accessor.count) {
      fail(what + ": sparse count " + std::to_string(sparse.count) + " is not in 1.." + std::to_string(accessor.count));
    }
    std::size_t count = static_cast<std::size_t>(sparse.count);
    std::size_t index_size = sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                             : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                             : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                                      : 0;
    if (index_size == 0) fail(what + ": sparse indices must be unsigned byte, short or int");
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) fail(what + ": negative sparse byte offset");
    const unsigned char* indices =
        view_bytes(sparse.indices.bufferView, sparse.indices.byteOffset, count * index_size, what);
    const unsigned char* values =
        view_bytes(sparse.values.bufferView, sparse.values.byteOffset, count * kPositionSize, what);
    bool replace = accessor.bufferView >= 0;
    for (std::size_t k = 0; k < count; ++k) {
      std::uint32_t i = 0;
      std::memcpy(&i, indices + k * index_size, index_size);  // little-endian: the low bytes
      if (i >= accessor.count) fail(what + ": sparse index " + std::to_string(i) + " is past the accessor's count");
      Eigen::Vector3d p = position_at(values + k * kPositionSize);
      if (replace) {
        points[i] = p;
      } else {
        points.push_back(p);
      }
    }
  }

  const std::string& file_name_;
  const tinygltf::Model& model_;
};

bool skip_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

}  // namespace

std::vector<BoneMesh> parse_gltf_meshes(const std::string& file_name, std::string_view bytes, bool binary,
                                        const std::string& base_dir) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    throw Error({file_name, 0}, "file too large for tinygltf");
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_images, nullptr);  // hulls need no textures
  tinygltf::Model model;
  std::string error, warning;
  auto size = static_cast<unsigned int>(bytes.size());
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  bool loaded = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, data, size, base_dir)
                       : loader.LoadASCIIFromString(&model, &error, &warning, bytes.data(), size, base_dir);
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    throw Error({file_name, 0}, std::string(binary ? "not a valid GLB file" : "not a valid glTF file") +
                                    (error.empty() ? "" : ": " + error));
  }
  std::vector<BoneMesh> meshes = GltfReader(file_name, model).meshes();
  if (meshes.empty()) throw Error({file_name, 0}, "no node has a mesh");
  return meshes;
}

}  // namespace sinew
