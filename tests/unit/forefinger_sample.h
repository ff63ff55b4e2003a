#pragma once
// The thesis's forefinger sample (samples/forefinger) as the unit tests use it: its hulls as
// hull-gen makes them, its records, and the rig rig-import builds from them by default.

#include <string>
#include <vector>

#include "formats/bone_meshes.h"
#include "formats/end.h"
#include "formats/jnt.h"
#include "formats/mus.h"
#include "lib/geometry/bone_hull.h"
#include "lib/rig/rig_builder.h"

namespace sinew::test {

inline std::string sample_path(const std::string& file) {
  return std::string(SINEW_SOURCE_DIR) + "/samples/forefinger/" + file;
}

// hull-gen's defaults: centimetres, 1900 kg/m³.
inline std::vector<BoneHull> forefinger_hulls() {
  return make_bone_hulls(read_bone_meshes(sample_path("forefinger.bdy"), std::nullopt),
                         HullOptions());
}

inline std::vector<JointRecord> forefinger_joints() {
  return read_jnt_file(sample_path("forefinger.jnt"));
}
inline std::vector<MuscleGroupRecord> forefinger_muscles() {
  return read_mus_file(sample_path("forefinger.mus"));
}
inline EndEffectorRecord forefinger_end() { return read_end_file(sample_path("forefinger.end")); }

inline Rig forefinger_rig(const RigBuildOptions& options = {}) {
  return build_rig(forefinger_hulls(), forefinger_joints(), forefinger_muscles(), forefinger_end(),
                   options);
}

}  // namespace sinew::test
