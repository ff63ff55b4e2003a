#include "formats/gltf_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "formats/nesting_depth.h"
#include "formats/text_file.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

bool skip_images(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;
}

std::string type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return std::to_string(type);
  }
}

bool is_normalizable(int component_type) {
  return component_type == TINYGLTF_COMPONENT_TYPE_BYTE ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         component_type == TINYGLTF_COMPONENT_TYPE_SHORT ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

bool is_index(int component_type) {
  return component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
}

// One little-endian component: a float, an unsigned integer as it is (`index`), or a
// normalized integer mapped as the glTF specification says (signed: max(c / (2^(n−1) − 1),
// −1); unsigned: c / (2^n − 1)).
double component(const unsigned char* bytes, int component_type, bool index) {
  if (index) {
    std::uint16_t v = bytes[0];
    if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) std::memcpy(&v, bytes, sizeof v);
    return v;
  }
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, bytes, sizeof v);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, bytes, sizeof v);
      return std::max(v / 127.0, -1.0);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return bytes[0] / 255.0;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, bytes, sizeof v);
      return std::max(v / 32767.0, -1.0);
    }
    default: {  // TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
      std::uint16_t v;
      std::memcpy(&v, bytes, sizeof v);
      return v / 65535.0;
    }
  }
}

// A GLB's JSON chunk (the first, after the 12-byte header and its own 8-byte header), as far
// as the file holds it; the loader checks the rest of the container.
std::string_view glb_json_chunk(std::string_view bytes) {
  if (bytes.size() < 20) return {};
  std::uint32_t length = 0;
  for (int i = 3; i >= 0; --i) length = length << 8 | static_cast<unsigned char>(bytes[12 + i]);
  return bytes.substr(20, std::min<std::size_t>(length, bytes.size() - 20));
}

}  // namespace

GltfModel::GltfModel(std::string file_name, std::string_view bytes, bool binary,
                     const std::string& base_dir)
    : file_name_(std::move(file_name)) {
  if (bytes.empty()) throw Error({file_name_, 1}, "empty file");
  if (!binary) {
    check_json_nesting(file_name_, bytes);
  } else {
    try {
      check_json_nesting(file_name_, glb_json_chunk(bytes));
    } catch (const Error& e) {
      fail(std::string("its JSON chunk ") + e.what());  // no line numbers in a binary file
    }
  }
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file too large for tinygltf");
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_images, nullptr);  // sinew reads no textures
  std::string error, warning;
  auto size = static_cast<unsigned int>(bytes.size());
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  bool loaded =
      binary ? loader.LoadBinaryFromMemory(&model_, &error, &warning, data, size, base_dir)
             : loader.LoadASCIIFromString(&model_, &error, &warning, bytes.data(), size, base_dir);
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    fail(std::string(binary ? "not a valid GLB file" : "not a valid glTF file") +
         (error.empty() ? "" : ": " + error));
  }
}

GltfModel GltfModel::read_file(const std::string& path) {
  std::string extension = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  std::string folder = path.find('/') == std::string::npos ? "." : path.substr(0, path.rfind('/'));
  return GltfModel(path, read_text_file(path), extension == ".glb", folder);
}

void GltfModel::fail(const std::string& message) const { throw Error({file_name_, 0}, message); }

std::vector<int> GltfModel::node_parents() const {
  const int count = static_cast<int>(model_.nodes.size());
  std::vector<int> parents(count, -1);
  for (int i = 0; i < count; ++i) {
    for (int child : model_.nodes[i].children) {
      if (child < 0 || child >= count) {
        fail("node " + std::to_string(i) + ": child " + std::to_string(child) + " does not exist");
      }
      if (parents[child] >= 0 || child == i) {
        fail("node " + std::to_string(child) + " has two parents or is its own ancestor");
      }
      parents[child] = i;
    }
  }
  // With one parent each, a node whose chain of parents is longer than the tree is in a cycle.
  for (int i = 0; i < count; ++i) {
    int depth = 0;
    for (int n = parents[i]; n >= 0; n = parents[n]) {
      if (++depth > count) fail("the node hierarchy has a cycle");
    }
  }
  return parents;
}

bool GltfModel::node_property(const std::vector<double>& values, std::size_t size, const char* name,
                              const std::string& what) const {
  if (values.empty()) return false;
  if (values.size() != size)
    fail(what + ": " + name + " needs " + std::to_string(size) + " numbers");
  for (double v : values) {
    if (!std::isfinite(v)) fail(what + ": " + name + " is not finite");
  }
  return true;
}

const tinygltf::BufferView& GltfModel::buffer_view(int index, const std::string& what) const {
  if (index < 0 || index >= static_cast<int>(model_.bufferViews.size())) {
    fail(what + ": buffer view " + std::to_string(index) + " does not exist");
  }
  return model_.bufferViews[index];
}

const unsigned char* GltfModel::view_bytes(int index, std::size_t offset, std::size_t needed,
                                           const std::string& what) const {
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

std::vector<double> GltfModel::accessor_values(int index, int type, Components kind,
                                               const std::string& use) const {
  std::string what = use + " accessor " + std::to_string(index);
  if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
    fail(what + " does not exist");
  const tinygltf::Accessor& accessor = model_.accessors[index];
  const bool indices = kind == Components::Indices;
  const bool floats = !indices && accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool normalized = kind == Components::FloatsOrNormalized && accessor.normalized &&
                          is_normalizable(accessor.componentType);
  if (accessor.type != type ||
      !(floats || normalized || (indices && is_index(accessor.componentType)))) {
    const char* expected = indices ? "unsigned byte or short (5121, 5123)"
                           : kind == Components::FloatsOrNormalized
                               ? "float or normalized integer (5126)"
                               : "float (5126)";
    fail(what + ": expected type " + type_name(type) + " of " + expected +
         " components, found type " + type_name(accessor.type) + ", component type " +
         std::to_string(accessor.componentType));
  }
  const std::size_t components = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(type));
  const std::size_t component_size = static_cast<std::size_t>(
      tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType)));
  const std::size_t element = components * component_size;
  std::vector<double> values;
  if (accessor.bufferView >= 0) {
    const tinygltf::BufferView& view = buffer_view(accessor.bufferView, what);
    std::size_t stride = view.byteStride == 0 ? element : view.byteStride;
    if (stride < element || stride % component_size != 0) {
      fail(what + ": byte stride " + std::to_string(stride) + " is not valid");
    }
    if (accessor.count > 0) {
      // Bytes from the first element's start to the last one's end (more than any view
      // holds when the count is absurd, without overflowing).
      std::size_t span = accessor.count - 1 > view.byteLength / stride
                             ? std::numeric_limits<std::size_t>::max()
                             : stride * (accessor.count - 1) + element;
      const unsigned char* bytes = view_bytes(accessor.bufferView, accessor.byteOffset, span, what);
      values.reserve(accessor.count * components);
      for (std::size_t i = 0; i < accessor.count; ++i) {
        for (std::size_t k = 0; k < components; ++k) {
          values.push_back(
              component(bytes + i * stride + k * component_size, accessor.componentType, indices));
        }
      }
    }
  } else if (!accessor.sparse.isSparse) {
    fail(what + ": no buffer view and no sparse values");
  } else {
    // Nothing bounds the count of an accessor with no buffer view but sanity.
    constexpr std::size_t kMostElementsWithoutView = std::size_t(1) << 26;
    if (accessor.count > kMostElementsWithoutView)
      fail(what + ": count too large for an accessor without a buffer view");
    values.assign(accessor.count * components, 0.0);
  }
  if (accessor.sparse.isSparse) substitute_sparse(accessor, element, indices, what, values);
  for (double value : values) {
    if (!std::isfinite(value)) fail(what + ": a value is not finite");
  }
  return values;
}

std::vector<Eigen::Vector3d> GltfModel::positions(const tinygltf::Primitive& primitive,
                                                  const std::string& what) const {
  std::vector<Eigen::Vector3d> points;
  auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) return points;
  const std::vector<double> xyz = accessor_values(position->second, TINYGLTF_TYPE_VEC3,
                                                  Components::Floats, what + ", POSITION");
  for (std::size_t k = 0; k + 2 < xyz.size(); k += 3) points.emplace_back(&xyz[k]);
  return points;
}

std::vector<Eigen::Matrix4d> GltfModel::inverse_bind_matrices(int skin,
                                                              const std::string& what) const {
  if (skin < 0 || skin >= static_cast<int>(model_.skins.size()))
    fail(what + ": skin " + std::to_string(skin) + " does not exist");
  const tinygltf::Skin& chosen = model_.skins[skin];
  for (int joint : chosen.joints) {
    if (joint < 0 || joint >= static_cast<int>(model_.nodes.size()))
      fail(what + ": skin " + std::to_string(skin) + "'s joint " + std::to_string(joint) +
           " is not a node");
  }
  std::vector<Eigen::Matrix4d> matrices(chosen.joints.size(), Eigen::Matrix4d::Identity());
  if (chosen.inverseBindMatrices < 0) return matrices;
  const std::string use = what + ", skin " + std::to_string(skin) + "'s inverse bind matrices";
  const std::vector<double> values =
      accessor_values(chosen.inverseBindMatrices, TINYGLTF_TYPE_MAT4, Components::Floats, use);
  if (values.size() != 16 * matrices.size())
    fail(use + ": " + std::to_string(values.size() / 16) + " matrices for " +
         std::to_string(matrices.size()) + " joints");
  for (std::size_t j = 0; j < matrices.size(); ++j)
    matrices[j] = Eigen::Map<const Eigen::Matrix4d>(values.data() + 16 * j);  // column-major
  return matrices;
}

std::vector<int> GltfModel::dominant_joints(const tinygltf::Primitive& primitive, int skin,
                                            const std::string& what) const {
  const std::vector<int>& joints = model_.skins.at(static_cast<std::size_t>(skin)).joints;
  auto joints_of = primitive.attributes.find("JOINTS_0");
  auto weights_of = primitive.attributes.find("WEIGHTS_0");
  if (joints_of == primitive.attributes.end() || weights_of == primitive.attributes.end())
    fail(what + ": a skinned primitive without JOINTS_0 and WEIGHTS_0");
  const std::vector<double> indices = accessor_values(joints_of->second, TINYGLTF_TYPE_VEC4,
                                                      Components::Indices, what + ", JOINTS_0");
  const std::vector<double> weights = accessor_values(
      weights_of->second, TINYGLTF_TYPE_VEC4, Components::FloatsOrNormalized, what + ", WEIGHTS_0");
  if (indices.size() != weights.size()) fail(what + ": JOINTS_0 and WEIGHTS_0 differ in count");
  std::vector<int> dominant;
  for (std::size_t v = 0; v < indices.size(); v += 4) {
    std::size_t best = v;
    for (std::size_t k = v + 1; k < v + 4; ++k) {
      if (weights[k] > weights[best]) best = k;
    }
    if (!(weights[best] > 0)) {
      dominant.push_back(-1);
      continue;
    }
    if (indices[best] >= static_cast<double>(joints.size()))
      fail(what + ": JOINTS_0 names joint " + std::to_string(static_cast<long>(indices[best])) +
           ", past its skin's " + std::to_string(joints.size()) + " joints");
    dominant.push_back(joints[static_cast<std::size_t>(indices[best])]);
  }
  return dominant;
}

std::map<int, std::vector<Eigen::Vector3d>> GltfModel::points_by_joint(
    const tinygltf::Node& node, const std::string& what) const {
  inverse_bind_matrices(node.skin, what);  // checks the skin and its joints
  std::map<int, std::vector<Eigen::Vector3d>> points_of;
  for (const tinygltf::Primitive& primitive :
       model_.meshes.at(static_cast<std::size_t>(node.mesh)).primitives) {
    const std::vector<Eigen::Vector3d> points = positions(primitive, what);
    if (points.empty()) continue;
    const std::vector<int> joints = dominant_joints(primitive, node.skin, what);
    if (joints.size() != points.size()) fail(what + ": JOINTS_0 and POSITION differ in count");
    for (std::size_t v = 0; v < points.size(); ++v) {
      if (joints[v] >= 0) points_of[joints[v]].push_back(points[v]);
    }
  }
  return points_of;
}

void GltfModel::substitute_sparse(const tinygltf::Accessor& accessor, std::size_t element_size,
                                  bool as_indices, const std::string& what,
                                  std::vector<double>& values) const {
  const auto& sparse = accessor.sparse;
  if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > accessor.count) {
    fail(what + ": sparse count " + std::to_string(sparse.count) + " is not in 1.." +
         std::to_string(accessor.count));
  }
  std::size_t count = static_cast<std::size_t>(sparse.count);
  std::size_t index_size =
      sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
      : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
      : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                               : 0;
  if (index_size == 0) fail(what + ": sparse indices must be unsigned byte, short or int");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    fail(what + ": negative sparse byte offset");
  const unsigned char* indices =
      view_bytes(sparse.indices.bufferView, sparse.indices.byteOffset, count * index_size, what);
  const unsigned char* replacements =
      view_bytes(sparse.values.bufferView, sparse.values.byteOffset, count * element_size, what);
  const std::size_t components = values.size() / accessor.count;
  const std::size_t component_size = element_size / components;
  for (std::size_t k = 0; k < count; ++k) {
    std::uint32_t i = 0;
    std::memcpy(&i, indices + k * index_size, index_size);  // little-endian: the low bytes
    if (i >= accessor.count)
      fail(what + ": sparse index " + std::to_string(i) + " is past the accessor's count");
    for (std::size_t c = 0; c < components; ++c) {
      values[i * components + c] = component(replacements + k * element_size + c * component_size,
                                             accessor.componentType, as_indices);
    }
  }
}

}  // namespace sinew
