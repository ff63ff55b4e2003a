#include "lib/rig/joint_tree.h"

#include <deque>
#include <functional>

namespace sinew {
namespace {

std::string body_list(const std::vector<BoneHull>& hulls) {
  std::string names;
  for (const BoneHull& hull : hulls) names += (names.empty() ? "" : ", ") + hull.name;
  return names;
}

}  // namespace

int hull_index(const std::vector<BoneHull>& hulls, const std::string& name) {
  for (std::size_t i = 0; i < hulls.size(); ++i) {
    if (hulls[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::array<int, 2>> joint_actors(const std::vector<BoneHull>& hulls,
                                             const std::vector<JointRecord>& joints) {
  std::vector<std::array<int, 2>> actors;
  for (const JointRecord& joint : joints) {
    std::array<int, 2> ends = {hull_index(hulls, joint.actor1), hull_index(hulls, joint.actor2)};
    const std::string* names[2] = {&joint.actor1, &joint.actor2};
    const SourceLocation* sources[2] = {&joint.actor1_source, &joint.actor2_source};
    for (int k = 0; k < 2; ++k) {
      if (ends[k] < 0) {
        throw Error(*sources[k], "joint '" + joint.name + "': unknown body '" + *names[k] +
                                     "' (the hulls are: " + body_list(hulls) + ")");
      }
    }
    actors.push_back(ends);
  }
  return actors;
}

JointTree walk_joint_tree(const std::vector<BoneHull>& hulls,
                          const std::vector<JointRecord>& joints,
                          const std::vector<std::array<int, 2>>& actors, int root) {
  JointTree tree;
  tree.parent.assign(joints.size(), -1);
  tree.child.assign(joints.size(), -1);
  std::vector<bool> reached(hulls.size(), false);
  std::vector<bool> used(joints.size(), false);
  std::function<void(int)> visit = [&](int body) {
    reached[body] = true;
    tree.bodies.push_back(body);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (used[j] || (actors[j][0] != body && actors[j][1] != body)) continue;
      int other = actors[j][0] == body ? actors[j][1] : actors[j][0];
      if (reached[other]) {
        throw Error(joints[j].source, "joint '" + joints[j].name + "' closes a loop: '" +
                                          hulls[body].name + "' and '" + hulls[other].name +
                                          "' are already joined; the joints must form a tree");
      }
      used[j] = true;
      tree.parent[j] = body;
      tree.child[j] = other;
      tree.joints.push_back(static_cast<int>(j));
      visit(other);
    }
  };
  visit(root);
  for (std::size_t i = 0; i < hulls.size(); ++i) {
    if (!reached[i]) {
      throw Error(hulls[i].source, "body '" + hulls[i].name + "' is not joined to the root '" +
                                       hulls[root].name + "' by any joint");
    }
  }
  return tree;
}

int root_from_end_effector(const std::vector<BoneHull>& hulls,
                           const std::vector<JointRecord>& joints,
                           const std::vector<std::array<int, 2>>& actors,
                           const EndEffectorRecord& end_effector) {
  int link = -1;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].name == end_effector.link_joint) link = static_cast<int>(j);
  }
  if (link < 0)
    throw Error(end_effector.link_source,
                "linkID: unknown joint '" + end_effector.link_joint + "'");
  int end = hull_index(hulls, end_effector.end_body);
  if (end < 0) {
    throw Error(end_effector.end_source, "endlink: unknown body '" + end_effector.end_body +
                                             "' (the hulls are: " + body_list(hulls) + ")");
  }
  // Joints from the endlink body to every body, breadth first.
  std::vector<int> distance(hulls.size(), -1);
  std::deque<int> queue = {end};
  distance[end] = 0;
  while (!queue.empty()) {
    int body = queue.front();
    queue.pop_front();
    for (const std::array<int, 2>& ends : actors) {
      for (int k = 0; k < 2; ++k) {
        if (ends[k] == body && distance[ends[1 - k]] < 0) {
          distance[ends[1 - k]] = distance[body] + 1;
          queue.push_back(ends[1 - k]);
        }
      }
    }
  }
  const std::array<int, 2>& ends = actors[link];
  if (distance[ends[0]] < 0) {
    throw Error(end_effector.link_source, "linkID: joint '" + end_effector.link_joint +
                                              "' is not connected to the endlink body '" +
                                              end_effector.end_body + "'");
  }
  return distance[ends[0]] > distance[ends[1]] ? ends[0] : ends[1];
}

}  // namespace sinew
