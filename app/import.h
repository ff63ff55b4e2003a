#pragma once
// rig-import as one call each way in: the thesis's files (hulls, .jnt, .mus, .end) or a MuJoCo
// model (MJCF) → one rig, with its MuJoCo export or the import's report, built in memory.

#include <string>
#include <vector>

#include "formats/text_file.h"
#include "lib/physics/mujoco_import.h"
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

struct MjcfImportRequest {
  std::string model;   // the MJCF file
  std::string limits;  // a limits file, optional
  MjcfRigOptions options;
  WrapReference wrap_reference = WrapReference::MidRange;
  std::string output;  // the rig (.rig)
  std::string report;  // also what the import kept, left out and moved (empty: none)
  std::string
      tendon_check;  // a joint-angle table (.mot, radians) the report compares tendon lengths over
};

// The rig and its outputs; nothing is written. Errors are sinew::Errors naming the file.
std::vector<OutputFile> import_thesis_rig(const ThesisImportRequest& request);
std::vector<OutputFile> import_mjcf_rig(const MjcfImportRequest& request);

}  // namespace sinew
