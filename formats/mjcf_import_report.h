#pragma once
// rig-import's --report for an MJCF import: a plain text for people (not read back) saying
// what the import kept, left out and moved, and how the rig's bodies compare with the model's.

#include <string>

#include "lib/physics/tendon_length_check.h"
#include "lib/rig/mjcf_model.h"
#include "lib/rig/mjcf_rig.h"
#include "lib/rig/rig.h"

namespace sinew {

std::string format_mjcf_import_report(const MjcfModel& model, const Rig& rig,
                                      const MjcfRigReport& report);

// A table of the errors of compare_tendon_lengths (mm and %), under `title`, with the
// muscles' mean and worst at the end.
std::string format_tendon_length_errors(const std::string& title,
                                        const std::vector<TendonLengthError>& errors);

}  // namespace sinew
