#include "lib/control/inverse_kinematics.h"

#include <cmath>
#include <limits>

#include "lib/control/bounded_least_squares.h"
#include "lib/control/rig_chain.h"
#include "lib/core/error.h"

namespace sinew {

void coordinate_bounds(const Rig& rig, const std::vector<JointCoordinate>& coordinates,
                       Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  const double infinity = std::numeric_limits<double>::infinity();
  lower.setConstant(static_cast<Eigen::Index>(coordinates.size()), -infinity);
  upper.setConstant(static_cast<Eigen::Index>(coordinates.size()), infinity);
  for (std::size_t i = 0; i < coordinates.size(); ++i) {
    const JointAxis& axis = rig.joints[coordinates[i].joint].axes[coordinates[i].axis];
    if (!axis.limited) continue;
    lower[static_cast<Eigen::Index>(i)] = axis.lower;
    upper[static_cast<Eigen::Index>(i)] = axis.upper;
  }
}

FitResidual fit_residual(const std::vector<VectorChain>& captured,
                         const std::vector<VectorChain>& fitted) {
  double angles_squared = 0, distances_squared = 0;
  std::size_t vectors = 0, points = 0;
  FitResidual residual;
  for (std::size_t c = 0; c < captured.size(); ++c) {
    const std::vector<Eigen::Vector3d> p = chain_points(captured[c]), q = chain_points(fitted[c]);
    for (std::size_t k = 0; k < captured[c].vectors.size(); ++k) {
      const Eigen::Vector3d& a = captured[c].vectors[k].coords;
      const Eigen::Vector3d& b = fitted[c].vectors[k].coords;
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      angles_squared += angle * angle;
      residual.max_rad = std::max(residual.max_rad, angle);
      distances_squared += ((p[k + 1] - p.front()) - (q[k + 1] - q.front())).squaredNorm();
      ++vectors;
      ++points;
    }
  }
  if (vectors > 0) residual.rms_rad = std::sqrt(angles_squared / static_cast<double>(vectors));
  if (points > 0)
    residual.points_rms_m = std::sqrt(distances_squared / static_cast<double>(points));
  return residual;
}

std::vector<bool> coordinates_moving(const Rig& rig,
                                     const std::vector<JointCoordinate>& coordinates,
                                     const std::vector<RigChain>& chains) {
  std::vector<bool> moving(coordinates.size(), false);
  for (const RigChain& chain : chains) {
    for (const Joint* joint = rig.joint_to(rig.bodies[chain.bodies.back()].name); joint;
         joint = rig.joint_to(joint->parent)) {
      const int j = static_cast<int>(joint - rig.joints.data());
      for (std::size_t i = 0; i < coordinates.size(); ++i)
        moving[i] = moving[i] || coordinates[i].joint == j;
    }
  }
  return moving;
}

namespace {

// The fit of one frame: x holds the fitted joint coordinates, then the base's. A stage of it
// moves the entries `free` of x (the others held) and counts the target vectors `counted`.
struct CaptureFit {
  CaptureFit(const Rig& rig, const std::vector<RigChain>& chains)
      : rig(rig), chains(chains), base(axis_coordinates(rig.base_joints)), kinematics(rig) {}

  const Rig& rig;
  const std::vector<RigChain>& chains;
  std::vector<JointCoordinate> joints;        // the fitted coordinates of rig.joints
  std::vector<JointCoordinate> base;          // of rig.base_joints: all of them
  std::vector<Eigen::Vector3d> target;        // the captured unit directions, chain after chain
  std::optional<Eigen::Isometry3d> X_W_root;  // where the root is held, if it is
  Eigen::VectorXd x;                          // the whole fit so far
  std::vector<Eigen::Index> free;             // the entries of x this stage moves
  std::vector<bool> counted;                  // per target vector: whether this stage fits it
  RigKinematics kinematics;
  // This stage's counted vectors (their chain points, their index in the chain and in the
  // targets), and the joints that place their bodies; the scratch coordinates and poses a
  // residual fills.
  struct CountedVector {
    const RigChainPoint* from;
    const RigChainPoint* to;
    std::size_t index, target;
  };
  std::vector<CountedVector> ends;
  std::vector<bool> placing;
  std::vector<std::vector<std::size_t>> moved_by;  // per entry of v, the counted vectors it moves
  mutable IkFrame scratch;
  mutable Eigen::VectorXd whole;  // the whole fit at the point being placed (with's output)
  mutable std::vector<Eigen::Isometry3d> X_WB;
  mutable JointCoordinates placed_q;      // the coordinates X_WB was last placed at
  mutable Eigen::Isometry3d placed_root;  // and its root

  IkFrame frame_at(const Eigen::VectorXd& all) const {
    IkFrame frame{rest_coordinates(rig), rest_base_coordinates(rig), {}, X_W_root};
    fill(all, frame);
    return frame;
  }

  void fill(const Eigen::VectorXd& all, IkFrame& frame) const {
    Eigen::Index at = 0;
    for (const JointCoordinate& c : joints) frame.q[c.joint][c.axis] = all[at++];
    for (const JointCoordinate& c : base) frame.q_base[c.joint][c.axis] = all[at++];
  }

  std::vector<VectorChain> rig_chains_at(const IkFrame& frame) const {
    const RigPose pose = fitted_pose(rig, frame);
    std::vector<VectorChain> out;
    for (std::size_t c = 0; c < chains.size(); ++c)
      out.push_back(rig_vector_chain(chains[c], pose.X_WB, static_cast<int>(c)));
    return out;
  }

  // x with v in its free entries, into `all` (sized as x: no allocation when it already is).
  void with(const Eigen::VectorXd& v, Eigen::VectorXd& all) const {
    all = x;
    for (std::size_t i = 0; i < free.size(); ++i) all[free[i]] = v[static_cast<Eigen::Index>(i)];
  }

  // The bodies of the counted vectors placed at v.
  void place(const Eigen::VectorXd& v) const {
    with(v, whole);
    fill(whole, scratch);
    const Eigen::Isometry3d X_W_root_now = X_W_root ? *X_W_root : root_pose(rig, scratch.q_base);
    kinematics.update(scratch.q, placed_q, X_W_root_now,
                      !X_W_root_now.matrix().cwiseEqual(placed_root.matrix()).all(), X_WB,
                      &placing);
    // placed_q becomes scratch.q; the scratch keeps the old coordinates, every fitted one of
    // which the next fill overwrites (the others are at rest in both).
    std::swap(placed_q, scratch.q);
    placed_root = X_W_root_now;
  }

  // Counted vector e's direction against its target, into r: the vector of the rig's chain
  // (rig_vector_chain's, the same arithmetic) from the bodies as placed.
  void end_residual(std::size_t e, Eigen::VectorXd& r) const {
    const CountedVector& end = ends[e];
    const Eigen::Vector3d coords =
        X_WB[end.to->body] * end.to->p_BP_B - X_WB[end.from->body] * end.from->p_BP_B;
    if (coords.squaredNorm() == 0) {
      throw Error("the rig's chain: vector " + std::to_string(end.index) + " (" + end.from->name +
                  " to " + end.to->name + ") has zero length");
    }
    r.segment<3>(3 * static_cast<Eigen::Index>(e)) = coords.normalized() - target[end.target];
  }

  // The counted vectors' directions at v against the targets.
  Eigen::VectorXd residual(const Eigen::VectorXd& v) const {
    place(v);
    Eigen::VectorXd r(3 * static_cast<Eigen::Index>(ends.size()));
    for (std::size_t e = 0; e < ends.size(); ++e) end_residual(e, r);
    return r;
  }

  // bounded_least_squares's partial residual: the vectors that entry i of v moves.
  void moved_residual(const Eigen::VectorXd& v, Eigen::Index i, Eigen::VectorXd& r) const {
    place(v);
    for (const std::size_t e : moved_by[static_cast<std::size_t>(i)]) end_residual(e, r);
  }

  // Fits the entries `entries` of x to the target vectors `vectors`, within the bounds.
  void stage(const std::vector<Eigen::Index>& entries, std::vector<bool> vectors,
             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
    free = entries;
    counted = std::move(vectors);
    ends.clear();
    std::vector<int> bodies;
    std::size_t k = 0;
    for (const RigChain& chain : chains) {
      for (std::size_t i = 0; i + 1 < chain.points.size(); ++i, ++k) {
        if (!counted[k]) continue;
        ends.push_back({&chain.points[i], &chain.points[i + 1], i, k});
        bodies.push_back(chain.points[i].body);
        bodies.push_back(chain.points[i + 1].body);
      }
    }
    placing = kinematics.joints_to(bodies);
    // A base coordinate moves the root and with it every vector; a joint's, the vectors with an
    // end on a body below it.
    moved_by.assign(free.size(), {});
    for (std::size_t e = 0; e < ends.size(); ++e) {
      const std::vector<bool> below = kinematics.joints_to({ends[e].from->body, ends[e].to->body});
      for (std::size_t i = 0; i < free.size(); ++i) {
        const auto entry = static_cast<std::size_t>(free[i]);
        if (entry >= joints.size() || below[static_cast<std::size_t>(joints[entry].joint)])
          moved_by[i].push_back(e);
      }
    }
    scratch = frame_at(x);
    placed_q = scratch.q;
    placed_root = X_W_root ? *X_W_root : root_pose(rig, scratch.q_base);
    kinematics.pose(placed_q, placed_root, X_WB, nullptr, &placing);
    Eigen::VectorXd v(static_cast<Eigen::Index>(free.size())), lo(v.size()), hi(v.size());
    for (std::size_t i = 0; i < free.size(); ++i) {
      v[static_cast<Eigen::Index>(i)] = x[free[i]];
      lo[static_cast<Eigen::Index>(i)] = lower[free[i]];
      hi[static_cast<Eigen::Index>(i)] = upper[free[i]];
    }
    v = bounded_least_squares([this](const Eigen::VectorXd& y) { return residual(y); }, v, lo, hi,
                              [this](const Eigen::VectorXd& y, Eigen::Index i, Eigen::VectorXd& r) {
                                moved_residual(y, i, r);
                              });
    with(v, whole);
    x = whole;
  }
};

}  // namespace

Eigen::VectorXd fitted_coordinates(const Rig& rig, const IkFrame& frame) {
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  Eigen::VectorXd q(static_cast<Eigen::Index>(coordinates.size()));
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = frame.q[coordinates[i].joint][coordinates[i].axis];
  return q;
}

RigPose fitted_pose(const Rig& rig, const IkFrame& frame) {
  return forward_kinematics(rig, frame.q,
                            frame.X_W_root ? *frame.X_W_root : root_pose(rig, frame.q_base));
}

std::vector<IkFrame> fit_rig_to_capture(const Rig& rig, const Motion& capture,
                                        const std::vector<std::vector<std::string>>& chain_names,
                                        const std::string& source,
                                        const std::vector<Eigen::Isometry3d>& root_poses) {
  if (!root_poses.empty() && root_poses.size() != capture.frames.size()) {
    throw Error({source, 0}, "the root is held at " + std::to_string(root_poses.size()) +
                                 " poses for " + std::to_string(capture.frames.size()) + " frames");
  }
  std::vector<RigChain> chains;
  for (const std::vector<std::string>& names : chain_names) chains.push_back(rig_chain(rig, names));
  const std::vector<JointCoordinate> all = joint_coordinates(rig);
  const std::vector<bool> moving = coordinates_moving(rig, all, chains);
  CaptureFit fit(rig, chains);
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (moving[i]) fit.joints.push_back(all[i]);
  }
  // The base joints are free: they place the kinematic root, which goes wherever a capture
  // has it (as a .mot table's columns put it), past their limits too.
  const auto n = static_cast<Eigen::Index>(fit.joints.size() + fit.base.size());
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  Eigen::VectorXd upper = -lower, joint_lower, joint_upper;
  coordinate_bounds(rig, fit.joints, joint_lower, joint_upper);
  lower.head(joint_lower.size()) = joint_lower;
  upper.head(joint_upper.size()) = joint_upper;

  // With several chains on a moving base, the base is fitted to the chains' root vectors
  // alone (they lie on the base), then each chain's own coordinates to its vectors: a chain
  // the rig cannot reach (a finger past its limits) then costs its own fit only, not the
  // base's and every other finger's. One chain fits everything at once. A root held where
  // the replay puts it is not fitted.
  std::vector<std::size_t> first_vector;  // per chain, its first vector's index in the targets
  std::size_t vector_count = 0;
  for (const RigChain& chain : chains) {
    first_vector.push_back(vector_count);
    vector_count += chain.points.size() - 1;
  }
  const bool held = !root_poses.empty();
  const bool staged = chains.size() > 1 && !fit.base.empty() && !held;
  std::vector<Eigen::Index> everything, base_entries;
  const auto fitted_entries = held ? static_cast<Eigen::Index>(fit.joints.size()) : n;
  for (Eigen::Index i = 0; i < fitted_entries; ++i) everything.push_back(i);
  for (std::size_t b = 0; b < fit.base.size(); ++b)
    base_entries.push_back(static_cast<Eigen::Index>(fit.joints.size() + b));
  std::vector<std::vector<Eigen::Index>> chain_entries(chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const std::vector<bool> moves = coordinates_moving(rig, fit.joints, {chains[c]});
    for (std::size_t i = 0; i < fit.joints.size(); ++i) {
      if (moves[i]) chain_entries[c].push_back(static_cast<Eigen::Index>(i));
    }
  }

  std::vector<IkFrame> frames;
  fit.x = Eigen::VectorXd::Zero(n);
  for (const MotionFrame& frame : capture.frames) {
    if (held) fit.X_W_root = root_poses[frames.size()];
    if (frame.chains.size() != chains.size()) {
      throw Error({source, 0}, "frame " + std::to_string(frame.number) + " has " +
                                   std::to_string(frame.chains.size()) +
                                   " chain(s), the rig's fit " + std::to_string(chains.size()));
    }
    fit.target.clear();
    for (std::size_t c = 0; c < chains.size(); ++c) {
      const std::size_t rig_vectors = chains[c].points.size() - 1;
      if (frame.chains[c].vectors.size() != rig_vectors) {
        throw Error({source, 0}, "chain " + std::to_string(c) + " has " +
                                     std::to_string(frame.chains[c].vectors.size()) +
                                     " vectors, the rig's " + std::to_string(rig_vectors) +
                                     ": name the capture's joints that match the rig's chain");
      }
      for (const PoseVector& vector : frame.chains[c].vectors)
        fit.target.push_back(vector.coords.normalized());
    }
    if (!staged) {
      fit.stage(everything, std::vector<bool>(vector_count, true), lower, upper);
    } else {
      std::vector<bool> roots(vector_count, false);
      for (std::size_t first : first_vector) roots[first] = true;
      fit.stage(base_entries, roots, lower, upper);
      for (std::size_t c = 0; c < chains.size(); ++c) {
        if (chain_entries[c].empty()) continue;
        std::vector<bool> own(vector_count, false);
        for (std::size_t k = 0; k + 1 < chains[c].points.size(); ++k)
          own[first_vector[c] + k] = true;
        fit.stage(chain_entries[c], own, lower, upper);
      }
    }
    IkFrame fitted = fit.frame_at(fit.x);
    fitted.residual = fit_residual(frame.chains, fit.rig_chains_at(fitted));
    frames.push_back(std::move(fitted));
  }
  return frames;
}

namespace {

// A coordinate's column name (see ik_table).
std::string column_name(const Joint& joint, const JointAxis& axis) {
  const std::string suffix = "_" + axis.name;
  const bool named_by_axis =
      joint.name == axis.name ||
      (joint.name.size() > suffix.size() &&
       joint.name.compare(joint.name.size() - suffix.size(), suffix.size(), suffix) == 0);
  return joint.axes.size() == 1 && named_by_axis ? joint.name : joint.name + suffix;
}

void append_columns(const std::vector<Joint>& joints, std::vector<std::string>& columns) {
  for (const Joint& joint : joints) {
    for (const JointAxis& axis : joint.axes) columns.push_back(column_name(joint, axis));
  }
}

void append_values(const std::vector<Joint>& joints, const JointCoordinates& q,
                   std::vector<double>& row) {
  const double degrees_per_radian = 180 / std::acos(-1.0);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    for (std::size_t a = 0; a < joints[j].axes.size(); ++a) {
      const bool rotation = joints[j].axes[a].kind == JointAxis::Kind::Rotation;
      row.push_back(q[j][a] * (rotation ? degrees_per_radian : 1.0));
    }
  }
}

}  // namespace

CoordinateTable ik_table(const Rig& rig, const std::vector<IkFrame>& frames, double frame_time,
                         const std::string& source) {
  CoordinateTable table;
  table.source = source;
  table.in_degrees = true;
  append_columns(rig.joints, table.columns);
  append_columns(rig.base_joints, table.columns);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    table.times.push_back(static_cast<double>(k) * frame_time);
    std::vector<double> row;
    append_values(rig.joints, frames[k].q, row);
    append_values(rig.base_joints, frames[k].q_base, row);
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace sinew
