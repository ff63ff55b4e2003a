#pragma once
// The input layer's scaling (§5.5.3: every input neuron j passes w_j·x_j − θ_j on): set from
// the training clips so that each input varies about zero by about one. The pose inputs are
// unit-direction components whose means sit far from zero and whose ranges differ tenfold
// (a finger's sideways component barely moves): raw, every hidden neuron's net input is
// mostly a constant offset, the sigmoids saturate, and the few numbers that carry the motion
// weigh least. Standardised, the evolved weights all start from the same footing. The
// scaling is written to the .net's input layer, so that a replay reads its inputs as the
// training did; it is no gene.

#include <vector>

#include "lib/control/controller.h"
#include "lib/motion/vector_chain.h"

namespace sinew {

// A standard deviation below this counts as this much, so that an input that (nearly)
// never moves in the training clips is centred but not blown up (the pose inputs are
// components of unit vectors: a twentieth of their range).
inline constexpr double kInputDeviationFloor = 0.05;

// Sets the input layer of every part of `controller` to standardise its inputs over every
// frame of `clips` (the motions it is trained on, with the chains it reads): for each number
// a chain gives per frame, with mean μ and standard deviation σ over the frames,
// w = 1/max(σ, floor) and θ = μ·w, the same for each window slot and the simulated pose
// (state feedback) that reads it; the simulated pose's change (velocity feedback) scaled in
// the same way by the captured pose's change from frame to frame, its floor a tenth of the
// pose's (one frame moves a unit direction by a few hundredths at most), and so the window's
// poses less the simulated one (relative window) too, centred on 0 (on the capture); the
// previous outputs of a recurrent network (already in (0, 1)) pass unscaled. `root_poses`:
// per clip, or none, controller_features's. Errors as controller_features.
void standardize_inputs(Controller& controller, const std::vector<Motion>& clips, const Rig& rig,
                        const std::vector<std::vector<Eigen::Isometry3d>>& root_poses = {},
                        double deviation_floor = kInputDeviationFloor);
// The same over the clips' features already computed (controller_features of `controller`'s
// layout, one per clip, at least one), which a training shares with its problem.
void standardize_inputs(Controller& controller, const std::vector<ControllerFeatures>& features,
                        double deviation_floor = kInputDeviationFloor);

}  // namespace sinew
