#pragma once
// simulate's --tracking-plot (formats/svg-plot.md): whether a replay follows its capture, at a
// glance. Per bend of the compared chains (the report's joint lines, named as the joints they
// lie at), the captured and the replayed angle over time on one axis, and what the rig can
// reach (the capture fitted onto its joints) where that differs; below, the fingertips' error
// over time, and for a grasp the object's.

#include <string>
#include <vector>

#include "formats/svg_plot.h"
#include "lib/motion/vector_chain.h"

namespace sinew {

// `captured`, `replayed` and `reachable` (empty: none) hold the same frames and chains, at
// `times`; `bend_names`: one per bend, the chains' in order; `object_error_mm`: the object's
// distance from its captured pose per frame (empty: no object). Frames or chains that differ
// are an Error.
TimePlot tracking_plot(const std::string& title, const Motion& captured, const Motion& replayed,
                       const Motion& reachable, const std::vector<std::string>& bend_names,
                       const std::vector<double>& times,
                       const std::vector<double>& object_error_mm);

}  // namespace sinew
