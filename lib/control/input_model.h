#pragma once
// What the controller network reads (§5.5.2, table 6.4): the input models of the thesis.
//   time-series predictor  the captured pose at t−(w−1)s, …, t−s, t (sliding window, eq. 5.37;
//                          the thesis: w = 3, s = 1; s = 15 failed to converge, §6.4)
//   state feedback         also the simulated pose at t (the thesis: "successful in single
//                          pose retention" only)
//   velocity feedback      also the simulated pose's change over the last frame (sinew's: the
//                          tracker's activations follow the joints' velocities as much as
//                          their angles, so a network taught by it needs them; 0 at frame 0)
//   relative window        the window's captured poses less the simulated pose at t (sinew's:
//                          the network reads where the capture is from the finger, not where
//                          either is, so that a clip of other poses reads as the training did)
//   recurrent              also the network's own outputs at t−1, into the hidden layer (the
//                          discrete-time recurrent network of fig. 5.9)
//   end effector           the end effector instead of the whole pose (§6.4.2, eq. 6.23–6.24)
//   joint coordinates      the rig's joint coordinates instead of the pose's vectors (sinew's:
//                          the capture's by inverse kinematics onto the rig, the simulated
//                          ones from the physics; where a joint is bent reads the same in any
//                          pose, which a vector's direction does not)
// A window of w = 1 without feedback is the thesis's plain feed-forward model.
//
// A pose enters as the unit directions of the chain's vectors after the root one, in the
// chain's local frame (chain_basis: the root vector's, by default), so that the controller
// does not depend on the wrist's orientation, and lengths do not matter (§5.4.3.2: hands of
// other proportions match). The root vector only sets the frame. An end effector enters as
// V = V_end − V_root (eq. 6.24: the vector from the chain's second point, the MCP, to its
// end), in the local frame, divided by the chain's length from that point (the sum of its
// vectors after the root), so that it is dimensionless and at most 1 long.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/pose_differential.h"
#include "lib/motion/vector_chain.h"

namespace sinew {

enum class InputKind { PoseVectors, EndEffector, JointCoordinates };

// "pose" / "end-effector" / "coordinates" and back (false for other text).
std::string input_kind_name(InputKind kind);
bool parse_input_kind(const std::string& text, InputKind& kind);
// "global" / "root-vector" / "root-frame" and back.
std::string pose_space_name(PoseSpace space);
bool parse_pose_space(const std::string& text, PoseSpace& space);

struct InputModel {
  InputKind kind = InputKind::PoseVectors;
  int window = 3;   // w ≥ 1: frames in the window
  int spacing = 1;  // s ≥ 1: frames between consecutive window frames
  // d − 1 of eq. 5.37 (x(t + d) predicted from the window): how many frames past t the window
  // ends, ≥ 0. The thesis's window ends at t (0); 1 shows the controller the pose it is to
  // reach at the end of the frame.
  int lead = 0;
  bool state_feedback = false;
  bool velocity_feedback = false;
  bool relative_window = false;
  bool recurrent = false;
  PoseSpace space = PoseSpace::LocalRootVector;
};

// A window below 1, a spacing below 1 or a negative lead is an Error naming the option.
void check_input_model(const InputModel& model);

// Whether the network reads the simulated pose (in any form).
bool reads_simulated_pose(const InputModel& model);

// How many numbers one chain of `vectors` vectors gives per frame: 3·(vectors − 1) for a
// pose, 3 for an end effector. A chain of fewer than two vectors, or joint coordinates (which
// are the rig's, not a chain's), is an Error.
int chain_feature_count(InputKind kind, int vectors);

// The numbers one chain gives for one frame (#chain_feature_count), written to `out`.
void chain_features(const VectorChain& chain, InputKind kind, PoseSpace space, double* out);

// The clip frame (0-based) of window slot k (0: the oldest, w − 1: the newest) at frame t of
// a clip of `frames` frames: t + lead − (w − 1 − k)·s, held at the clip's first and last
// frames.
int window_frame(const InputModel& model, int t, int k, int frames);

// The network's input count for a model reading chains with `vectors` vectors each
// (#chains) and driving `outputs` muscles: the window's, plus the simulated pose's with
// state feedback, plus its change with velocity feedback, plus the outputs with recurrence.
// They are laid out in that order. For the forefinger's 4-vector chain,
// the time series with w = 3: 3 · 9 = 27.
int input_count(const InputModel& model, const std::vector<int>& vectors, int outputs);
// The same from the numbers one frame gives (`per_frame`: for joint coordinates, how many).
int input_count_per_frame(const InputModel& model, int per_frame, int outputs);

}  // namespace sinew
