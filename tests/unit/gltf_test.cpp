#include <catch2/catch.hpp>

#include "formats/gltf.h"
#include "tests/unit/error_text.h"
#include "tests/unit/mesh_fixtures.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

// A glTF of one node "Bone" whose mesh's POSITION is accessor 0; `accessor` and `node`
// add to (or override) their JSON, `extra` adds top-level members.
std::string one_node(
    const std::string& accessor = "", const std::string& node = "", const std::string& extra = "",
    const std::string& data = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/") {
  return R"({"asset": {"version": "2.0"}, )" + extra +
         R"("buffers": [{"byteLength": 48, "uri": "data:application/octet-stream;base64,)" + data +
         R"("}],
  "bufferViews": [{"buffer": 0, "byteLength": 48}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3")" +
         accessor + R"(}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "nodes": [{"name": "Bone", "mesh": 0)" +
         node + "}]}";
}

std::vector<BoneMesh> read(const std::string& json) {
  return parse_gltf_meshes("t.gltf", json, false, ".");
}

std::string gltf_error(const std::string& json) {
  return error_text([&] { read(json); });
}

// What make_fixtures.py put in nodes.gltf, moved to world space by hand.
void check_fixture_nodes(const std::vector<BoneMesh>& meshes) {
  REQUIRE(meshes.size() == 2);
  CHECK(meshes[0].name == "Carpal");
  CHECK(meshes[1].name == "Phalanx");
  const double c = static_cast<float>(0.01);  // the buffer holds float32
  std::vector<Eigen::Vector3d> carpal;
  for (double x : {0.0, c}) {
    for (double y : {0.0, c}) {
      for (double z : {0.0, c}) carpal.emplace_back(0.1 + x, y, z);
    }
  }
  CHECK(test::distinct(meshes[0].points) == test::distinct(carpal));
  // Phalanx: p_W = (0.1, 0, 0) + R_z(90°)·2·p, R_z(90°)(x, y, z) = (−y, x, z); the tetrahedron
  // (strided accessor), then the sparse accessor's zero base and its three set values.
  std::vector<Eigen::Vector3d> local = {{0, 0, 0}, {0.01, 0, 0},  {0, 0.02, 0},  {0, 0, 0.03},
                                        {0, 0, 0}, {-0.01, 0, 0}, {0, -0.01, 0}, {0, 0, -0.01}};
  REQUIRE(meshes[1].points.size() == local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    Eigen::Vector3d p = local[i].cast<float>().cast<double>();
    Eigen::Vector3d expected(0.1 - 2 * p.y(), 2 * p.x(), 2 * p.z());
    CHECK((meshes[1].points[i] - expected).norm() <= 1e-15);
  }
}

}  // namespace

TEST_CASE("glTF: one mesh per node, in world space, strided and sparse accessors") {
  check_fixture_nodes(parse_gltf_meshes("nodes.gltf", test::fixture("nodes.gltf"), false, "."));
}

TEST_CASE("GLB: the same scene from the binary container") {
  check_fixture_nodes(parse_gltf_meshes("nodes.glb", test::fixture("nodes.glb"), true, "."));
}

TEST_CASE("glTF: a node matrix is column-major; an unnamed node is named by its index") {
  std::vector<BoneMesh> meshes =
      read(one_node("", R"(, "name": "", "matrix": [2,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1])"));
  REQUIRE(meshes.size() == 1);
  CHECK(meshes[0].name == "node0");
  CHECK(meshes[0].points[1] == Eigen::Vector3d(7, 6, 7));
}

TEST_CASE("glTF: malformed or unsupported input is a clear error") {
  CHECK_THAT(gltf_error("{"), Catch::StartsWith("t.gltf: not a valid glTF file: "));
  CHECK_THAT(error_text([] { parse_gltf_meshes("t.glb", "glTF\2\0\0\0", true, "."); }),
             Catch::StartsWith("t.glb: not a valid GLB file: "));
  std::string glb = test::fixture("nodes.glb");
  CHECK_THAT(
      error_text([&] { parse_gltf_meshes("t.glb", glb.substr(0, glb.size() - 100), true, "."); }),
      Catch::StartsWith("t.glb: not a valid GLB file: "));
  CHECK(gltf_error(R"({"asset": {"version": "2.0"}, "nodes": [{"name": "a"}]})") ==
        "t.gltf: no node has a mesh");
  CHECK(
      gltf_error(one_node(", \"count\": 5")) ==
      "t.gltf: node 0 'Bone', POSITION accessor 0: the data reaches past the end of buffer view 0");
  CHECK(
      gltf_error(one_node(", \"count\": 4000000000000")) ==
      "t.gltf: node 0 'Bone', POSITION accessor 0: the data reaches past the end of buffer view 0");
  CHECK(
      gltf_error(one_node(", \"byteOffset\": 4")) ==
      "t.gltf: node 0 'Bone', POSITION accessor 0: the data reaches past the end of buffer view 0");
  CHECK(gltf_error(one_node(", \"componentType\": 5123")) ==
        "t.gltf: node 0 'Bone', POSITION accessor 0: expected type VEC3 of float (5126) "
        "components, found type VEC3, component type 5123");
  CHECK(gltf_error(one_node("", "", "",
                            "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAMB/")) ==
        "t.gltf: node 0 'Bone', POSITION accessor 0: a value is not finite");
  CHECK(gltf_error(one_node("", ", \"mesh\": 3")) ==
        "t.gltf: node 0 'Bone': mesh 3 does not exist");
  CHECK(gltf_error(one_node("", ", \"children\": [0]")) ==
        "t.gltf: node 0 has two parents or is its own ancestor");
  CHECK(gltf_error(one_node("", R"(, "children": [1]}, {"name": "B", "children": [0])")) ==
        "t.gltf: the node hierarchy has a cycle");
  CHECK(gltf_error(one_node("", R"(, "children": [2]}, {"children": [2]}, {"name": "C")")) ==
        "t.gltf: node 2 has two parents or is its own ancestor");
  CHECK(gltf_error(one_node("", ", \"children\": [9]")) ==
        "t.gltf: node 0: child 9 does not exist");
  CHECK(gltf_error(one_node("", R"(, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,2])")) ==
        "t.gltf: node 0: matrix's last row is not 0 0 0 1");
  CHECK(gltf_error(one_node("", ", \"rotation\": [0, 0, 0, 0]")) ==
        "t.gltf: node 0: rotation is the zero quaternion");
  CHECK(gltf_error(one_node("", "", R"("extensionsUsed": ["KHR_draco_mesh_compression"], )")) ==
        "t.gltf: uses KHR_draco_mesh_compression, which hull-gen does not read");
  // Bytes 12–15 of the buffer are the float 1.0, or the uint32 1065353216.
  CHECK(gltf_error(one_node(R"(, "sparse": {"count": 1, "values": {"bufferView": 0},
                                            "indices": {"bufferView": 0, "byteOffset": 12, "componentType": 5125}})")) ==
        "t.gltf: node 0 'Bone', POSITION accessor 0: sparse index 1065353216 is past the "
        "accessor's count");
  CHECK(gltf_error(one_node(R"(, "sparse": {"count": 5, "values": {"bufferView": 0},
                                            "indices": {"bufferView": 0, "componentType": 5125}})")) ==
        "t.gltf: node 0 'Bone', POSITION accessor 0: sparse count 5 is not in 1..4");
}

namespace {

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t have = std::min<std::size_t>(3, bytes.size() - i);
    unsigned n = 0;
    for (std::size_t k = 0; k < 3; ++k)
      n = n << 8 | (k < have ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) text += k <= have ? digits[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return text;
}

// Joints "Lower" (node 1) and "Upper" (its child, node 2) skinning node 0's mesh of 10
// vertices: the first five weigh Lower most (normalized unsigned-byte weights 200 and 55), the
// next four Upper alone, and the last Upper through JOINTS_0's second slot.
std::string skinned_gltf(const std::string& joints = "[1, 2]", const std::string& skin_extra = "") {
  std::string bytes;
  const float points[10][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1},
                               {0, 2, 0}, {1, 2, 0}, {0, 3, 0}, {0, 2, 1}, {1, 3, 1}};
  bytes.append(reinterpret_cast<const char*>(points), sizeof points);  // 120 bytes
  std::string joint_slots, weights;                                    // 40 bytes each
  for (int v = 0; v < 10; ++v) {
    const bool lower = v < 5, second_slot = v == 9;
    joint_slots += std::string{static_cast<char>(lower || second_slot ? 0 : 1),
                               static_cast<char>(lower || second_slot ? 1 : 0), 0, 0};
    weights += std::string{static_cast<char>(lower         ? 200
                                             : second_slot ? 0
                                                           : 255),
                           static_cast<char>(lower         ? 55
                                             : second_slot ? 255
                                                           : 0),
                           0, 0};
  }
  bytes += joint_slots + weights;
  return R"({"asset": {"version": "2.0"},
  "buffers": [{"byteLength": 200, "uri": "data:application/octet-stream;base64,)" +
         base64(bytes) + R"("}],
  "bufferViews": [{"buffer": 0, "byteLength": 120},
                  {"buffer": 0, "byteOffset": 120, "byteLength": 40},
                  {"buffer": 0, "byteOffset": 160, "byteLength": 40}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 10, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5121, "count": 10, "type": "VEC4"},
                {"bufferView": 2, "componentType": 5121, "normalized": true, "count": 10,
                 "type": "VEC4"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "JOINTS_0": 1, "WEIGHTS_0": 2}}]}],
  "skins": [{"joints": )" +
         joints + skin_extra + R"(}],
  "nodes": [{"name": "Skin", "mesh": 0, "skin": 0, "translation": [5, 0, 0]},
            {"name": "Lower", "children": [2]}, {"name": "Upper", "translation": [0, 2, 0]}]})";
}

}  // namespace

TEST_CASE("glTF: a skinned mesh is one mesh per joint, of the vertices it weighs most") {
  const std::vector<BoneMesh> meshes = read(skinned_gltf());
  REQUIRE(meshes.size() == 2);
  CHECK(meshes[0].name == "Lower");
  CHECK(meshes[1].name == "Upper");
  REQUIRE(meshes[0].points.size() == 5);
  REQUIRE(meshes[1].points.size() == 5);
  // Bind-pose positions, as given: the skinned node's own transform is ignored.
  CHECK(meshes[0].points[1] == Eigen::Vector3d(1, 0, 0));
  CHECK(meshes[1].points[4] == Eigen::Vector3d(1, 3, 1));
  // JOINTS_0 counts in the skin's joint list, whose order the meshes follow.
  const std::vector<BoneMesh> swapped = read(skinned_gltf("[2, 1]"));
  REQUIRE(swapped.size() == 2);
  CHECK(swapped[0].name == "Upper");
  CHECK(swapped[0].points[1] == Eigen::Vector3d(1, 0, 0));
  CHECK(gltf_error(skinned_gltf("[1]")) ==
        "t.gltf: node 0 'Skin': JOINTS_0 names joint 1, past its skin's 1 joints");
  CHECK(gltf_error(skinned_gltf("[1, 9]")) ==
        "t.gltf: node 0 'Skin': skin 0's joint 9 is not a node");
  CHECK(gltf_error(skinned_gltf("[1, 2]", R"(, "inverseBindMatrices": 0)")) ==
        "t.gltf: node 0 'Skin', skin 0's inverse bind matrices accessor 0: expected type MAT4 of "
        "float (5126) components, found type VEC3, component type 5126");
}
