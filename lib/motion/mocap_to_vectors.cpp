#include "lib/motion/mocap_to_vectors.h"

#include <algorithm>

#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"

namespace sinew {
namespace {

// A chain resolved to joint indices in the clip, the End Site appended where there is one.
struct ResolvedChain {
  std::vector<int> joints;
  std::vector<std::string> names;
};

int end_site_of(const SkeletonClip& clip, int joint) {
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    if (clip.joints[i].parent == joint && clip.joints[i].end_site) return static_cast<int>(i);
  }
  return -1;
}

ResolvedChain resolve_chain(const SkeletonClip& clip, const std::vector<std::string>& names,
                            const std::map<std::string, std::string>& joint_map,
                            std::size_t number) {
  std::string what = "chain " + std::to_string(number);
  if (names.empty()) throw Error(what + ": no joints named");
  ResolvedChain chain;
  for (const std::string& name : names) {
    auto mapped = joint_map.find(name);
    const std::string& clip_name = mapped == joint_map.end() ? name : mapped->second;
    int index = clip.find_joint(clip_name);
    if (index < 0 || clip.joints[index].end_site) {
      std::string shown = mapped == joint_map.end()
                              ? "'" + name + "'"
                              : "'" + clip_name + "' (mapped from '" + name + "')";
      throw Error({clip.source, 0},
                  what + ": no joint " + shown + "; the joints are: " + clip.joint_names());
    }
    chain.joints.push_back(index);
    chain.names.push_back(clip_name);
  }
  int end = end_site_of(clip, chain.joints.back());
  if (end >= 0) {
    chain.joints.push_back(end);
    chain.names.push_back(clip.joints[end].name);
  }
  if (chain.joints.size() < 2) {
    throw Error({clip.source, 0},
                what + ": '" + names.front() + "' alone has no End Site: name at least two joints");
  }
  return chain;
}

// A joint of the chain that is where the joint before it is in every frame (a zero offset, as
// CMU's RightFingerBase under RightHand) adds no bone: its point is dropped, so that the bone
// before it runs on to the next joint, and a warning says so once. The same joint named twice
// is no such joint: its zero-length vector stays an error.
void merge_zero_offsets(const SkeletonClip& clip, std::size_t c, ResolvedChain& chain,
                        std::vector<std::vector<std::vector<Eigen::Vector3d>>>& points,
                        std::vector<std::string>* warnings) {
  for (std::size_t i = chain.joints.size() - 1; i > 0; --i) {
    if (chain.joints[i] == chain.joints[i - 1]) continue;
    const bool coincide = std::all_of(points.begin(), points.end(), [&](const auto& frame) {
      return (frame[c][i] - frame[c][i - 1]).squaredNorm() == 0;
    });
    if (!coincide || points.empty()) continue;
    if (warnings) {
      warnings->push_back(Error({clip.source, 0}, "warning: chain " + std::to_string(c) +
                                                      ": joint '" + chain.names[i] +
                                                      "' is where '" + chain.names[i - 1] +
                                                      "' is in every frame (a zero offset): "
                                                      "merged into one bone with the next")
                              .describe());
    }
    chain.joints.erase(chain.joints.begin() + static_cast<std::ptrdiff_t>(i));
    chain.names.erase(chain.names.begin() + static_cast<std::ptrdiff_t>(i));
    for (auto& frame : points) frame[c].erase(frame[c].begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (chain.joints.size() < 2) {
    throw Error({clip.source, 0}, "chain " + std::to_string(c) +
                                      ": its joints are all at one "
                                      "point in every frame: no bone to draw");
  }
}

}  // namespace

std::pair<std::size_t, std::size_t> frame_range(std::size_t count, std::optional<long long> first,
                                                std::optional<long long> last,
                                                const std::string& source) {
  if (count == 0) throw Error({source, 0}, "the input has no frames");
  long long begin = first.value_or(1), end = last.value_or(static_cast<long long>(count));
  if (begin < 1 || end < begin || end > static_cast<long long>(count)) {
    throw Error({source, 0}, "frames " + std::to_string(begin) + " to " + std::to_string(end) +
                                 " are not within the input's frames 1 to " +
                                 std::to_string(count));
  }
  return {static_cast<std::size_t>(begin - 1), static_cast<std::size_t>(end)};
}

Motion mocap_to_vectors(const SkeletonClip& clip, const MocapOptions& options,
                        std::vector<std::string>* warnings) {
  if (options.chains.empty()) throw Error("no chain to extract: name one");
  std::vector<ResolvedChain> chains;
  for (std::size_t c = 0; c < options.chains.size(); ++c) {
    chains.push_back(resolve_chain(clip, options.chains[c], options.joint_map, c));
  }
  auto [begin, end] =
      frame_range(clip.frames.size(), options.first_frame, options.last_frame, clip.source);
  SkeletonClip kept = clip;
  kept.frames.assign(clip.frames.begin() + static_cast<std::ptrdiff_t>(begin),
                     clip.frames.begin() + static_cast<std::ptrdiff_t>(end));
  if (options.frame_rate) kept = resample(kept, 1 / *options.frame_rate);

  // points[f][c]: chain c's points at frame f, in metres; R_WR[f][c] its root frame, the root
  // joint's turn from the rest pose, in W (formats/vec.md). The merge below drops points, never
  // a chain's root, so the root frames can be taken first.
  const std::vector<Eigen::Matrix3d> R_WJ_rest = rest_orientations(kept);
  std::vector<std::vector<std::vector<Eigen::Vector3d>>> points(kept.frames.size());
  std::vector<std::vector<Eigen::Matrix3d>> R_WR(kept.frames.size());
  for (std::size_t f = 0; f < kept.frames.size(); ++f) {
    const std::vector<Eigen::Affine3d> X_WJ = world_transforms(kept, f);
    for (const ResolvedChain& chain : chains) {
      points[f].emplace_back();
      for (int joint : chain.joints)
        points[f].back().push_back(X_WJ[joint].translation() / options.units_per_metre);
      const int root = chain.joints.front();
      R_WR[f].push_back(X_WJ[root].rotation() * R_WJ_rest[root].transpose());
    }
  }
  for (std::size_t c = 0; c < chains.size(); ++c)
    merge_zero_offsets(clip, c, chains[c], points, warnings);

  Motion motion;
  motion.frame_time = kept.frame_time;
  for (std::size_t f = 0; f < kept.frames.size(); ++f) {
    MotionFrame frame;
    frame.number = static_cast<long long>(f) + 1;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      frame.chains.push_back(frame_chain(static_cast<int>(c), frame.number, points[f][c],
                                         chains[c].names, R_WR[f][c], clip.source));
    }
    motion.frames.push_back(std::move(frame));
  }
  if (options.mirror_axis) mirror_motion(motion, *options.mirror_axis);
  return motion;
}

VectorChain frame_chain(int id, long long number, const std::vector<Eigen::Vector3d>& points_W,
                        const std::vector<std::string>& names, const Eigen::Matrix3d& R_WR,
                        const std::string& source) {
  std::string what = "frame " + std::to_string(number) + ", chain " + std::to_string(id);
  try {
    VectorChain chain = make_vector_chain(id, points_W, names, what);
    chain.R_WR = R_WR;
    return chain;
  } catch (const Error& e) {
    throw Error({source, 0}, e.what());
  }
}

Motion rework_vectors(const Motion& motion, const MocapOptions& options,
                      const std::string& source) {
  if (!options.chains.empty() || !options.joint_map.empty() || options.frame_rate) {
    throw Error({source, 0},
                "already vector chains: chains, joint maps and resampling need skeletal motion");
  }
  auto [begin, end] =
      frame_range(motion.frames.size(), options.first_frame, options.last_frame, source);
  Motion out;
  out.frame_time = motion.frame_time;
  for (std::size_t f = begin; f < end; ++f) {
    out.frames.push_back(motion.frames[f]);
    out.frames.back().number = static_cast<long long>(f - begin) + 1;
  }
  if (options.mirror_axis) mirror_motion(out, *options.mirror_axis);
  return out;
}

void mirror_motion(Motion& motion, int axis) {
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  S(axis, axis) = -1;
  for (MotionFrame& frame : motion.frames) {
    for (VectorChain& chain : frame.chains) {
      for (PoseVector& vector : chain.vectors) {
        vector.pos = S * vector.pos;
        vector.coords = S * vector.coords;
        vector.angles = direction_angles(vector.coords);
      }
      chain.endnode = S * chain.endnode;
      if (chain.R_WR) chain.R_WR = S * *chain.R_WR * S;
    }
  }
}

}  // namespace sinew
