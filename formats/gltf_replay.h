#pragma once
// Rigid meshes moving over time as a binary glTF 2.0 file (.glb) that any glTF viewer plays:
// simulate's replay of a rig's hulls. See formats/gltf-replay.md.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/rig/rig.h"

namespace sinew {

struct AnimatedMesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;      // m, in the mesh's own frame N
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<Eigen::Isometry3d> X_WN;        // the mesh's pose at every time, in W
};

struct MeshAnimation {
  std::string name;
  std::vector<double> times;  // s, increasing
  std::vector<AnimatedMesh> meshes;
};

// The .glb bytes of `animation`: one node per mesh, in the scene's root (W is glTF's world:
// y up, metres), each with one translation and one rotation channel sampled at `times`
// (linear interpolation). A mesh with a pose count other than the time count, no vertices,
// or a triangle index out of range is an Error.
std::string format_glb(const MeshAnimation& animation);

// The rig's bodies as meshes (each its hull, in its body frame) posed at X_WB[frame][body]
// at `times` (s): a replay's animation, named after the rig.
MeshAnimation rig_mesh_animation(const Rig& rig, const std::vector<double>& times,
                                 const std::vector<std::vector<Eigen::Isometry3d>>& X_WB);

}  // namespace sinew
