#pragma once
// How closely an imported rig's muscles follow the MuJoCo model's own tendons over a motion:
// per muscle, its strand's length in the rig (through the rig's MuJoCo export) against the
// length MuJoCo gives the tendon it came from, frame by frame. The rig replaces wrapping
// geoms by fixed via points, and moves the points above its root onto the root
// (lib/rig/mjcf_rig.h): this measures what that costs.

#include <string>
#include <vector>

#include "lib/rig/mjcf_model.h"
#include "lib/rig/mjcf_rig.h"
#include "lib/rig/rig.h"

namespace sinew {

struct TendonLengthError {
  std::string muscle, tendon;
  double mean_length = 0;   // MuJoCo's, m
  double max_error = 0;     // max over frames of |rig − MuJoCo|, m
  double rms_error = 0;     // RMS over frames, m
  double max_relative = 0;  // max over frames of |rig − MuJoCo| / MuJoCo
  double rms_relative = 0;
};

// Per rig muscle, over the poses rows[k] of the MuJoCo joints named `columns` (rad or m; a
// column the model lacks is ignored, a joint no column names stays at qpos0). With
// `hold_root_joints`, the joints that place the rig's root (report.root_joints) stay at
// qpos0 in the model too, so that only the wrapping approximation is measured; without it,
// the model follows them and the rig cannot. `model` is the one `rig` was imported from,
// loaded from `mjcf_path`.
std::vector<TendonLengthError> compare_tendon_lengths(const std::string& mjcf_path,
                                                      const MjcfModel& model, const Rig& rig,
                                                      const MjcfRigReport& report,
                                                      const std::vector<std::string>& columns,
                                                      const std::vector<std::vector<double>>& rows,
                                                      bool hold_root_joints);

}  // namespace sinew
