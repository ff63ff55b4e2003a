#include <catch2/catch.hpp>

#include <tiny_gltf.h>

#include "formats/gltf_replay.h"
#include "lib/core/error.h"

using namespace sinew;

namespace {

AnimatedMesh tetrahedron(const std::string& name, std::vector<Eigen::Isometry3d> poses) {
  AnimatedMesh mesh;
  mesh.name = name;
  mesh.vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
                   Eigen::Vector3d(0, 0, 1)};
  mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  mesh.X_WN = std::move(poses);
  return mesh;
}

tinygltf::Model load_glb(const std::string& glb) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  REQUIRE(loader.LoadBinaryFromMemory(&model, &error, &warning,
                                      reinterpret_cast<const unsigned char*>(glb.data()),
                                      static_cast<unsigned int>(glb.size())));
  return model;
}

// A rig "two" of two tetrahedra, A and B, and no joints.
Rig two_bodies() {
  Rig rig;
  rig.name = "two";
  for (const char* name : {"A", "B"}) {
    Body body;
    body.name = name;
    body.hull.vertices = tetrahedron("", {}).vertices;
    body.hull.triangles = tetrahedron("", {}).triangles;
    rig.bodies.push_back(body);
  }
  return rig;
}

}  // namespace

TEST_CASE("a glb holds a node per mesh with a translation and a rotation channel each") {
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translate(Eigen::Vector3d(0.5, 0, 0));
  moved.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  MeshAnimation animation;
  animation.name = "replay";
  animation.times = {0, 1.0 / 30};
  animation.meshes = {tetrahedron("a", {Eigen::Isometry3d::Identity(), moved}),
                      tetrahedron("b", {moved, Eigen::Isometry3d::Identity()})};
  const std::string glb = format_glb(animation);
  REQUIRE(glb.substr(0, 4) == "glTF");
  const tinygltf::Model model = load_glb(glb);
  REQUIRE(model.nodes.size() == 2);
  CHECK(model.nodes[1].name == "b");
  CHECK(model.nodes[1].translation[0] == Approx(0.5));
  REQUIRE(model.animations.size() == 1);
  CHECK(model.animations[0].channels.size() == 4);
  const tinygltf::Accessor& times = model.accessors[model.animations[0].samplers[0].input];
  CHECK(times.count == 2);
  CHECK(times.maxValues[0] == Approx(1.0 / 30));
  // The second rotation of node a: 0.5 rad about z, as x y z w.
  const tinygltf::Accessor& rotation = model.accessors[model.animations[0].samplers[1].output];
  const tinygltf::BufferView& view = model.bufferViews[rotation.bufferView];
  const float* q =
      reinterpret_cast<const float*>(model.buffers[0].data.data() + view.byteOffset) + 4;
  CHECK(q[2] == Approx(std::sin(0.25)));
  CHECK(q[3] == Approx(std::cos(0.25)));
}

TEST_CASE("a glb refuses meshes whose poses do not match the times") {
  MeshAnimation animation;
  animation.times = {0, 1};
  animation.meshes = {tetrahedron("a", {Eigen::Isometry3d::Identity()})};
  CHECK_THROWS_AS(format_glb(animation), Error);
}

TEST_CASE("a rig's replay animates one mesh per body, its hull") {
  Rig rig = two_bodies();
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translate(Eigen::Vector3d(0, 0.1, 0));
  const MeshAnimation animation =
      rig_mesh_animation(rig, {0, 0.5}, {{moved, moved}, {moved, Eigen::Isometry3d::Identity()}});
  CHECK(animation.name == "two");
  REQUIRE(animation.meshes.size() == 2);
  CHECK(animation.meshes[1].name == "B");
  CHECK(animation.meshes[1].X_WN[1].isApprox(Eigen::Isometry3d::Identity()));
  CHECK(animation.meshes[0].triangles.size() == 4);
  CHECK_FALSE(format_glb(animation).empty());
}

TEST_CASE("a replay glb carries the rig's skeleton, and the capture as a ghost") {
  Rig rig = two_bodies();
  Joint joint;
  joint.name = "AB";
  joint.parent = "A";
  joint.child = "B";
  rig.joints.push_back(joint);
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity(), over = Eigen::Isometry3d::Identity();
  up.translate(Eigen::Vector3d(0, 0.1, 0));
  over.translate(Eigen::Vector3d(0.3, 0.1, 0));
  MeshAnimation animation = rig_mesh_animation(rig, {0, 0.5}, {{up, over}, {up, up}});
  CHECK(animation.meshes[1].parent == 0);
  // The capture: one chain of one bone, 5 cm along x from the origin.
  Motion capture;
  MotionFrame frame;
  frame.chains.push_back(make_vector_chain(0, {{0, 0, 0}, {0.05, 0, 0}}, {}, "capture"));
  capture.frames = {frame};
  add_capture_ghost(animation, capture);
  REQUIRE(animation.meshes.size() == 3);
  CHECK(animation.meshes[2].name == "capture.0.0");
  CHECK(animation.meshes[2].kind == AnimatedMesh::Kind::Ghost);
  CHECK(animation.meshes[2].X_WN.size() == 2);  // the capture's one frame held
  CHECK((animation.meshes[2].X_WN[1].linear() * Eigen::Vector3d::UnitY())
            .isApprox(Eigen::Vector3d::UnitX()));

  const tinygltf::Model model = load_glb(format_glb(animation));
  REQUIRE(model.nodes.size() == 3);
  CHECK(model.nodes[0].children == std::vector<int>{1});
  CHECK(model.scenes[0].nodes == std::vector<int>{0, 2});
  CHECK(model.nodes[1].translation[0] == Approx(0.3));  // B in A's frame at the first time
  CHECK(model.nodes[1].translation[1] == Approx(0));
  REQUIRE(model.skins.size() == 1);
  CHECK(model.skins[0].joints == std::vector<int>{0, 1});
  CHECK(model.materials.at(static_cast<std::size_t>(model.meshes[2].primitives[0].material))
            .alphaMode == "BLEND");
  animation.meshes[0].parent = 1;
  CHECK_THROWS_AS(format_glb(animation), Error);  // a parent after its child
}

TEST_CASE("a grasp's object is one opaque mesh of its contact shapes, its capture a ghost") {
  Rig rig;
  rig.object = RigObject{"cup", Eigen::Isometry3d::Identity(), {}};
  ContactGeom box;
  box.body = "cup";
  box.shape = ContactGeom::Shape::Box;
  box.size = Eigen::Vector3d(0.01, 0.02, 0.03);
  ContactGeom ball = box;
  ball.shape = ContactGeom::Shape::Sphere;
  ball.X_BG.translate(Eigen::Vector3d(0, 0, 0.05));
  ContactGeom skin = ball;
  skin.body = "finger";  // not the object's
  rig.contacts = {box, ball, skin};
  MeshAnimation animation;
  animation.times = {0, 0.5};
  Eigen::Isometry3d lifted = Eigen::Isometry3d::Identity();
  lifted.translate(Eigen::Vector3d(0, 0.1, 0));
  add_object(animation, rig, {Eigen::Isometry3d::Identity(), lifted}, {lifted});
  REQUIRE(animation.meshes.size() == 2);
  const AnimatedMesh& cup = animation.meshes[0];
  CHECK(cup.name == "cup");
  CHECK(cup.kind == AnimatedMesh::Kind::Object);
  CHECK(cup.vertices.size() == 8 + 9 * 16);  // the box's corners, the sphere's rings
  CHECK(cup.X_WN[1].isApprox(lifted));
  CHECK(animation.meshes[1].name == "capture.cup");
  CHECK(animation.meshes[1].kind == AnimatedMesh::Kind::Ghost);
  CHECK(animation.meshes[1].X_WN[0].isApprox(lifted));  // its one pose held
  const tinygltf::Model model = load_glb(format_glb(animation));
  REQUIRE(model.materials.size() == 3);
  CHECK(model.materials[2].name == "object");
  CHECK(model.meshes[0].primitives[0].material == 2);
  CHECK(model.skins.empty());  // an object is not a joint
}
