#include "lib/control/start_pose.h"

#include <algorithm>
#include <cmath>

#include "lib/control/bounded_least_squares.h"
#include "lib/control/inverse_kinematics.h"
#include "lib/control/rig_chain.h"
#include "lib/core/enum_names.h"
#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"
#include "lib/physics/physics_world.h"
#include "lib/rig/forward_kinematics.h"

namespace sinew {
namespace {

const EnumName<StartPose> kStartPoses[] = {{StartPose::Rest, "rest"},
                                           {StartPose::Captured, "captured"}};

// The unit directions of a chain's vectors after the root, in its local frame.
void append_local_directions(const VectorChain& chain, PoseSpace space, Eigen::VectorXd& out,
                             Eigen::Index& at) {
  const Eigen::Matrix3d M_b = chain_basis(chain, space);
  for (std::size_t k = 1; k < chain.vectors.size(); ++k) {
    out.segment<3>(at) = to_local(M_b, chain.vectors[k].coords).normalized();
    at += 3;
  }
}

struct ChainMatch {
  ChainMatch(const Rig& rig, const RigKinematics& kinematics)
      : rig(rig), kinematics(kinematics), placed_q(rest_coordinates(rig)), joint_q(placed_q) {}

  const Rig& rig;
  const RigKinematics& kinematics;  // the rig's, resolved once for every residual
  std::vector<JointCoordinate> coordinates;
  std::vector<RigChain> chains;
  std::vector<PoseSpace> spaces;      // per chain
  Eigen::VectorXd target;             // the frame's local directions, chain after chain
  std::vector<bool> placing;          // the joints that place the chains' bodies (start())
  mutable JointCoordinates placed_q;  // the coordinates X_WB is placed at, rest elsewhere
  mutable JointCoordinates joint_q;   // scratch: the coordinates being placed
  mutable std::vector<Eigen::Isometry3d> X_WB;  // the chains' bodies at placed_q
  mutable std::vector<Eigen::Vector3d> points_W;

  // Places the chains' bodies at rest, the first residual's point of departure.
  void start() {
    std::vector<int> bodies;
    for (const RigChain& chain : chains) {
      for (const RigChainPoint& point : chain.points) bodies.push_back(point.body);
      bodies.push_back(chain.root_body);
    }
    placing = kinematics.joints_to(bodies);
    kinematics.pose(placed_q, rig.bodies.front().X_WB, X_WB, nullptr, &placing);
  }

  // The rig's local directions at coordinates q, less the target's: rig_vector_chain's
  // vectors and chain_basis's frame (the same arithmetic), with only the bodies whose
  // coordinates changed since the last residual placed again.
  Eigen::VectorXd residual(const Eigen::VectorXd& q) const {
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
      joint_q[coordinates[i].joint][coordinates[i].axis] = q[static_cast<Eigen::Index>(i)];
    }
    kinematics.update(joint_q, placed_q, rig.bodies.front().X_WB, false, X_WB, &placing);
    // placed_q becomes joint_q's coordinates; every fitted one of which the next residual
    // overwrites (the others are at rest in both).
    std::swap(placed_q, joint_q);
    Eigen::VectorXd directions(target.size());
    Eigen::Index at = 0;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      rig_chain_points(chains[c], X_WB, points_W);
      const Eigen::Matrix3d M_b = spaces[c] == PoseSpace::LocalRootFrame
                                      ? Eigen::Matrix3d(X_WB[chains[c].root_body].linear())
                                      : root_vector_basis(points_W[1] - points_W[0]);
      for (std::size_t k = 1; k + 1 < points_W.size(); ++k) {
        directions.segment<3>(at) = to_local(M_b, points_W[k + 1] - points_W[k]).normalized();
        at += 3;
      }
    }
    return directions - target;
  }
};

// A rig chain with the frame's chain it is matched to.
struct PosedChain {
  RigChain rig_chain;
  const VectorChain* captured;
  PoseSpace space;
  std::vector<bool> moving;  // per coordinate: whether it moves the chain
};

// Chains that share a coordinate, fitted together: their chains in the rig's order.
struct ChainGroup {
  std::vector<std::size_t> members;  // indices into the posed chains, ascending
  std::vector<bool> moving;          // per coordinate: whether it moves any member
};

// The groups of `posed` that share a coordinate, transitively (a union of the chains'
// coordinate sets), each group's members in the rig's chain order.
std::vector<ChainGroup> coordinate_sharing_groups(const std::vector<PosedChain>& posed) {
  std::vector<ChainGroup> groups;
  for (std::size_t c = 0; c < posed.size(); ++c) {
    ChainGroup joined{{c}, posed[c].moving};
    std::vector<ChainGroup> kept;
    for (ChainGroup& group : groups) {
      bool shared = false;
      for (std::size_t i = 0; i < joined.moving.size(); ++i)
        shared = shared || (group.moving[i] && posed[c].moving[i]);
      if (!shared) {
        kept.push_back(std::move(group));
        continue;
      }
      joined.members.insert(joined.members.end(), group.members.begin(), group.members.end());
      for (std::size_t i = 0; i < joined.moving.size(); ++i)
        joined.moving[i] = joined.moving[i] || group.moving[i];
    }
    std::sort(joined.members.begin(), joined.members.end());
    kept.push_back(std::move(joined));
    groups = std::move(kept);
  }
  return groups;
}

// Levenberg–Marquardt on `match` from the rest pose, within the limits.
Eigen::VectorXd fit_coordinates(const ChainMatch& match) {
  const auto n = static_cast<Eigen::Index>(match.coordinates.size());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  // A unit direction within 1e-6 (about as many radians) of the rest pose's is the rest pose:
  // a BVH's angles, written to six decimals of a degree, miss it by a few 1e-8.
  if (match.residual(q).lpNorm<Eigen::Infinity>() < 1e-6) return q;
  Eigen::VectorXd lower(n), upper(n);
  coordinate_bounds(match.rig, match.coordinates, lower, upper);
  return bounded_least_squares([&match](const Eigen::VectorXd& x) { return match.residual(x); }, q,
                               lower, upper);
}

}  // namespace

std::string start_pose_name(StartPose start) { return enum_name(kStartPoses, start); }

bool parse_start_pose(const std::string& text, StartPose& start) {
  return parse_enum_name(kStartPoses, text, start);
}

Eigen::VectorXd matching_coordinates(const Rig& rig, const MotionFrame& frame) {
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  const std::vector<RigChain> chains = rig_chains(rig);
  const RigKinematics kinematics(rig);
  if (frame.chains.size() < chains.size()) {
    throw Error("the motion's frame " + std::to_string(frame.number) + " has " +
                std::to_string(frame.chains.size()) + " chain(s), the rig " +
                std::to_string(chains.size()));
  }
  // A chain of the frame with its root vector alone (a motion that moves only the base)
  // says nothing of the rig's pose: its rig chain is left out of the match.
  std::vector<PosedChain> posed;
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const VectorChain& captured = frame.chains[c];
    if (captured.vectors.size() < 2) continue;
    if (captured.vectors.size() + 1 != chains[c].points.size()) {
      throw Error("chain " + std::to_string(c + 1) + " of the motion has " +
                  std::to_string(captured.vectors.size()) + " vectors, the rig's " +
                  std::to_string(chains[c].points.size() - 1) + ": it cannot give the rig's pose");
    }
    posed.push_back({chains[c], &captured,
                     captured.R_WR ? PoseSpace::LocalRootFrame : PoseSpace::LocalRootVector,
                     coordinates_moving(rig, coordinates, {chains[c]})});
  }
  // Chains that share no coordinate (the fingers of a hand on a kinematic base) are fitted
  // each on its own, over the coordinates that move it, so that a finger starts exactly where
  // it would in a rig of that finger alone (a fit over every coordinate of the hand rounds
  // differently, and where a clip leaves the limits the fit's path, and its end, follow the
  // rounding: up to 0.02 rad on MyoDM's clips); chains that share one are fitted together.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(coordinates.size()));
  for (const ChainGroup& group : coordinate_sharing_groups(posed)) {
    ChainMatch part(rig, kinematics);
    std::vector<Eigen::Index> fitted_at;  // per coordinate of the part, its place in q
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
      if (!group.moving[i]) continue;
      part.coordinates.push_back(coordinates[i]);
      fitted_at.push_back(static_cast<Eigen::Index>(i));
    }
    Eigen::Index size = 0;
    for (std::size_t c : group.members) {
      part.chains.push_back(posed[c].rig_chain);
      part.spaces.push_back(posed[c].space);
      size += 3 * static_cast<Eigen::Index>(posed[c].captured->vectors.size() - 1);
    }
    part.target.resize(size);
    Eigen::Index at = 0;
    for (std::size_t c : group.members)
      append_local_directions(*posed[c].captured, posed[c].space, part.target, at);
    part.start();
    const Eigen::VectorXd fitted = fit_coordinates(part);
    for (std::size_t i = 0; i < fitted_at.size(); ++i)
      q[fitted_at[i]] = fitted[static_cast<Eigen::Index>(i)];
  }
  return q;
}

Eigen::VectorXd start_coordinates(const Rig& rig, const MotionFrame& frame, StartPose start) {
  return start == StartPose::Captured ? matching_coordinates(rig, frame) : Eigen::VectorXd();
}

std::vector<std::string> start_pose_names() { return enum_names(kStartPoses); }

}  // namespace sinew
