#include "lib/motion/rig_motion.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/motion/frame_limit.h"

namespace sinew {

namespace {

// The (joint, axis) of `joints` that an MJCF import named after the model's joint `column`:
// an axis of that name on a joint named as its body (a body of several MuJoCo joints without a
// shared prefix, lib/rig/mjcf_rig.h), where exactly one is; else (−1, −1).
std::pair<int, int> model_joint_axis(const std::vector<Joint>& joints, const std::string& column) {
  std::pair<int, int> match{-1, -1};
  int found = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name != joints[j].child) continue;
    for (std::size_t a = 0; a < joints[j].axes.size(); ++a) {
      if (joints[j].axes[a].name != column) continue;
      match = {static_cast<int>(j), static_cast<int>(a)};
      ++found;
    }
  }
  return found == 1 ? match : std::pair<int, int>{-1, -1};
}

// Per column, the (joint, axis) of `joints` it names, or (−1, −1); two columns naming one
// coordinate are an Error.
std::vector<std::pair<int, int>> match_columns(const std::vector<Joint>& joints,
                                               const std::vector<std::string>& columns) {
  std::vector<std::pair<int, int>> matches;
  for (const std::string& column : columns) {
    std::pair<int, int> match{-1, -1};
    for (std::size_t j = 0; j < joints.size() && match.first < 0; ++j) {
      const Joint& joint = joints[j];
      for (std::size_t a = 0; a < joint.axes.size(); ++a) {
        bool named = column == joint.name + "_" + joint.axes[a].name ||
                     column == joint.name + "." + joint.axes[a].name ||
                     (joint.axes.size() == 1 && column == joint.name);
        if (named) match = {static_cast<int>(j), static_cast<int>(a)};
      }
    }
    if (match.first < 0) match = model_joint_axis(joints, column);
    if (match.first >= 0) {
      for (std::size_t c = 0; c < matches.size(); ++c) {
        if (matches[c] == match)
          throw Error("columns '" + columns[c] + "' and '" + column +
                      "' drive the same coordinate");
      }
    }
    matches.push_back(match);
  }
  return matches;
}

// The values of `matches`' coordinates at row `k`, in q (shaped as the joints' axes).
void set_coordinates(const std::vector<Joint>& joints, const CoordinateTable& table,
                     const std::vector<std::pair<int, int>>& matches, std::size_t k,
                     JointCoordinates& q) {
  const double radians_per_degree = std::acos(-1.0) / 180;
  for (std::size_t c = 0; c < matches.size(); ++c) {
    auto [joint, axis] = matches[c];
    if (joint < 0) continue;
    bool rotation = joints[joint].axes[axis].kind == JointAxis::Kind::Rotation;
    q[joint][axis] = table.rows[k][c] * (rotation && table.in_degrees ? radians_per_degree : 1.0);
  }
}

}  // namespace

CoordinateColumns match_coordinate_columns(const Rig& rig,
                                           const std::vector<std::string>& columns) {
  CoordinateColumns result;
  result.coordinate = match_columns(rig.joints, columns);
  result.base_coordinate = match_columns(rig.base_joints, columns);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (result.coordinate[c].first < 0 && result.base_coordinate[c].first < 0)
      result.unused.push_back(columns[c]);
  }
  return result;
}

std::string coordinate_column(const std::vector<Joint>& joints, const Joint& joint,
                              const JointAxis& axis) {
  const int a = static_cast<int>(&axis - joint.axes.data());
  if (model_joint_axis(joints, axis.name) ==
      std::pair<int, int>{static_cast<int>(&joint - joints.data()), a})
    return axis.name;  // the model's joint name (match_columns reads it back)
  const std::string end = "_" + axis.name;
  const bool named_by_axis =
      joint.name.size() > end.size() &&
      joint.name.compare(joint.name.size() - end.size(), end.size(), end) == 0;
  const bool one = joint.axes.size() == 1 && (named_by_axis || joint.name == axis.name);
  return one ? joint.name : joint.name + end;
}

CoordinateTable coordinate_table(const Rig& rig, const std::vector<double>& times,
                                 const std::vector<Eigen::VectorXd>& positions) {
  CoordinateTable table;
  for (const Joint& joint : rig.joints) {  // joint_coordinates' order: joints, then their axes
    for (const JointAxis& axis : joint.axes)
      table.columns.push_back(coordinate_column(rig.joints, joint, axis));
  }
  table.times = times;
  for (const Eigen::VectorXd& q : positions) table.rows.emplace_back(q.data(), q.data() + q.size());
  return table;
}

JointCoordinates coordinates_at(const Rig& rig, const CoordinateTable& table,
                                const CoordinateColumns& columns, std::size_t k) {
  JointCoordinates q = rest_coordinates(rig);
  set_coordinates(rig.joints, table, columns.coordinate, k, q);
  return q;
}

Eigen::Isometry3d root_pose_at(const Rig& rig, const CoordinateTable& table,
                               const CoordinateColumns& columns, std::size_t k) {
  JointCoordinates q = rest_base_coordinates(rig);
  set_coordinates(rig.base_joints, table, columns.base_coordinate, k, q);
  return root_pose(rig, q);
}

namespace {

// The table at times first + k / rate, each coordinate interpolated linearly.
CoordinateTable resample_table(const CoordinateTable& table, double rate) {
  CoordinateTable out = table;
  out.times.clear();
  out.rows.clear();
  const double start = table.times.front(), end = table.times.back();
  const double frames = std::floor((end - start) * rate + 1e-9) + 1;
  check_frame_count(frames, end - start, rate, {table.source, 0});
  const auto count = static_cast<std::size_t>(frames);
  std::size_t i = 0;
  for (std::size_t k = 0; k < count; ++k) {
    double t = std::min(start + static_cast<double>(k) / rate, end);
    while (i + 2 < table.times.size() && table.times[i + 1] <= t) ++i;
    std::vector<double> row = table.rows[i];
    if (i + 1 < table.times.size()) {
      double u = std::clamp((t - table.times[i]) / (table.times[i + 1] - table.times[i]), 0.0, 1.0);
      for (std::size_t c = 0; c < row.size(); ++c) row[c] += u * (table.rows[i + 1][c] - row[c]);
    }
    out.times.push_back(t);
    out.rows.push_back(std::move(row));
  }
  return out;
}

// Per chain: its joints' indices, and the end effector it ends at (null: none).
struct ResolvedChain {
  std::vector<int> joints;
  std::vector<std::string> names;
  const EndEffector* end_effector = nullptr;
};

ResolvedChain resolve_rig_chain(const Rig& rig, const std::vector<std::string>& names,
                                std::size_t number, const std::string& source) {
  ResolvedChain chain;
  std::string what = "chain " + std::to_string(number);
  for (const std::string& name : names) {
    const Joint* joint = rig.find_joint(name);
    if (!joint) {
      std::string joints;
      for (const Joint& j : rig.joints) joints += (joints.empty() ? "" : ", ") + j.name;
      throw Error({source, 0}, what + ": rig '" + rig.name + "' has no joint '" + name +
                                   "'; its joints are: " + joints);
    }
    chain.joints.push_back(static_cast<int>(joint - rig.joints.data()));
    chain.names.push_back(name);
  }
  const Joint& last = rig.joints[chain.joints.back()];
  chain.end_effector = rig.end_effector_on(last.child);
  if (chain.end_effector) chain.names.push_back(chain.end_effector->name);
  if (chain.names.size() < 2) {
    throw Error({source, 0},
                what + ": '" + names.front() +
                    "' alone does not carry the end effector: name at least two joints");
  }
  return chain;
}

}  // namespace

Motion rig_motion_to_vectors(const Rig& rig, const CoordinateTable& table,
                             const MocapOptions& options,
                             std::vector<std::string>* unused_columns) {
  if (options.chains.empty()) throw Error("no chain to extract: name one");
  for (std::size_t c = 0; c < options.chains.size(); ++c)
    resolve_rig_chain(rig, options.chains[c], c, table.source);
  CoordinateColumns columns = match_coordinate_columns(rig, table.columns);
  if (unused_columns) *unused_columns = columns.unused;
  if (columns.unused.size() == table.columns.size()) {
    throw Error({table.source, 0}, "no column names a coordinate of rig '" + rig.name +
                                       "' (<joint>_<axis>, <joint>.<axis>, or <joint>)");
  }
  auto [begin, end] =
      frame_range(table.rows.size(), options.first_frame, options.last_frame, table.source);
  CoordinateTable kept = table;
  kept.times.assign(table.times.begin() + static_cast<std::ptrdiff_t>(begin),
                    table.times.begin() + static_cast<std::ptrdiff_t>(end));
  kept.rows.assign(table.rows.begin() + static_cast<std::ptrdiff_t>(begin),
                   table.rows.begin() + static_cast<std::ptrdiff_t>(end));
  if (options.frame_rate) kept = resample_table(kept, *options.frame_rate);

  Motion motion;
  if (options.frame_rate) {
    motion.frame_time = 1 / *options.frame_rate;
  } else if (kept.times.size() > 1) {
    double step =
        (kept.times.back() - kept.times.front()) / static_cast<double>(kept.times.size() - 1);
    bool uniform = true;
    // Tables often write times to six decimals: uniform within 1e-4 of a step.
    for (std::size_t k = 1; k < kept.times.size(); ++k)
      uniform = uniform && std::abs(kept.times[k] - kept.times[k - 1] - step) <= 1e-4 * step;
    if (uniform) motion.frame_time = step;
  }
  std::vector<RigPose> poses;
  for (std::size_t k = 0; k < kept.rows.size(); ++k)
    poses.push_back(forward_kinematics(rig, coordinates_at(rig, kept, columns, k),
                                       root_pose_at(rig, kept, columns, k)));
  motion.frames =
      rig_poses_to_vectors(rig, poses, motion.frame_time, options.chains, table.source).frames;
  if (options.mirror_axis) mirror_motion(motion, *options.mirror_axis);
  return motion;
}

Motion rig_poses_to_vectors(const Rig& rig, const std::vector<RigPose>& poses,
                            std::optional<double> frame_time,
                            const std::vector<std::vector<std::string>>& chain_names,
                            const std::string& source) {
  std::vector<ResolvedChain> chains;
  for (std::size_t c = 0; c < chain_names.size(); ++c)
    chains.push_back(resolve_rig_chain(rig, chain_names[c], c, source));
  Motion motion;
  motion.frame_time = frame_time;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const RigPose& pose = poses[k];
    MotionFrame frame;
    frame.number = static_cast<long long>(k) + 1;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      std::vector<Eigen::Vector3d> points_W;
      for (int joint : chains[c].joints) points_W.push_back(pose.X_WJ[joint].translation());
      if (const EndEffector* end = chains[c].end_effector)
        points_W.push_back(pose.X_WB[rig.body_index(end->body)] * end->p_BE_B);
      // The root bone's frame: the body the chain's first vector lies on, the first joint's
      // child (world axes at rest, as a BVH joint's; see formats/rig.md).
      int root_body = rig.body_index(rig.joints[chains[c].joints.front()].child);
      frame.chains.push_back(frame_chain(static_cast<int>(c), frame.number, points_W,
                                         chains[c].names, pose.X_WB[root_body].linear(), source));
    }
    motion.frames.push_back(std::move(frame));
  }
  return motion;
}

std::vector<std::vector<std::string>> end_effector_chains(const Rig& rig) {
  if (rig.end_effectors.empty())
    throw Error("rig '" + rig.name +
                "' has no end effector to end a chain at: name the chain's joints");
  std::vector<std::vector<std::string>> chains;
  for (const EndEffector& end : rig.end_effectors) {
    // Up from the end effector's body to the linkID joint, then reversed.
    std::vector<std::string> chain;
    for (const Joint* joint = rig.joint_to(end.body); joint; joint = rig.joint_to(joint->parent)) {
      chain.push_back(joint->name);
      if (joint->name == end.chain_start_joint) break;
    }
    if (chain.empty() || chain.back() != end.chain_start_joint) {
      throw Error("rig '" + rig.name + "': end effector " + end.name + "'s linkID joint '" +
                  end.chain_start_joint + "' is not on the way from the root to its body " +
                  end.body + ": name the chain's joints");
    }
    chains.emplace_back(chain.rbegin(), chain.rend());
  }
  return chains;
}

std::string chain_end_name(const Rig& rig, const std::vector<std::string>& joints) {
  const Joint* last = joints.empty() ? nullptr : rig.find_joint(joints.back());
  if (!last) throw Error("rig '" + rig.name + "': a chain needs a last joint the rig has");
  const EndEffector* end = rig.end_effector_on(last->child);
  return end ? end->name : last->name;
}

}  // namespace sinew
