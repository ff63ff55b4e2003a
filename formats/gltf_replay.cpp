#include "formats/gltf_replay.h"

#include <cmath>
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

void check_mesh(const AnimatedMesh& mesh, std::size_t time_count, int index) {
  if (mesh.parent >= index) throw Error("mesh " + mesh.name + " hangs from a later mesh");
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
  primitive.material = static_cast<int>(mesh.kind);  // the materials' order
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
  for (std::size_t i = 0; i < animation.meshes.size(); ++i)
    check_mesh(animation.meshes[i], animation.times.size(), static_cast<int>(i));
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
  tinygltf::Material ghost;  // the captured pose, seen through
  ghost.name = "capture";
  ghost.pbrMetallicRoughness.baseColorFactor = {0.25, 0.65, 1, 0.35};
  ghost.pbrMetallicRoughness.metallicFactor = 0;
  ghost.alphaMode = "BLEND";
  ghost.doubleSided = true;
  model.materials.push_back(ghost);
  tinygltf::Material object;  // a grasp's object
  object.name = "object";
  object.pbrMetallicRoughness.baseColorFactor = {0.85, 0.45, 0.2, 1};
  object.pbrMetallicRoughness.metallicFactor = 0;
  object.pbrMetallicRoughness.roughnessFactor = 0.6;
  model.materials.push_back(object);

  tinygltf::Scene scene;
  scene.name = animation.name;
  tinygltf::Animation motion;
  motion.name = animation.name;
  std::vector<float> times(animation.times.begin(), animation.times.end());
  const int time_accessor = times.empty() ? -1
                                          : buffer.add_floats(times, TINYGLTF_TYPE_SCALAR, 1, 0,
                                                              {times.front()}, {times.back()});
  tinygltf::Skin skin;
  std::vector<float> inverse_binds;
  for (const AnimatedMesh& mesh : animation.meshes) {
    tinygltf::Node node;
    node.name = mesh.name;
    node.mesh = add_mesh(model, buffer, mesh);
    std::vector<float> translations, rotations;
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (std::size_t t = 0; t < mesh.X_WN.size(); ++t) {
      // In the parent's frame at the same time.
      const Eigen::Isometry3d X =
          mesh.parent < 0
              ? mesh.X_WN[t]
              : animation.meshes[static_cast<std::size_t>(mesh.parent)].X_WN[t].inverse() *
                    mesh.X_WN[t];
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
    if (mesh.parent < 0) {
      scene.nodes.push_back(index);
    } else {
      model.nodes[static_cast<std::size_t>(mesh.parent)].children.push_back(index);
    }
    if (mesh.kind == AnimatedMesh::Kind::Joint && !mesh.X_WN.empty()) {
      skin.joints.push_back(index);
      const Eigen::Matrix4d inverse_bind = mesh.X_WN.front().inverse().matrix();
      for (int k = 0; k < 16; ++k) inverse_binds.push_back(static_cast<float>(inverse_bind(k)));
    }
    if (time_accessor >= 0) {
      add_channel(motion, index, "translation", time_accessor,
                  buffer.add_floats(translations, TINYGLTF_TYPE_VEC3, 3));
      add_channel(motion, index, "rotation", time_accessor,
                  buffer.add_floats(rotations, TINYGLTF_TYPE_VEC4, 4));
    }
  }
  if (!skin.joints.empty()) {  // the skeleton, bound at the first poses (column-major matrices)
    skin.name = animation.name;
    skin.skeleton = skin.joints.front();
    skin.inverseBindMatrices = buffer.add_floats(inverse_binds, TINYGLTF_TYPE_MAT4, 16);
    model.skins.push_back(skin);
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
    if (const Joint* joint = rig.joint_to(mesh.name)) {
      for (std::size_t p = 0; p < b; ++p) {
        if (rig.bodies[p].name == joint->parent) mesh.parent = static_cast<int>(p);
      }
    }
    animation.meshes.push_back(std::move(mesh));
  }
  return animation;
}

void add_capture_ghost(MeshAnimation& animation, const Motion& capture) {
  if (capture.frames.empty() || animation.times.empty()) return;
  constexpr double kHalfWidth = 0.001;  // m
  const MotionFrame& first = capture.frames.front();
  for (std::size_t c = 0; c < first.chains.size(); ++c) {
    for (std::size_t k = 0; k < first.chains[c].vectors.size(); ++k) {
      AnimatedMesh bone;
      bone.name = "capture." + std::to_string(first.chains[c].id) + "." + std::to_string(k);
      bone.kind = AnimatedMesh::Kind::Ghost;
      const double length = first.chains[c].vectors[k].coords.norm();
      for (double y : {0.0, length}) {
        for (int corner = 0; corner < 4; ++corner)
          bone.vertices.emplace_back(corner & 1 ? kHalfWidth : -kHalfWidth, y,
                                     corner & 2 ? kHalfWidth : -kHalfWidth);
      }
      // The prism's six faces, counter-clockwise seen from outside.
      bone.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                        {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
      for (std::size_t t = 0; t < animation.times.size(); ++t) {
        const MotionFrame& frame = capture.frames[std::min(t, capture.frames.size() - 1)];
        const PoseVector& vector = frame.chains.at(c).vectors.at(k);
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() = vector.pos;
        X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), vector.coords)
                         .toRotationMatrix();
        bone.X_WN.push_back(X);
      }
      animation.meshes.push_back(std::move(bone));
    }
  }
}

namespace {

// A latitude-longitude sphere of unit radius (poles and rings of `segments`), its triangles
// counter-clockwise seen from outside; a capsule's halves moved apart by ±`half_length` along z.
void add_round_shape(AnimatedMesh& mesh, const Eigen::Isometry3d& X_OG,
                     const Eigen::Vector3d& radii, double half_length) {
  constexpr int kRings = 8, kSegments = 16;
  const double pi = 3.14159265358979323846;
  const int first = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i <= kRings; ++i) {
    const double polar = pi * i / kRings;
    for (int j = 0; j < kSegments; ++j) {
      const double azimuth = 2 * pi * j / kSegments;
      Eigen::Vector3d p(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                        std::cos(polar));
      p = p.cwiseProduct(radii);
      p.z() += i <= kRings / 2 ? half_length : -half_length;
      mesh.vertices.push_back(X_OG * p);
    }
  }
  for (int i = 0; i < kRings; ++i) {
    for (int j = 0; j < kSegments; ++j) {
      const int a = first + i * kSegments + j, b = first + i * kSegments + (j + 1) % kSegments;
      const int c = a + kSegments, d = b + kSegments;
      mesh.triangles.push_back({a, c, d});
      mesh.triangles.push_back({a, d, b});
    }
  }
}

// Contact shape `geom` (in its body's frame) into `mesh`: a mesh's hull, a box, or a round shape
// (sphere, ellipsoid, capsule; a cylinder as a capsule's middle). A plane is left out.
void add_contact_shape(AnimatedMesh& mesh, const ContactGeom& geom) {
  using Shape = ContactGeom::Shape;
  const Eigen::Vector3d& s = geom.size;
  const int first = static_cast<int>(mesh.vertices.size());
  switch (geom.shape) {
    case Shape::Mesh:
      for (const Eigen::Vector3d& v : geom.mesh.vertices) mesh.vertices.push_back(geom.X_BG * v);
      for (const std::array<int, 3>& t : geom.mesh.triangles)
        mesh.triangles.push_back({first + t[0], first + t[1], first + t[2]});
      break;
    case Shape::Box:
      for (int corner = 0; corner < 8; ++corner) {
        mesh.vertices.push_back(geom.X_BG * Eigen::Vector3d(corner & 1 ? s[0] : -s[0],
                                                            corner & 2 ? s[1] : -s[1],
                                                            corner & 4 ? s[2] : -s[2]));
      }
      for (const std::array<int, 3>& t : std::vector<std::array<int, 3>>{{0, 2, 3},
                                                                         {0, 3, 1},
                                                                         {4, 5, 7},
                                                                         {4, 7, 6},
                                                                         {0, 1, 5},
                                                                         {0, 5, 4},
                                                                         {2, 6, 7},
                                                                         {2, 7, 3},
                                                                         {0, 4, 6},
                                                                         {0, 6, 2},
                                                                         {1, 3, 7},
                                                                         {1, 7, 5}})
        mesh.triangles.push_back({first + t[0], first + t[1], first + t[2]});
      break;
    case Shape::Sphere:
      add_round_shape(mesh, geom.X_BG, Eigen::Vector3d::Constant(s[0]), 0);
      break;
    case Shape::Ellipsoid:
      add_round_shape(mesh, geom.X_BG, s, 0);
      break;
    case Shape::Capsule:
    case Shape::Cylinder:
      add_round_shape(mesh, geom.X_BG, Eigen::Vector3d::Constant(s[0]), s[1]);
      break;
    case Shape::Plane:
      break;
  }
}

}  // namespace

void add_object(MeshAnimation& animation, const Rig& rig,
                const std::vector<Eigen::Isometry3d>& X_WO,
                const std::vector<Eigen::Isometry3d>& captured) {
  if (!rig.object || X_WO.empty()) return;
  AnimatedMesh object;
  object.name = rig.object->name;
  object.kind = AnimatedMesh::Kind::Object;
  for (const ContactGeom& geom : rig.contacts) {
    if (geom.body == rig.object->name) add_contact_shape(object, geom);
  }
  if (object.vertices.empty()) return;
  for (std::size_t t = 0; t < animation.times.size(); ++t)
    object.X_WN.push_back(X_WO[std::min(t, X_WO.size() - 1)]);
  if (!captured.empty()) {
    AnimatedMesh ghost = object;
    ghost.name = "capture." + object.name;
    ghost.kind = AnimatedMesh::Kind::Ghost;
    for (std::size_t t = 0; t < animation.times.size(); ++t)
      ghost.X_WN[t] = captured[std::min(t, captured.size() - 1)];
    animation.meshes.push_back(std::move(object));
    animation.meshes.push_back(std::move(ghost));
    return;
  }
  animation.meshes.push_back(std::move(object));
}

}  // namespace sinew
