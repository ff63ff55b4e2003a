#pragma once
// Reading a MuJoCo model (MJCF file) for rig-import: MuJoCo itself loads and compiles it
// (includes, defaults, childclasses, meshes resolve as MuJoCo resolves them), and its compiled
// model is read out into plain data (lib/rig/mjcf_model.h). Also MuJoCo's own tendon lengths
// over a list of poses, to measure how well a rig's muscles follow the model's tendons.
// No MuJoCo types here.

#include <array>
#include <string>
#include <vector>

#include "lib/rig/mjcf_model.h"

namespace sinew {

// The pose at which MuJoCo's wrapped tendon paths are taken: the points where a tendon
// touches a wrapping geom there become fixed via points (formats/rig.md, "MJCF import").
enum class WrapReference {
  Rest,      // qpos0
  MidRange,  // every limited hinge and slide at the middle of its range, the others at qpos0
};

struct MjcfLoadOptions {
  WrapReference wrap_reference = WrapReference::MidRange;
};

// The model in the MJCF file at `path`. MuJoCo's refusal is a sinew::Error carrying its
// message, at the file.
MjcfModel load_mjcf_model(const std::string& path, const MjcfLoadOptions& options = {});

// MuJoCo's own length ranges (m, lower and upper) of the actuators named, as its compiler
// computes them by default (mj_setLengthRange: load_mjcf_model turns that off, since it simulates
// the model). An unknown name is an Error at the file.
std::vector<std::array<double, 2>> mjcf_length_ranges(const std::string& path,
                                                      const std::vector<std::string>& actuators);

// MuJoCo's tendon lengths (m) of the model at `path` at each pose: row k sets the joints
// named in `joints` to rows[k] (rad or m, as qpos), every other joint to qpos0.
// lengths[k][t] is tendon t's length, tendons in the model's order and named in `tendons`.
struct TendonLengths {
  std::vector<std::string> tendons;
  std::vector<std::vector<double>> lengths;
};
TendonLengths mjcf_tendon_lengths(const std::string& path, const std::vector<std::string>& joints,
                                  const std::vector<std::vector<double>>& rows);

}  // namespace sinew
