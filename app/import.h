#pragma once
// rig-import as one call each way in: the thesis's files (hulls, .jnt, .mus, .end), a skeleton
// file with the hulls of its skin, or a MuJoCo model (MJCF) → one rig, with its MuJoCo export
// or the import's report, built in memory.

#include <string>
#include <vector>

#include "formats/text_file.h"
#include "lib/motion/skeleton_joints.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/mjcf_rig.h"
#include "lib/rig/rig_builder.h"

namespace sinew {

struct ThesisImportRequest {
  std::string hulls, joints, muscles, end;  // hull-gen's output, .jnt, .mus, .end (optional)
  std::string limits;                       // a limits file (formats/limits.md), optional
  RigBuildOptions options;                  // its joint settings: the limits file's come first
  std::string output;                       // the rig (.rig)
  std::string mjcf_out;                     // also the rig as MuJoCo XML (empty: none)
  bool mjcf_joint_wraps = true;             // its tendons wrap at the joints (MjcfOptions)
};

// A rig from a skeleton's rest pose (BVH, glTF, FBX) and hull-gen's hulls of its skin, a
// hull per joint (lib/motion/skeleton_joints.h); muscles from a .mus in the skeleton's unit.
struct SkeletonImportRequest {
  std::string skeleton;        // BVH, glTF or FBX
  std::string unit;            // its length unit and the .mus's; empty: its own, else its format's
  std::string hulls, muscles;  // hull-gen's output; a .mus (optional)
  std::string limits;          // a limits file, optional
  SkeletonJointOptions joints;
  RigBuildOptions options;
  std::string output, mjcf_out;
  bool mjcf_joint_wraps = true;
};

struct MjcfImportRequest {
  std::string model;   // the MJCF file
  std::string limits;  // a limits file, optional
  MjcfRigOptions options;
  WrapReference wrap_reference = WrapReference::MidRange;
  std::string output;    // the rig (.rig)
  std::string report;    // also what the import kept, left out and moved (empty: none)
  std::string mjcf_out;  // also the rig as MuJoCo XML, with the model's own muscles (empty: none)
  PhysicsOptions mjcf_physics;  // the export's time step (frame rate, substeps)
  std::string
      tendon_check;  // a joint-angle table (.mot, radians) the report compares tendon lengths over
};

// The rig and its outputs; nothing is written. Errors are sinew::Errors naming the file.
std::vector<OutputFile> import_thesis_rig(const ThesisImportRequest& request);
// `warnings`: what the skeleton's reading let pass ("file:line: warning: ..."), where given.
std::vector<OutputFile> import_skeleton_rig(const SkeletonImportRequest& request,
                                            std::vector<std::string>* warnings = nullptr);
std::vector<OutputFile> import_mjcf_rig(const MjcfImportRequest& request);

}  // namespace sinew
