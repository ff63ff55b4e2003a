#include "formats/gltf_replay.h"

#include <cstring>
#include <sstream>

#include <tiny_gltf.h>

#include "lib/core/error.h"

namespace sinew {
namespace {

// Builds the model's single buffer: each call appends one accessor's data (4-byte aligned)
// with its buffer view, and returns the accessor's index.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  int add_floats(const std::vector<float>& values, int type, int components, int target = 0,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
    const int accessor = add_view(values.data(), values.size() * sizeof(float), target);
    tinygltf::Accessor& a = model_.accessors[accessor];
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = values.size() / components;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    return accessor;
  }

  int add_indices(const std::vector<std::uint32_t>& values) {
    const int accessor = add_view(values.data(), values.size() * sizeof(std::uint32_t),
                                  TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Accessor& a = model_.accessors[accessor];
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = values.size();
    return accessor;
  }

 private:
  int add_view(const void* data, std::size_t bytes, int target) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    while (buffer.size() % 4 != 0) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    buffer.resize(buffer.size() + bytes);
    std::memcpy(buffer.data() + view.byteOffset, data, bytes);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  tinygltf::Model& model_;
};

void check_mesh(const AnimatedMesh& mesh, std::size_t time_count) {
  if (mesh.X_WN.size() != time_count) {
    throw Error("mesh " + mesh.name + " has " + std::to_string(mesh.X_WN.size()) + " poses for " +
                std::to_string(time_count) + " times");
  }
  if (mesh.vertices.empty()) throw Error("mesh " + mesh.name + " has no vertices");
  for (const std::array<int, 3>& triangle : mesh.triangles) {
    for (int index : triangle) {
      if (index < 0 || index >= static_cast<int>(mesh.vertices.size())) {
        throw Error("mesh " + mesh.name + " has a triangle index out of range");
      }
    }
  }
}

// The mesh's geometry as a glTF mesh with its positions and indices; returns its index.
int add_mesh(tinygltf::Model& model, BufferBuilder& buffer, const AnimatedMesh& mesh) {
  std::vector<float> positions;
  std::vector<double> low(3, 1e300), high(3, -1e300);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int i = 0; i < 3; ++i) {
      const float value = static_cast<float>(v[i]);
      positions.push_back(value);
      low[i] = std::min<double>(low[i], value);
      high[i] = std::max<double>(high[i], value);
    }
  }
  std::vector<std::uint32_t> indices;
  for (const std::array<int, 3>& t : mesh.triangles)
    indices.insert(indices.end(), t.begin(), t.end());
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] =
      buffer.add_floats(positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, low, high);
  primitive.indices = buffer.add_indices(indices);
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = mesh.name;
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  return static_cast<int>(model.meshes.size()) - 1;
}

// One channel of `node` along `path`, sampled at the accessor `times`.
void add_channel(tinygltf::Animation& animation, int node, const std::string& path, int times,
                 int values) {
  tinygltf::AnimationSampler sampler;
  sampler.input = times;
  sampler.output = values;
  sampler.interpolation = "LINEAR";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
}

}  // namespace

std::string format_glb(const MeshAnimation& animation) {
  for (const AnimatedMesh& mesh : animation.meshes) check_mesh(mesh, animation.times.size());
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "sinew";
  BufferBuilder buffer(model);
  tinygltf::Material bone;
  bone.name = "bone";
  bone.pbrMetallicRoughness.baseColorFactor = {0.89, 0.85, 0.79, 1};
  bone.pbrMetallicRoughness.metallicFactor = 0;
  bone.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(bone);

  tinygltf::Scene scene;
  scene.name = animation.name;
  tinygltf::Animation motion;
  motion.name = animation.name;
  std::vector<float> times(animation.times.begin(), animation.times.end());
  const int time_accessor = times.empty() ? -1
                                          : buffer.add_floats(times, TINYGLTF_TYPE_SCALAR, 1, 0,
                                                              {times.front()}, {times.back()});
  for (const AnimatedMesh& mesh : animation.meshes) {
    tinygltf::Node node;
    node.name = mesh.name;
    node.mesh = add_mesh(model, buffer, mesh);
    std::vector<float> translations, rotations;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (const Eigen::Isometry3d& X : mesh.X_WN) {
      Eigen::Quaterniond q(X.linear());
      if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();  // the short way round between samples
      previous = q;
      for (int i = 0; i < 3; ++i) translations.push_back(static_cast<float>(X.translation()[i]));
      for (double c : {q.x(), q.y(), q.z(), q.w()}) rotations.push_back(static_cast<float>(c));
    }
    if (!mesh.X_WN
             .empty()) {  // the first pose also as the node's own, for viewers that do not play
      node.translation = {translations[0], translations[1], translations[2]};
      node.rotation = {rotations[0], rotations[1], rotations[2], rotations[3]};
    }
    model.nodes.push_back(node);
    const int index = static_cast<int>(model.nodes.size()) - 1;
    scene.nodes.push_back(index);
    if (time_accessor >= 0) {
      add_channel(motion, index, "translation", time_accessor,
                  buffer.add_floats(translations, TINYGLTF_TYPE_VEC3, 3));
      add_channel(motion, index, "rotation", time_accessor,
                  buffer.add_floats(rotations, TINYGLTF_TYPE_VEC4, 4));
    }
  }
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  if (!motion.channels.empty()) model.animations.push_back(motion);
  model.buffers[0].name = "replay";

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw Error("the glTF writer failed");
  return out.str();
}

MeshAnimation rig_mesh_animation(const Rig& rig, const std::vector<double>& times,
                                 const std::vector<std::vector<Eigen::Isometry3d>>& X_WB) {
  MeshAnimation animation;
  animation.name = rig.name;
  animation.times = times;
  for (std::size_t b = 0; b < rig.bodies.size(); ++b) {
    AnimatedMesh mesh;
    mesh.name = rig.bodies[b].name;
    mesh.vertices = rig.bodies[b].hull.vertices;
    mesh.triangles = rig.bodies[b].hull.triangles;
    for (const std::vector<Eigen::Isometry3d>& frame : X_WB) mesh.X_WN.push_back(frame.at(b));
    animation.meshes.push_back(std::move(mesh));
  }
  return animation;
}

}  // namespace sinew
