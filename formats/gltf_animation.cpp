#include "formats/gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <optional>

#include "formats/end_sites.h"
#include "formats/gltf_model.h"
#include "formats/numbers.h"
#include "formats/xr_hand_joints.h"
#include "lib/core/error.h"
#include "lib/motion/keyframe_curves.h"

namespace sinew {
namespace {

using Curve = KeyframeCurve;
using Path = KeyframeCurve::Path;
using Interpolation = KeyframeCurve::Interpolation;

class AnimationReader {
 public:
  explicit AnimationReader(const GltfModel& gltf) : gltf_(gltf), model_(gltf.model()) {}

  SkeletonClip read(const std::string& animation, double sample_rate,
                    std::optional<double> tip_length) {
    if (!(sample_rate > 0)) fail("the sample rate must be positive");
    SkeletonClip clip;
    clip.source = gltf_.file_name();
    clip.frame_time = 1 / sample_rate;
    hang_nodes(clip);
    std::vector<int> order = nodes_parents_first(clip);
    std::vector<JointPose> rest(order.size());
    std::vector<int> position_of(model_.nodes.size());
    for (std::size_t j = 0; j < order.size(); ++j) {
      position_of[order[j]] = static_cast<int>(j);
      rest[j] = rehung_[order[j]] ? pose_of(*rehung_[order[j]]) : rest_pose(order[j]);
    }
    add_end_sites(order, tip_length, clip, rest);
    clip.rest = rest;
    clip.frames.push_back(rest);
    if (model_.animations.empty() && animation.empty()) {  // a skeleton without motion
      clip.warnings.push_back(Error({clip.source, 0}, kRestPoseOnly).describe());
      return clip;
    }
    std::vector<Curve> curves = read_curves(pick_animation(animation));
    for (Curve& curve : curves) curve.joint = position_of[curve.joint];
    sample_curves(clip, curves);
    return clip;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { gltf_.fail(message); }

  const tinygltf::Animation& pick_animation(const std::string& wanted) const {
    if (model_.animations.empty()) fail("no animation '" + wanted + "': the file has none");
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

  // Each node's parent and children: the file's, but for a WebXR hand whose joints hang flat
  // from one node (formats/xr_hand_joints.h), without an animation in that frame: its joints
  // then hang as their names say, each at its rest pose in its new parent's frame (rehung_).
  void hang_nodes(SkeletonClip& clip) {
    parent_ = gltf_.node_parents();
    const std::size_t count = model_.nodes.size();
    rehung_.assign(count, std::nullopt);
    std::vector<std::string> names;
    for (const tinygltf::Node& node : model_.nodes) names.push_back(node.name);
    const std::optional<std::vector<int>> hand =
        model_.animations.empty() ? xr_hand_parents(names, parent_) : std::nullopt;
    if (hand) {
      std::vector<std::optional<Eigen::Affine3d>> world(count);  // in the file's hierarchy
      std::function<Eigen::Affine3d(int)> world_of = [&](int n) {
        if (!world[n])
          world[n] = (parent_[n] < 0 ? Eigen::Affine3d::Identity() : world_of(parent_[n])) *
                     affine_of(rest_pose(n));
        return *world[n];
      };
      for (std::size_t n = 0; n < count; ++n) {
        const int to = (*hand)[n];
        if (to != parent_[n]) rehung_[n] = world_of(to).inverse() * world_of(static_cast<int>(n));
      }
      clip.warnings.push_back(
          Error({clip.source, 0},
                "warning: the hand's joints hang flat from one node: they are hung as their "
                "WebXR names say (wrist, thumb-metacarpal, ..., pinky-finger-tip)")
              .describe());
      parent_ = *hand;
    }
    children_.assign(count, {});
    for (std::size_t p = 0; p < count; ++p) {  // the file's order, then the re-hung in theirs
      for (int child : model_.nodes[p].children) {
        if (parent_[child] == static_cast<int>(p)) children_[p].push_back(child);
      }
    }
    for (std::size_t n = 0; n < count; ++n) {
      if (rehung_[n]) children_[parent_[n]].push_back(static_cast<int>(n));
    }
  }

  static Eigen::Affine3d affine_of(const JointPose& pose) {
    Eigen::Affine3d X = Eigen::Affine3d::Identity();
    X.translate(pose.translation);
    X.rotate(pose.rotation);
    X.scale(pose.scale);
    return X;
  }

  static JointPose pose_of(const Eigen::Affine3d& X) {
    Eigen::Matrix3d rotation, scaling;
    X.computeRotationScaling(&rotation, &scaling);
    JointPose pose;
    pose.translation = X.translation();
    pose.rotation = Eigen::Quaterniond(rotation);
    pose.scale = scaling.diagonal();
    return pose;
  }

  // Every node, parents before children, with its name and parent filled into `clip`.
  std::vector<int> nodes_parents_first(SkeletonClip& clip) const {
    const int count = static_cast<int>(model_.nodes.size());
    const std::vector<int>& parent = parent_;
    std::vector<int> order, position(count, -1);
    for (int root = 0; root < count; ++root) {
      if (parent[root] >= 0) continue;
      std::vector<int> stack{root};  // depth first, children in file order
      while (!stack.empty()) {
        int node = stack.back();
        stack.pop_back();
        position[node] = static_cast<int>(order.size());
        order.push_back(node);
        const std::vector<int>& children = children_[node];
        for (auto child = children.rbegin(); child != children.rend(); ++child)
          stack.push_back(*child);
      }
    }
    for (int node : order) {
      std::string name =
          model_.nodes[node].name.empty() ? "node" + std::to_string(node) : model_.nodes[node].name;
      if (clip.find_joint(name) >= 0) name += "#" + std::to_string(node);
      clip.joints.push_back({name, parent[node] < 0 ? -1 : position[parent[node]], false});
    }
    return order;
  }

  // An End Site (formats/end_sites.h) for each leaf node whose bone goes on past it: a skin's
  // joint without a child, or with `tip_length` every leaf, along its +y axis (glTF exporters'
  // bone axis) where no vertex follows it.
  void add_end_sites(const std::vector<int>& order, std::optional<double> tip_length,
                     SkeletonClip& clip, std::vector<JointPose>& rest) const {
    std::map<int, std::vector<Eigen::Vector3d>> bind_points = skin_points_of_leaves();
    for (std::size_t j = 0, joints = order.size(); j < joints; ++j) {
      const int node = order[j];
      if (!children_[node].empty()) continue;
      add_end_site(static_cast<int>(j), bind_points[node], tip_length, Eigen::Vector3d::UnitY(),
                   clip, rest);
    }
  }

  // The bind-frame points of each skin joint that is a leaf node: the vertices whose largest
  // weight is its, by its inverse bind matrix.
  std::map<int, std::vector<Eigen::Vector3d>> skin_points_of_leaves() const {
    std::map<int, std::vector<Eigen::Vector3d>> points_of;
    for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
      const tinygltf::Node& node = model_.nodes[n];
      if (node.skin < 0 || node.mesh < 0 || node.mesh >= static_cast<int>(model_.meshes.size()))
        continue;
      const std::string what = "node " + std::to_string(n);
      const std::vector<Eigen::Matrix4d> inverse_bind =
          gltf_.inverse_bind_matrices(node.skin, what);  // checks the skin and its joints first
      const std::vector<int>& joints = model_.skins[static_cast<std::size_t>(node.skin)].joints;
      std::map<int, std::vector<Eigen::Vector3d>> by_joint = gltf_.points_by_joint(node, what);
      for (std::size_t k = 0; k < joints.size(); ++k) {
        const int joint = joints[k];
        if (!children_[joint].empty()) continue;
        for (const Eigen::Vector3d& p : by_joint[joint])
          points_of[joint].push_back((inverse_bind[k] * p.homogeneous()).head<3>());
        by_joint.erase(joint);  // a joint listed twice is one bone
      }
    }
    return points_of;
  }

  JointPose rest_pose(int index) const {
    const tinygltf::Node& node = model_.nodes[index];
    std::string what = "node " + std::to_string(index);
    auto numbers = [&](const std::vector<double>& values, std::size_t size, const char* name) {
      return gltf_.node_property(values, size, name, what);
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
    if (numbers(node.translation, 3, "translation"))
      pose.translation = Eigen::Vector3d(node.translation.data());
    if (numbers(node.rotation, 4, "rotation"))
      pose.rotation = quaternion(node.rotation.data(), what);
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
      curve.times = gltf_.accessor_values(sampler.input, TINYGLTF_TYPE_SCALAR, Components::Floats,
                                          what + ", input");
      if (curve.times.empty()) fail(what + ": no key times");
      for (std::size_t k = 1; k < curve.times.size(); ++k) {
        if (!(curve.times[k] > curve.times[k - 1])) fail(what + ": key times must increase");
      }
      int type = curve.width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
      // Rotations may be normalized integers (the specification allows it for VEC4 outputs).
      curve.values = gltf_.accessor_values(
          sampler.output, type,
          curve.path == Path::Rotation ? Components::FloatsOrNormalized : Components::Floats,
          what + ", output");
      std::size_t per_key =
          (curve.interpolation == Interpolation::CubicSpline ? 3 : 1) * curve.width;
      if (curve.values.size() != per_key * curve.times.size()) {
        fail(what + ": " + std::to_string(curve.values.size() / curve.width) +
             " output values for " + std::to_string(curve.times.size()) + " keys");
      }
      if (curve.path == Path::Rotation) {
        for (std::size_t k = 0; k < curve.times.size(); ++k) {
          quaternion(curve.values.data() + (per_key / 4 == 3 ? 3 * k + 1 : k) * 4,
                     what + ", key " + std::to_string(k));
        }
      }
      curves.push_back(std::move(curve));
    }
    return curves;
  }

  const GltfModel& gltf_;
  const tinygltf::Model& model_;
  std::vector<int> parent_;                             // per node (hang_nodes)
  std::vector<std::vector<int>> children_;              // per node
  std::vector<std::optional<Eigen::Affine3d>> rehung_;  // a re-hung node's rest, in its parent
};

}  // namespace

SkeletonClip read_gltf_animation(const std::string& path, const std::string& animation,
                                 double sample_rate, std::optional<double> tip_length) {
  return AnimationReader(GltfModel::read_file(path)).read(animation, sample_rate, tip_length);
}

}  // namespace sinew
