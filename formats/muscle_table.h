#pragma once
// OpenSim tables (.sto, formats/mot.md) of per-muscle values over time: the activations that
// drive simulate and that it writes, and force scale curves (§6.4.1.2).

#include <string>
#include <utility>
#include <vector>

#include "lib/motion/rig_motion.h"
#include "lib/muscle/time_curve.h"
#include "lib/rig/rig.h"

namespace sinew {

enum class MuscleTableKind {
  Activation,  // columns <muscle>.activation or <muscle>; values in [0, 1]
  ForceScale,  // columns <muscle>.force_scale or <muscle>; values ≥ 0
  Excitation,  // columns <muscle> (the native model's actuators, named as in the MJCF); [0, 1]
};

// The table's columns as curves of the rig's muscles: (muscle index, curve) in column order.
// A column naming no muscle, a muscle given twice, a table naming none, or a value out of
// range is a sinew::Error at the table's line.
std::vector<std::pair<int, TimeCurve>> muscle_curves(const Rig& rig, const CoordinateTable& table,
                                                     MuscleTableKind kind);
std::vector<std::pair<int, TimeCurve>> read_muscle_curves(const std::string& path, const Rig& rig,
                                                          MuscleTableKind kind);

// The table of `values` (one row per time, one value per muscle of the rig, in rig order) as
// simulate writes it: columns <muscle>.activation, <muscle>.force_scale, or <muscle>.
CoordinateTable muscle_table(const Rig& rig, const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& values, MuscleTableKind kind);

}  // namespace sinew
