#include "formats/gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tiny_gltf.h>  // Debian ships tinygltf compiled: no TINYGLTF_IMPLEMENTATION here

#include "formats/numbers.h"
#include "lib/motion/keyframe_curves.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

using Curve = KeyframeCurve;
using Path = KeyframeCurve::Path;
using Interpolation = KeyframeCurve::Interpolation;

class AnimationReader {
 public:
  AnimationReader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  SkeletonClip read(const std::string& animation, double sample_rate) {
    if (!(sample_rate > 0)) fail("the sample rate must be positive");
    const tinygltf::Animation& chosen = pick_animation(animation);
    SkeletonClip clip;
    clip.source = path_;
    clip.frame_time = 1 / sample_rate;
    std::vector<int> order = nodes_parents_first(clip);
    std::vector<JointPose> rest(order.size());
    std::vector<int> position_of(model_.nodes.size());
    for (std::size_t j = 0; j < order.size(); ++j) {
      position_of[order[j]] = static_cast<int>(j);
      rest[j] = rest_pose(order[j]);
    }
    std::vector<Curve> curves = read_curves(chosen);
    for (Curve& curve : curves) curve.joint = position_of[curve.joint];
    clip.frames.push_back(rest);
    sample_curves(clip, curves);
    return clip;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw Error({path_, 0}, message); }

  const tinygltf::Animation& pick_animation(const std::string& wanted) const {
    if (model_.animations.empty()) fail("no animations");
    if (wanted.empty()) return model_.animations.front();
    std::optional<long long> index = parse_integer(wanted);
    if (index && *index >= 0 && *index < static_cast<long long>(model_.animations.size())) {
      return model_.animations[static_cast<std::size_t>(*index)];
    }
    std::string names;
    for (std::size_t i = 0; i < model_.animations.size(); ++i) {
      const tinygltf::Animation& animation = model_.animations[i];
      if (animation.name == wanted) return animation;
      names += (i ? ", " : "") + std::to_string(i) + " '" + animation.name + "'";
    }
    fail("no animation '" + wanted + "'; the animations are: " + names);
  }

  // Every node, parents before children, with its name and parent filled into `clip`.
  std::vector<int> nodes_parents_first(SkeletonClip& clip) const {
    const int count = static_cast<int>(model_.nodes.size());
    std::vector<int> parent(count, -1);
    for (int i = 0; i < count; ++i) {
      for (int child : model_.nodes[i].children) {
        if (child < 0 || child >= count) fail("node " + std::to_string(i) + ": child " + std::to_string(child) + " does not exist");
        if (parent[child] >= 0 || child == i) fail("node " + std::to_string(child) + " has two parents or is its own parent");
        parent[child] = i;
      }
    }
    std::vector<int> order, position(count, -1);
    for (int root = 0; root < count; ++root) {
      if (parent[root] >= 0) continue;
      std::vector<int> stack{root};  // depth first, children in file order
      while (!stack.empty()) {
        int node = stack.back();
        stack.pop_back();
        position[node] = static_cast<int>(order.size());
        order.push_back(node);
        const std::vector<int>& children = model_.nodes[node].children;
        for (auto child = children.rbegin(); child != children.rend(); ++child) stack.push_back(*child);
      }
    }
    if (static_cast<int>(order.size()) != count) fail("the node hierarchy has a cycle");
    for (int node : order) {
      std::string name = model_.nodes[node].name.empty() ? "node" + std::to_string(node) : model_.nodes[node].name;
      if (clip.find_joint(name) >= 0) name += "#" + std::to_string(node);
      clip.joints.push_back({name, parent[node] < 0 ? -1 : position[parent[node]], false});
    }
    return order;
  }

  JointPose rest_pose(int index) const {
    const tinygltf::Node& node = model_.nodes[index];
    std::string what = "node " + std::to_string(index);
    auto numbers = [&](const std::vector<double>& values, std::size_t size, const char* name) {
      if (!values.empty() && values.size() != size) fail(what + ": " + name + " needs " + std::to_string(size) + " numbers");
      for (double v : values) {
        if (!std::isfinite(v)) fail(what + ": " + name + " is not finite");
      }
      return !values.empty();
    };
    JointPose pose;
    if (numbers(node.matrix, 16, "matrix")) {
      Eigen::Affine3d X;
      X.matrix() = Eigen::Map<const Eigen::Matrix4d>(node.matrix.data());  // column-major, as glTF
      Eigen::Matrix3d rotation, scaling;
      X.computeRotationScaling(&rotation, &scaling);
      pose.translation = X.translation();
      pose.rotation = Eigen::Quaterniond(rotation);
      pose.scale = scaling.diagonal();
      return pose;
    }
    if (numbers(node.translation, 3, "translation")) pose.translation = Eigen::Vector3d(node.translation.data());
    if (numbers(node.rotation, 4, "rotation")) pose.rotation = quaternion(node.rotation.data(), what);
    if (numbers(node.scale, 3, "scale")) pose.scale = Eigen::Vector3d(node.scale.data());
    return pose;
  }

  // glTF writes x, y, z, w.
  Eigen::Quaterniond quaternion(const double* xyzw, const std::string& what) const {
    Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
    if (!(q.norm() > 0)) fail(what + ": a rotation is the zero quaternion");
    return q.normalized();
  }

  std::vector<Curve> read_curves(const tinygltf::Animation& animation) const {
    std::vector<Curve> curves;
    for (std::size_t c = 0; c < animation.channels.size(); ++c) {
      const tinygltf::AnimationChannel& channel = animation.channels[c];
      std::string what = "animation '" + animation.name + "', channel " + std::to_string(c);
      if (channel.target_path == "weights") continue;  // morph targets: not skeletal motion
      Curve curve;
      if (channel.target_path == "translation") {
        curve.path = Path::Translation;
      } else if (channel.target_path == "rotation") {
        curve.path = Path::Rotation;
        curve.width = 4;
      } else if (channel.target_path == "scale") {
        curve.path = Path::Scale;
      } else {
        fail(what + ": unknown target path '" + channel.target_path + "'");
      }
      if (channel.target_node < 0 || channel.target_node >= static_cast<int>(model_.nodes.size())) {
        fail(what + ": its target node " + std::to_string(channel.target_node) + " does not exist");
      }
      curve.joint = channel.target_node;  // a node index until read() maps it
      if (channel.sampler < 0 || channel.sampler >= static_cast<int>(animation.samplers.size())) {
        fail(what + ": sampler " + std::to_string(channel.sampler) + " does not exist");
      }
      const tinygltf::AnimationSampler& sampler = animation.samplers[channel.sampler];
      if (sampler.interpolation == "LINEAR" || sampler.interpolation.empty()) {
        curve.interpolation = Interpolation::Linear;
      } else if (sampler.interpolation == "STEP") {
        curve.interpolation = Interpolation::Step;
      } else if (sampler.interpolation == "CUBICSPLINE") {
        curve.interpolation = Interpolation::CubicSpline;
      } else {
        fail(what + ": unknown interpolation '" + sampler.interpolation + "'");
      }
      curve.times = accessor_values(sampler.input, TINYGLTF_TYPE_SCALAR, what + ", input");
      if (curve.times.empty()) fail(what + ": no key times");
      for (std::size_t k = 1; k < curve.times.size(); ++k) {
        if (!(curve.times[k] > curve.times[k - 1])) fail(what + ": key times must increase");
      }
      int type = curve.width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
      curve.values = accessor_values(sampler.output, type, what + ", output");
      std::size_t per_key = (curve.interpolation == Interpolation::CubicSpline ? 3 : 1) * curve.width;
      if (curve.values.size() != per_key * curve.times.size()) {
        fail(what + ": " + std::to_string(curve.values.size() / curve.width) + " output values for " +
             std::to_string(curve.times.size()) + " keys");
      }
      if (curve.path == Path::Rotation) {
        for (std::size_t k = 0; k < curve.times.size(); ++k) {
          quaternion(curve.values.data() + (per_key / 4 == 3 ? 3 * k + 1 : k) * 4, what + ", key " + std::to_string(k));
        }
      }
      curves.push_back(std::move(curve));
    }
    return curves;
  }

  // The numbers of accessor `index` of `type`: float, or for VEC4 rotations normalized
  // integers too. Sparse accessors are not read.
  std::vector<double> accessor_values(int index, int type, const std::string& what) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size())) fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& accessor = model_.accessors[index];
    if (accessor.sparse.isSparse) fail(what + ": sparse accessors are not read");
    if (accessor.type != type) fail(what + ": accessor " + std::to_string(index) + " has the wrong type");
    const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
    bool is_float = accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    bool normalized_rotation = type == TINYGLTF_TYPE_VEC4 && accessor.normalized && size > 0 && size <= 2;
    if (!is_float && !normalized_rotation) fail(what + ": accessor " + std::to_string(index) + " is neither float nor a normalized integer rotation");
    if (accessor.bufferView < 0 || accessor.bufferView >= static_cast<int>(model_.bufferViews.size())) {
      fail(what + ": accessor " + std::to_string(index) + " has no buffer view");
    }
    const tinygltf::BufferView& view = model_.bufferViews[accessor.bufferView];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size())) fail(what + ": its buffer does not exist");
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    const std::size_t element = static_cast<std::size_t>(components * size);
    const std::size_t stride = view.byteStride ? view.byteStride : element;
    const std::size_t needed = accessor.count == 0 ? 0 : stride * (accessor.count - 1) + element;
    if (stride < element || view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset ||
        accessor.byteOffset > view.byteLength || needed > view.byteLength - accessor.byteOffset) {
      fail(what + ": accessor " + std::to_string(index) + " reaches past the end of its buffer");
    }
    const unsigned char* bytes = data.data() + view.byteOffset + accessor.byteOffset;
    std::vector<double> values;
    values.reserve(accessor.count * components);
    for (std::size_t i = 0; i < accessor.count; ++i) {
      for (int k = 0; k < components; ++k) {
        double value = component(bytes + i * stride + k * size, accessor.componentType);
        if (!std::isfinite(value)) fail(what + ": accessor " + std::to_string(index) + " holds a value that is not finite");
        values.push_back(value);
      }
    }
    return values;
  }

  // One little-endian component; normalized integers as the specification maps them.
  static double component(const unsigned char* bytes, int type) {
    switch (type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, bytes, sizeof v);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        int8_t v;
        std::memcpy(&v, bytes, sizeof v);
        return std::max(v / 127.0, -1.0);
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return bytes[0] / 255.0;
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, bytes, sizeof v);
        return std::max(v / 32767.0, -1.0);
      }
      default: {
        uint16_t v;
        std::memcpy(&v, bytes, sizeof v);
        return v / 65535.0;
      }
    }
  }

  std::string path_;
  const tinygltf::Model& model_;
};

}  // namespace

SkeletonClip read_gltf_animation(const std::string& path, const std::string& animation, double sample_rate) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  std::string extension = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  bool loaded = extension == ".glb" ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                    : loader.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    throw Error({path, 0}, "not a readable glTF file: " + (error.empty() ? std::string("unknown error") : error));
  }
  return AnimationReader(path, model).read(animation, sample_rate);
}

}  // namespace sinew
