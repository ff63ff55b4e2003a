#include "lib/control/input_model.h"

#include <algorithm>

#include "lib/core/enum_names.h"
#include "lib/core/error.h"

namespace sinew {

namespace {

const EnumName<InputKind> kInputKinds[] = {{InputKind::PoseVectors, "pose"},
                                           {InputKind::EndEffector, "end-effector"},
                                           {InputKind::JointCoordinates, "coordinates"}};
const EnumName<PoseSpace> kPoseSpaces[] = {{PoseSpace::Global, "global"},
                                           {PoseSpace::LocalRootVector, "root-vector"},
                                           {PoseSpace::LocalRootFrame, "root-frame"}};

}  // namespace

std::string input_kind_name(InputKind kind) { return enum_name(kInputKinds, kind); }
bool parse_input_kind(const std::string& text, InputKind& kind) {
  return parse_enum_name(kInputKinds, text, kind);
}
std::string pose_space_name(PoseSpace space) { return enum_name(kPoseSpaces, space); }
bool parse_pose_space(const std::string& text, PoseSpace& space) {
  return parse_enum_name(kPoseSpaces, text, space);
}

void check_input_model(const InputModel& model) {
  if (model.window < 1)
    throw Error("the input window must hold at least one frame, not " +
                std::to_string(model.window));
  if (model.spacing < 1)
    throw Error("the input spacing must be at least one frame, not " +
                std::to_string(model.spacing));
  if (model.lead < 0)
    throw Error("the input lead must not be negative, not " + std::to_string(model.lead));
}

bool reads_simulated_pose(const InputModel& model) {
  return model.state_feedback || model.velocity_feedback || model.relative_window;
}

int chain_feature_count(InputKind kind, int vectors) {
  if (kind == InputKind::JointCoordinates)
    throw Error("joint coordinates are the rig's, not a chain's: no chain features");
  if (vectors < 2) {
    throw Error("a chain of " + std::to_string(vectors) +
                " vector(s) gives no input: the first vector only sets the local frame");
  }
  return kind == InputKind::PoseVectors ? 3 * (vectors - 1) : 3;
}

void chain_features(const VectorChain& chain, InputKind kind, PoseSpace space, double* out) {
  chain_feature_count(kind, static_cast<int>(chain.vectors.size()));
  const Eigen::Matrix3d M_b = chain_basis(chain, space);
  if (kind == InputKind::PoseVectors) {
    for (std::size_t i = 1; i < chain.vectors.size(); ++i) {
      const Eigen::Vector3d u = to_local(M_b, chain.vectors[i].coords).normalized();
      for (int c = 0; c < 3; ++c) *out++ = u[c];
    }
    return;
  }
  // eq. 6.23–6.24: V = V_end − V_root, the sum of the vectors after the root.
  double length = 0;
  for (std::size_t i = 1; i < chain.vectors.size(); ++i) length += chain.vectors[i].coords.norm();
  const Eigen::Vector3d V = to_local(M_b, chain.endnode - chain.vectors[1].pos) / length;
  for (int c = 0; c < 3; ++c) out[c] = V[c];
}

int window_frame(const InputModel& model, int t, int k, int frames) {
  return std::clamp(t + model.lead - (model.window - 1 - k) * model.spacing, 0, frames - 1);
}

int input_count(const InputModel& model, const std::vector<int>& vectors, int outputs) {
  int per_frame = 0;
  for (int n : vectors) per_frame += chain_feature_count(model.kind, n);
  return input_count_per_frame(model, per_frame, outputs);
}

int input_count_per_frame(const InputModel& model, int per_frame, int outputs) {
  return model.window * per_frame + (model.state_feedback ? per_frame : 0) +
         (model.velocity_feedback ? per_frame : 0) + (model.recurrent ? outputs : 0);
}

}  // namespace sinew
