#include "lib/objectives/motion_objective.h"

#include <algorithm>
#include <cmath>

#include "lib/core/error.h"

namespace sinew {
namespace {

const double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector3d> after_root(std::vector<Eigen::Vector3d> angles) {
  angles.erase(angles.begin());
  return angles;
}

}  // namespace

const std::vector<std::string>& objective_term_names() {
  static const std::vector<std::string> names = {"pose", "end-effector", "variety", "velocity",
                                                 "effort"};
  return names;
}

double pose_error(const std::vector<Eigen::Vector3d>& angles_captured,
                  const std::vector<Eigen::Vector3d>& angles_simulated) {
  return rms_differential(angles_captured, angles_simulated);
}

double end_effector_error(const Eigen::Vector3d& E_m, double reach_m, const Eigen::Vector3d& E_d,
                          double reach_d) {
  const double xi_mag = std::abs(E_m.norm() / reach_m - E_d.norm() / reach_d);  // eq. 5.30
  const double xi_dir =
      epsilon_prime(angle_differences(direction_angles(E_m), direction_angles(E_d)));  // eq. 5.31
  return xi_mag + xi_dir;                                                              // eq. 5.32
}

double mean_movement(const std::vector<std::vector<Eigen::Vector3d>>& angles, int d) {
  if (static_cast<int>(angles.size()) <= d) return 0;
  double sum = 0;
  for (std::size_t f = 0; f + d < angles.size(); ++f)
    sum += rms_differential(angles[f], angles[f + d]);  // eq. 5.34
  return sum / static_cast<double>(angles.size() - d);
}

double variety_penalty(double captured_movement, double simulated_movement) {
  return std::max(0.0, captured_movement - simulated_movement);
}

MotionObjective::MotionObjective(const Motion& captured, const ObjectiveSettings& settings,
                                 double frame_time)
    : settings_(settings), frame_time_(captured.frame_time.value_or(frame_time)) {
  if (captured.frames.size() < 2) throw Error("a motion to train on needs at least two frames");
  if (settings.variety_offset < 1) throw Error("the variety offset d must be at least one frame");
  if (!(frame_time_ > 0)) throw Error("the motion's frame time must be positive");
  for (const MotionFrame& frame : captured.frames) captured_.push_back(measure(frame.chains));
  captured_movement_ = movement(captured_, settings.variety_offset);
}

MotionObjective::FrameMeasures MotionObjective::measure(
    const std::vector<VectorChain>& chains) const {
  FrameMeasures m;
  for (const VectorChain& chain : chains) {
    if (chain.vectors.size() < 2)
      throw Error("a chain to train on needs at least two vectors: the root and one more");
    const Eigen::Matrix3d M_b = chain_basis(chain, settings_.space);
    m.pose_angles.push_back(after_root(chain_angles(chain, settings_.space)));
    m.parent_angles.push_back(after_root(chain_angles_in_parent_frames(chain)));
    std::vector<Eigen::Vector3d> directions;
    double reach = 0;
    for (std::size_t i = 1; i < chain.vectors.size(); ++i) {
      directions.push_back(to_local(M_b, chain.vectors[i].coords).normalized());
      reach += chain.vectors[i].coords.norm();
    }
    m.directions.push_back(std::move(directions));
    m.end_effector.push_back(to_local(M_b, chain.endnode - chain.vectors[1].pos));
    m.reach.push_back(reach);
  }
  return m;
}

double MotionObjective::movement(const std::vector<FrameMeasures>& frames, int d) {
  // every chain's vectors together, frame by frame
  std::vector<std::vector<Eigen::Vector3d>> angles;
  for (const FrameMeasures& frame : frames) {
    std::vector<Eigen::Vector3d> all;
    for (const std::vector<Eigen::Vector3d>& chain : frame.parent_angles)
      all.insert(all.end(), chain.begin(), chain.end());
    angles.push_back(std::move(all));
  }
  return mean_movement(angles, d);
}

ObjectiveTerms MotionObjective::terms(
    const std::vector<std::vector<VectorChain>>& simulated) const {
  if (simulated.size() != captured_.size()) {
    throw Error("the simulated motion has " + std::to_string(simulated.size()) +
                " frames, the captured one " + std::to_string(captured_.size()));
  }
  std::vector<FrameMeasures> sim;
  sim.reserve(simulated.size());
  for (const std::vector<VectorChain>& chains : simulated) {
    if (chains.size() != captured_.front().pose_angles.size()) {
      throw Error("the simulated motion has " + std::to_string(chains.size()) +
                  " chains, the captured one " +
                  std::to_string(captured_.front().pose_angles.size()));
    }
    sim.push_back(measure(chains));
  }
  const std::size_t frames = captured_.size();
  const std::size_t chains = captured_.front().pose_angles.size();
  ObjectiveTerms t;
  double velocity_sum = 0;
  std::size_t velocity_count = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t c = 0; c < chains; ++c) {
      const FrameMeasures& a = captured_[f];
      const FrameMeasures& b = sim[f];
      if (f > 0) {
        t.pose += pose_error(a.pose_angles[c], b.pose_angles[c]);
        t.end_effector +=
            end_effector_error(a.end_effector[c], a.reach[c], b.end_effector[c], b.reach[c]);
      }
      if (f + 1 < frames) {
        for (std::size_t i = 0; i < a.directions[c].size(); ++i) {
          const Eigen::Vector3d captured_change =
              captured_[f + 1].directions[c][i] - a.directions[c][i];
          const Eigen::Vector3d simulated_change = sim[f + 1].directions[c][i] - b.directions[c][i];
          velocity_sum += (simulated_change - captured_change).squaredNorm();
          ++velocity_count;
        }
      }
    }
  }
  const double compared = static_cast<double>((frames - 1) * chains);
  t.pose /= compared;
  t.end_effector /= compared;
  t.velocity = std::sqrt(velocity_sum / static_cast<double>(velocity_count)) / frame_time_;
  t.variety = variety_penalty(captured_movement_, movement(sim, settings_.variety_offset));
  return t;
}

ObjectiveTerms MotionObjective::failure_terms() const {
  ObjectiveTerms t;
  t.pose = kPi;
  t.end_effector = kPi + 1;
  t.variety = captured_movement_;
  t.velocity = 2 / frame_time_;
  t.effort = 1;
  return t;
}

double MotionObjective::error(const ObjectiveTerms& t) const {
  const ObjectiveWeights& w = settings_.weights;
  return w.pose * t.pose + w.end_effector * t.end_effector + w.variety * t.variety +
         w.velocity * t.velocity + w.effort * t.effort;
}

}  // namespace sinew
