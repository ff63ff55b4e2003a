#pragma once
// Rigid meshes moving over time as a binary glTF 2.0 file (.glb) that any glTF viewer plays:
// simulate's replay of a rig's hulls. See formats/gltf-replay.md.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/motion/vector_chain.h"
#include "lib/rig/rig.h"

namespace sinew {

struct AnimatedMesh {
  std::string name;
  std::vector<Eigen::Vector3d> vertices;      // m, in the mesh's own frame N
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<Eigen::Isometry3d> X_WN;        // the mesh's pose at every time, in W
  // The mesh whose node this one's hangs from (an index before this one's), −1: the scene's
  // root. The node is animated in its parent's frame.
  int parent = -1;
  // A joint of the skeleton (the glTF skin), drawn in bone colour; a translucent ghost (the
  // capture); or a grasp's object, opaque, not a joint.
  enum class Kind { Joint, Ghost, Object };
  Kind kind = Kind::Joint;
};

struct MeshAnimation {
  std::string name;
  std::vector<double> times;  // s, increasing
  std::vector<AnimatedMesh> meshes;
};

// The .glb bytes of `animation`: one node per mesh, hung from its parent's node (W is glTF's
// world: y up, metres), each with one translation and one rotation channel in its parent's
// frame sampled at `times` (linear interpolation); the joint meshes' nodes are the joints of
// one skin (inverse bind matrices: their first poses), so that tools see a skeleton. A mesh
// with a pose count other than the time count, no vertices, a triangle index out of range or a
// parent that is not an earlier mesh is an Error.
std::string format_glb(const MeshAnimation& animation);

// The rig's bodies as meshes (each its hull, in its body frame) posed at X_WB[frame][body]
// at `times` (s), each hung from its parent body's: a replay's animation, named after the rig.
MeshAnimation rig_mesh_animation(const Rig& rig, const std::vector<double>& times,
                                 const std::vector<std::vector<Eigen::Isometry3d>>& X_WB);

// Adds the captured pose to `animation` as a ghost: per bone of each of `capture`'s chains, a
// thin square prism (its frame's +y along the bone, 2 mm wide) at the bone's place in each
// frame, its frame f at animation time f (the last frame held after its end), named
// "capture.CHAIN.BONE".
void add_capture_ghost(MeshAnimation& animation, const Motion& capture);

// Adds a grasp's object (Rig::object) to `animation`: its contact shapes as one mesh in its
// frame O, at X_WO[t] per animation time ("OBJECT", Kind::Object), and with `captured` (its
// captured poses, the last held after their end; empty: none) the same as a ghost
// ("capture.OBJECT").
void add_object(MeshAnimation& animation, const Rig& rig,
                const std::vector<Eigen::Isometry3d>& X_WO,
                const std::vector<Eigen::Isometry3d>& captured);

}  // namespace sinew
