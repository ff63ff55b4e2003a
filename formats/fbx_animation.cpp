#include "formats/fbx_animation.h"

#include "lib/core/error.h"

#if SINEW_HAVE_ASSIMP
#include <cctype>
#include <map>

#include "formats/end_sites.h"
#include "formats/fbx_scene.h"
#include "formats/numbers.h"
#include "lib/motion/keyframe_curves.h"
#endif

namespace sinew {

#if SINEW_HAVE_ASSIMP

namespace {

class FbxReader {
 public:
  explicit FbxReader(const FbxScene& fbx)
      : path_(fbx.path()), scene_(fbx.scene()), units_per_metre_(fbx.units_per_metre()) {}

  SkeletonClip read(const std::string& animation, double sample_rate,
                    std::optional<double> tip_length) {
    if (!(sample_rate > 0)) fail("the sample rate must be positive");
    SkeletonClip clip;
    clip.source = path_;
    clip.frame_time = 1 / sample_rate;
    clip.units_per_metre = units_per_metre_;
    std::vector<JointPose> rest;
    add_nodes(scene_.mRootNode, -1, clip, rest);
    add_end_sites(tip_length, clip, rest);
    clip.rest = rest;
    clip.frames.push_back(rest);
    if (scene_.mNumAnimations == 0 && animation.empty()) {  // a skeleton without motion
      clip.warnings.push_back(Error({path_, 0}, kRestPoseOnly).describe());
      return clip;
    }
    const aiAnimation& chosen = pick_animation(animation);
    if (!(chosen.mTicksPerSecond > 0))
      fail("animation '" + std::string(chosen.mName.C_Str()) + "' gives no ticks per second");
    std::vector<KeyframeCurve> curves;
    for (unsigned c = 0; c < chosen.mNumChannels; ++c)
      add_curves(*chosen.mChannels[c], chosen.mTicksPerSecond, clip, curves);
    sample_curves(clip, curves);
    return clip;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw Error({path_, 0}, message); }

  const aiAnimation& pick_animation(const std::string& wanted) const {
    if (scene_.mNumAnimations == 0) fail("no animation '" + wanted + "': the file has none");
    if (wanted.empty()) return *scene_.mAnimations[0];
    std::optional<long long> index = parse_integer(wanted);
    if (index && *index >= 0 && *index < static_cast<long long>(scene_.mNumAnimations))
      return *scene_.mAnimations[*index];
    std::string names;
    for (unsigned i = 0; i < scene_.mNumAnimations; ++i) {
      const aiAnimation& animation = *scene_.mAnimations[i];
      if (wanted == animation.mName.C_Str()) return animation;
      names += (i ? ", " : "") + std::to_string(i) + " '" + animation.mName.C_Str() + "'";
    }
    fail("no animation '" + wanted + "'; the animations are: " + names);
  }

  void add_nodes(const aiNode* node, int parent, SkeletonClip& clip,
                 std::vector<JointPose>& rest) const {
    if (clip.joints.size() > 1000000) fail("more than a million nodes");
    const int index = static_cast<int>(clip.joints.size());
    std::string name = node->mName.length ? node->mName.C_Str() : "node" + std::to_string(index);
    if (clip.find_joint(name) >= 0) name += "#" + std::to_string(index);
    clip.joints.push_back({name, parent, false});
    aiVector3D scaling, position;
    aiQuaternion rotation;
    node->mTransformation.Decompose(scaling, rotation, position);
    JointPose pose;
    pose.translation = {position.x, position.y, position.z};
    pose.rotation = Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z).normalized();
    pose.scale = {scaling.x, scaling.y, scaling.z};
    if (!pose.translation.allFinite() || !pose.rotation.coeffs().allFinite() ||
        !pose.scale.allFinite()) {
      fail("node '" + name + "' has a transform that is not finite");
    }
    rest.push_back(pose);
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      add_nodes(node->mChildren[c], index, clip, rest);
  }

  // An End Site (formats/end_sites.h) for each leaf node that is a skin's bone (with
  // `tip_length`, each leaf node): from the vertices it weighs most, in its bind frame by the
  // bone's offset matrix; where no vertex follows it, on along the bone, from its parent's
  // joint through its own (FBX has no bone axis of its own: Maya's is +x, Blender's +y).
  void add_end_sites(std::optional<double> tip_length, SkeletonClip& clip,
                     std::vector<JointPose>& rest) const {
    const std::size_t joints = clip.joints.size();
    std::vector<bool> leaf(joints, true);
    for (const SkeletonJoint& joint : clip.joints) {
      if (joint.parent >= 0) leaf[static_cast<std::size_t>(joint.parent)] = false;
    }
    std::map<int, std::vector<Eigen::Vector3d>> bind_points;  // of the leaves that are bones
    for (unsigned m = 0; m < scene_.mNumMeshes; ++m) {
      const aiMesh& mesh = *scene_.mMeshes[m];
      const std::vector<int> bone_of = bone_of_vertices(mesh);
      std::vector<int> joint_of(mesh.mNumBones, -1);
      for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const int joint = clip.find_joint(mesh.mBones[b]->mName.C_Str());
        if (joint >= 0 && leaf[static_cast<std::size_t>(joint)]) {
          joint_of[b] = joint;
          bind_points[joint];  // a bone, with or without vertices
        }
      }
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const int b = bone_of[v];
        if (b < 0 || joint_of[b] < 0) continue;
        const aiVector3D& p = mesh.mVertices[v];
        bind_points[joint_of[b]].push_back(to_affine(mesh.mBones[b]->mOffsetMatrix) *
                                           Eigen::Vector3d(p.x, p.y, p.z));
      }
    }
    for (std::size_t j = 0; j < joints; ++j) {
      const auto bone = bind_points.find(static_cast<int>(j));
      if (!leaf[j] || (bone == bind_points.end() && !tip_length)) continue;
      const Eigen::Vector3d along = rest[j].rotation.inverse() * rest[j].translation;
      add_end_site(static_cast<int>(j),
                   bone == bind_points.end() ? std::vector<Eigen::Vector3d>() : bone->second,
                   tip_length, along.norm() > 0 ? along.normalized() : Eigen::Vector3d::UnitX(),
                   clip, rest);
    }
  }

  // A curve of `count` keys; keys at the same time keep the last value.
  template <class Key, class Values>
  void add_curve(const Key* keys, unsigned count, double ticks_per_second, int joint,
                 KeyframeCurve::Path path, Values values, const std::string& what,
                 std::vector<KeyframeCurve>& curves) const {
    if (count == 0) return;
    KeyframeCurve curve;
    curve.joint = joint;
    curve.path = path;
    curve.width = path == KeyframeCurve::Path::Rotation ? 4 : 3;
    for (unsigned k = 0; k < count; ++k) {
      double t = keys[k].mTime / ticks_per_second;
      std::vector<double> v = values(keys[k].mValue);
      for (double x : v) {
        if (!std::isfinite(x) || !std::isfinite(t)) fail(what + ": a key that is not finite");
      }
      if (!curve.times.empty() && t < curve.times.back()) fail(what + ": key times go back");
      if (!curve.times.empty() && t == curve.times.back()) {
        curve.values.resize(curve.values.size() - v.size());
        curve.times.pop_back();
      }
      curve.times.push_back(t);
      curve.values.insert(curve.values.end(), v.begin(), v.end());
    }
    curves.push_back(std::move(curve));
  }

  void add_curves(const aiNodeAnim& channel, double ticks_per_second, const SkeletonClip& clip,
                  std::vector<KeyframeCurve>& curves) const {
    std::string node = channel.mNodeName.C_Str();
    int joint = clip.find_joint(node);
    if (joint < 0) fail("an animation channel moves '" + node + "', which is no node of the scene");
    auto vector = [](const aiVector3D& v) { return std::vector<double>{v.x, v.y, v.z}; };
    auto quaternion = [this, &node](const aiQuaternion& q) {
      if (!(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w > 0))
        fail("'" + node + "': a rotation key is the zero quaternion");
      return std::vector<double>{q.x, q.y, q.z, q.w};
    };
    add_curve(channel.mPositionKeys, channel.mNumPositionKeys, ticks_per_second, joint,
              KeyframeCurve::Path::Translation, vector, "'" + node + "' translation", curves);
    add_curve(channel.mRotationKeys, channel.mNumRotationKeys, ticks_per_second, joint,
              KeyframeCurve::Path::Rotation, quaternion, "'" + node + "' rotation", curves);
    add_curve(channel.mScalingKeys, channel.mNumScalingKeys, ticks_per_second, joint,
              KeyframeCurve::Path::Scale, vector, "'" + node + "' scale", curves);
  }

  std::string path_;
  const aiScene& scene_;
  std::optional<double> units_per_metre_;
};

}  // namespace

bool can_read_fbx() { return true; }

SkeletonClip read_fbx_animation(const std::string& path, const std::string& animation,
                                double sample_rate, std::optional<double> tip_length) {
  const FbxScene fbx(path);
  return FbxReader(fbx).read(animation, sample_rate, tip_length);
}

#else

bool can_read_fbx() { return false; }

SkeletonClip read_fbx_animation(const std::string& path, const std::string&, double,
                                std::optional<double>) {
  throw Error(
      {path, 0},
      "this sinew was built without assimp, which it reads FBX with (install libassimp-dev)");
}

#endif

}  // namespace sinew
