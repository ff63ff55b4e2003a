#include <catch2/catch.hpp>

#include "formats/bone_meshes.h"
#include "tests/unit/error_text.h"
#include "tests/unit/mesh_fixtures.h"

using namespace sinew;
using sinew::test::error_text;

TEST_CASE("bone meshes: the reader is picked by the extension, in any case") {
  CHECK(mesh_format_of("a/b.bdy") == MeshFormat::Bdy);
  CHECK(mesh_format_of("-") == MeshFormat::Bdy);
  CHECK(mesh_format_of("Bone.OBJ") == MeshFormat::Obj);
  CHECK(mesh_format_of("x.off") == MeshFormat::Off);
  CHECK(mesh_format_of("x.Ply") == MeshFormat::Ply);
  CHECK(mesh_format_of("x.stl") == MeshFormat::Stl);
  CHECK(mesh_format_of("hand.gltf") == MeshFormat::Gltf);
  CHECK(mesh_format_of("hand.glb") == MeshFormat::Glb);
  CHECK(mesh_format_of("rig.FBX") == MeshFormat::Fbx);
  CHECK(error_text([] { mesh_format_of("bones.dae"); }) ==
        "bones.dae: unknown extension '.dae': hull-gen reads .bdy, .obj, .off, .ply, .stl, .gltf, "
        ".glb, .fbx");
  CHECK(error_text([] { mesh_format_of("bones"); }) ==
        "bones: no file extension: hull-gen reads .bdy, .obj, .off, .ply, .stl, .gltf, .glb, .fbx");
}

TEST_CASE("bone meshes: .bdy is in centimetres, the others in metres, unless told") {
  CHECK(default_metres_per_unit(MeshFormat::Bdy) == 0.01);
  CHECK(default_metres_per_unit(MeshFormat::Stl) == 1);
  CHECK(default_metres_per_unit(MeshFormat::Gltf) == 1);
  std::vector<BoneMesh> bdy =
      read_bone_meshes(SINEW_SOURCE_DIR "/samples/forefinger/forefinger.bdy", std::nullopt);
  REQUIRE(bdy.size() == 5);
  CHECK(bdy[0].name == "WristBox");
  CHECK(bdy[0].points[0].isApprox(Eigen::Vector3d(0.05751612273, 0.1005044714, 0.01855332545)));
  std::vector<BoneMesh> obj = read_bone_meshes(test::fixture_path("box.obj"), std::nullopt);
  REQUIRE(obj.size() == 1);
  CHECK(obj[0].name == "box");
  CHECK(obj[0].points[0] == Eigen::Vector3d(1, -1, 0));
  std::vector<BoneMesh> mm = read_bone_meshes(test::fixture_path("box_binary.stl"), 0.001);
  CHECK(mm[0].name == "box_binary");
  CHECK(test::distinct(mm[0].points).back() == Eigen::Vector3d(0.003, 0.002, 0.004));
  std::vector<BoneMesh> gltf = read_bone_meshes(test::fixture_path("nodes.gltf"), std::nullopt);
  CHECK(gltf.size() == 2);
}

TEST_CASE("bone meshes: a missing or empty file is an error naming it") {
  CHECK_THAT(error_text([] { read_bone_meshes("/nonexistent/bone.stl", std::nullopt); }),
             Catch::StartsWith("/nonexistent/bone.stl: cannot open: "));
  CHECK(error_text([] { read_bone_meshes("/dev/null", std::nullopt); }) ==
        "/dev/null: no file extension: hull-gen reads .bdy, .obj, .off, .ply, .stl, .gltf, .glb, "
        ".fbx");
}
