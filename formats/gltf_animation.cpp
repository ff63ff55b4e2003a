#include "formats/gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tiny_gltf.h>  // Debian ships tinygltf compiled: no TINYGLTF_IMPLEMENTATION here

#include "formats/numbers.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

enum class Path { Translation, Rotation, Scale };
enum class Interpolation { Linear, Step, CubicSpline };

// One animated property of one node: key times (s) and values (3 or 4 per key; with
// CUBICSPLINE, in-tangent, value, out-tangent per key).
struct Curve {
  int node = 0;
  Path path = Path::Translation;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<double> times;
  std::vector<double> values;
  int width = 3;
};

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
    if (curves.empty()) fail("animation '" + chosen.name + "' moves no node");
    double start = curves.front().times.front(), end = curves.front().times.back();
    for (const Curve& curve : curves) {
      start = std::min(start, curve.times.front());
      end = std::max(end, curve.times.back());
    }
    auto count = static_cast<std::size_t>(std::floor((end - start) * sample_rate + 1e-9)) + 1;
    if (count > 10000000) fail("the animation is too long to sample at " + format_double(sample_rate) + " frames per second");
    for (std::size_t k = 0; k < count; ++k) {
      double t = start + static_cast<double>(k) / sample_rate;
      std::vector<JointPose> poses = rest;
      for (const Curve& curve : curves) apply(curve, t, poses[position_of[curve.node]]);
      clip.frames.push_back(std::move(poses));
    }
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
      curve.node = channel.target_node;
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

  // The curve's value at time `t` (s), set into `pose`. Before the first key and after the
  // last the curve holds its end values.
  void apply(const Curve& curve, double t, JointPose& pose) const {
    const std::vector<double>& T = curve.times;
    const int w = curve.width;
    const bool cubic = curve.interpolation == Interpolation::CubicSpline;
    // The value of key k: with CUBICSPLINE, the middle of its three elements.
    auto value = [&](std::size_t k, int part = 1) { return curve.values.data() + (cubic ? (3 * k + part) * w : k * w); };
    std::vector<double> out(value(0), value(0) + w);
    if (t >= T.back()) {
      out.assign(value(T.size() - 1), value(T.size() - 1) + w);
    } else if (t > T.front()) {
      std::size_t k = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
      double d = T[k + 1] - T[k], u = (t - T[k]) / d;
      switch (curve.interpolation) {
        case Interpolation::Step:
          out.assign(value(k), value(k) + w);
          break;
        case Interpolation::Linear:
          if (curve.path == Path::Rotation) {
            Eigen::Quaterniond q = quaternion(value(k), "a key").slerp(u, quaternion(value(k + 1), "a key"));
            out = {q.x(), q.y(), q.z(), q.w()};
          } else {
            for (int i = 0; i < w; ++i) out[i] = (1 - u) * value(k)[i] + u * value(k + 1)[i];
          }
          break;
        case Interpolation::CubicSpline: {
          // glTF's Hermite spline: p = h00·v_k + h10·d·b_k + h01·v_(k+1) + h11·d·a_(k+1).
          double u2 = u * u, u3 = u2 * u;
          double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
          for (int i = 0; i < w; ++i) {
            out[i] = h00 * value(k)[i] + h10 * d * value(k, 2)[i] + h01 * value(k + 1)[i] + h11 * d * value(k + 1, 0)[i];
          }
          break;
        }
      }
    }
    switch (curve.path) {
      case Path::Translation:
        pose.translation = Eigen::Vector3d(out.data());
        break;
      case Path::Rotation:
        pose.rotation = quaternion(out.data(), "node " + std::to_string(curve.node));
        break;
      case Path::Scale:
        pose.scale = Eigen::Vector3d(out.data());
        break;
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
