#include "formats/fbx_animation.h"

#include "lib/core/error.h"

#if SINEW_HAVE_ASSIMP
#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <assimp/config.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "formats/nesting_depth.h"
#include "formats/numbers.h"
#include "formats/text_file.h"
#include "lib/core/input_file.h"
#include "lib/motion/keyframe_curves.h"
#endif

namespace sinew {

#if SINEW_HAVE_ASSIMP

namespace {

class FbxReader {
 public:
  FbxReader(const std::string& path, const aiScene& scene) : path_(path), scene_(scene) {}

  SkeletonClip read(const std::string& animation, double sample_rate) {
    if (!(sample_rate > 0)) fail("the sample rate must be positive");
    const aiAnimation& chosen = pick_animation(animation);
    SkeletonClip clip;
    clip.source = path_;
    clip.frame_time = 1 / sample_rate;
    clip.units_per_metre = declared_units_per_metre();
    std::vector<JointPose> rest;
    add_nodes(scene_.mRootNode, -1, clip, rest);
    clip.rest = rest;
    clip.frames.push_back(rest);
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
    if (scene_.mNumAnimations == 0) fail("no animations");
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

  // FBX's UnitScaleFactor is centimetres per file unit.
  std::optional<double> declared_units_per_metre() const {
    if (!scene_.mMetaData) return std::nullopt;
    float as_float = 0;
    double factor = 0;
    if (scene_.mMetaData->Get("UnitScaleFactor", as_float)) {
      factor = as_float;
    } else if (!scene_.mMetaData->Get("UnitScaleFactor", factor)) {
      return std::nullopt;
    }
    if (!(factor > 0) || !std::isfinite(factor))
      fail("UnitScaleFactor " + format_double(factor) + " is not a length unit");
    return 100 / factor;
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
};

// Fails where `parents` (per object, its parents and the lines that connect them) make an object
// its own ancestor, or an ancestor chain longer than kMaxNesting: walked without recursion, each
// object's depth (its longest chain of parents) found once.
void check_connection_depth(
    const std::string& path,
    const std::map<std::string, std::vector<std::pair<std::string, int>>>& parents) {
  std::map<std::string, int> depth;  // -1: on the path being walked
  for (const auto& start : parents) {
    if (depth.count(start.first)) continue;
    std::vector<std::pair<std::string, std::size_t>> path_down{{start.first, 0}};
    depth[start.first] = -1;
    while (!path_down.empty()) {
      auto& [object, next] = path_down.back();
      const auto found = parents.find(object);
      if (found != parents.end() && next < found->second.size()) {
        const auto [parent, line] = found->second[next++];
        const auto known = depth.find(parent);
        if (known != depth.end() && known->second < 0) {
          throw Error({path, line}, "the connections make object " + parent + " its own ancestor");
        }
        if (known == depth.end()) {
          depth[parent] = -1;
          path_down.emplace_back(parent, 0);
          if (static_cast<int>(path_down.size()) > kMaxNesting) {
            throw Error({path, line}, "the connections nest objects deeper than " +
                                          std::to_string(kMaxNesting) + " levels");
          }
        }
        continue;
      }
      int deepest = 0;
      if (found != parents.end()) {
        for (const auto& [parent, line] : found->second)
          deepest = std::max(deepest, depth[parent] + 1);
      }
      if (deepest > kMaxNesting) {
        throw Error(
            {path, found->second.front().second},
            "the connections nest objects deeper than " + std::to_string(kMaxNesting) + " levels");
      }
      depth[object] = deepest;
      path_down.pop_back();
    }
  }
}

// Whether a property of `type` on a Model makes assimp 5.2 abort: it copies a model's properties
// that it did not read into the node's metadata, and ai_asserts (an abort in Debian's build) on
// those of a type its metadata cannot hold (found by fuzz/fbx_animation.cpp).
bool aborts_assimp_on_a_model(const std::string& type) {
  return type == "KTime" || type == "ColorAndAlpha";
}

// An ASCII FBX nested deeper than assimp's recursive parser can take, with numbers that are not
// finite (nan, inf), which that parser reads as 0, or with a Model property of a type that
// makes assimp abort: found here first, at their line. A binary FBX's numbers reach the reader as
// they are (and its model properties are not checked).
void check_ascii_fbx(const std::string& path) {
  const std::string text = read_text_file(path);
  if (text.rfind("Kaydara FBX Binary", 0) == 0) return;
  int line = 1, depth = 0;
  bool quoted = false, comment = false;
  std::string word, quote;
  // The keys of the open scopes ("Objects", "Model", "Properties70"), and the element being
  // read: its key ("P"), the line it starts on and its quoted values.
  std::vector<std::string> scopes;
  std::string key;
  int key_line = 0;
  std::vector<std::string> strings, words;
  // The models (their ids), and their parents by the connections ("C: "OO", child, parent",
  // with the line): assimp's converter walks the models' tree recursively, so a cycle in it (a
  // model its own ancestor) or a chain of more than kMaxNesting models overflows its stack.
  std::set<std::string> models;
  std::vector<std::tuple<std::string, std::string, int>> connections;
  auto check_element = [&] {
    const std::size_t n = scopes.size();
    if ((key == "P" || key == "Property") && strings.size() >= 2 && n >= 2 &&
        (scopes[n - 1] == "Properties70" || scopes[n - 1] == "Properties60") &&
        scopes[n - 2] == "Model" && aborts_assimp_on_a_model(strings[1])) {
      throw Error({path, key_line}, "model property '" + strings[0] + "' is of type " + strings[1] +
                                        ", which assimp 5.2 cannot read on a model");
    }
    if (key == "Model" && n >= 1 && scopes[n - 1] == "Objects" && !words.empty())
      models.insert(words[0]);
    if (key == "C" && n >= 1 && scopes[n - 1] == "Connections" && !strings.empty() &&
        strings[0] == "OO" && words.size() >= 2) {
      connections.emplace_back(words[0], words[1], key_line);
    }
    key.clear();
    strings.clear();
    words.clear();
  };
  auto check_word = [&] {
    std::string lower;
    for (char c : word) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!word.empty()) words.push_back(word);
    word.clear();
    if (!lower.empty() && (lower[0] == '-' || lower[0] == '+')) lower.erase(0, 1);
    if (lower == "nan" || lower == "inf" || lower == "infinity" ||
        lower.find("#inf") != std::string::npos || lower.find("#qnan") != std::string::npos ||
        lower.find("#ind") != std::string::npos) {
      throw Error({path, line}, "'" + lower + "' is not a finite number");
    }
  };
  for (const char c : text) {
    if (c == '\n') {
      check_word();
      ++line;
      comment = quoted = false;
      continue;
    }
    if (comment) continue;
    if (quoted && c != '"') {
      quote += c;
      continue;
    }
    if (c == '"') {
      if (quoted) strings.push_back(quote);
      quote.clear();
      quoted = !quoted;
    } else if (c == ';' || std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == ':' ||
               c == '{' || c == '}' || c == '*') {
      if (c == ':' && !word.empty()) {  // a key: the element before it ends
        const std::string next = word;
        check_element();
        key = next;
        key_line = line;
        word.clear();
      }
      check_word();
      comment = c == ';';
      if (c == '{' || c == '}') {
        const std::string scope = key;
        check_element();
        if (c == '{') {
          if (++depth > kMaxNesting) fail_nesting(path, line);  // assimp's parser recurses
          scopes.push_back(scope);
        } else {
          --depth;
          if (!scopes.empty()) scopes.pop_back();
        }
      }
    } else {
      word += c;
    }
  }
  check_word();
  check_element();
  std::map<std::string, std::vector<std::pair<std::string, int>>> parents;
  for (const auto& [child, parent, at] : connections) {
    if (models.count(child) && models.count(parent)) parents[child].emplace_back(parent, at);
  }
  check_connection_depth(path, parents);
}

}  // namespace

bool can_read_fbx() { return true; }

SkeletonClip read_fbx_animation(const std::string& path, const std::string& animation,
                                double sample_rate) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS,
                           false);  // fold pivots into the nodes
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, true);
  check_input_file(path);
  check_ascii_fbx(path);
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene || !scene->mRootNode) {
    std::string error = importer.GetErrorString();
    throw Error({path, 0}, "not a readable FBX file: " +
                               (error.empty() ? std::string("unknown error") : error));
  }
  return FbxReader(path, *scene).read(animation, sample_rate);
}

#else

bool can_read_fbx() { return false; }

SkeletonClip read_fbx_animation(const std::string& path, const std::string&, double) {
  throw Error(
      {path, 0},
      "this sinew was built without assimp, which it reads FBX with (install libassimp-dev)");
}

#endif

}  // namespace sinew
