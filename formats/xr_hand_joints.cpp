#include "formats/xr_hand_joints.h"

#include <map>

namespace sinew {

std::optional<std::vector<int>> xr_hand_parents(const std::vector<std::string>& names,
                                                const std::vector<int>& parents) {
  // Each joint and its parent, wrist first: the thumb has no intermediate phalanx.
  std::vector<std::pair<std::string, std::string>> joints;
  for (const std::string finger :
       {"thumb", "index-finger", "middle-finger", "ring-finger", "pinky-finger"}) {
    std::vector<std::string> bones = {"metacarpal", "phalanx-proximal", "phalanx-intermediate",
                                      "phalanx-distal", "tip"};
    if (finger == "thumb") bones.erase(bones.begin() + 2);
    std::string parent = "wrist";
    for (const std::string& bone : bones) {
      joints.emplace_back(finger + "-" + bone, parent);
      parent = finger + "-" + bone;
    }
  }
  std::map<std::string, int> node_of;
  for (std::size_t n = 0; n < names.size(); ++n) node_of.emplace(names[n], static_cast<int>(n));
  if (!node_of.count("wrist")) return std::nullopt;
  std::vector<int> joint_nodes{node_of.at("wrist")};
  for (const auto& [joint, parent] : joints) {
    if (!node_of.count(joint)) return std::nullopt;
    joint_nodes.push_back(node_of.at(joint));
  }
  for (int node : joint_nodes) {  // flat: no joint node hangs from another
    for (int other : joint_nodes) {
      if (parents[static_cast<std::size_t>(node)] == other) return std::nullopt;
    }
  }
  std::vector<int> remapped = parents;
  for (const auto& [joint, parent] : joints)
    remapped[static_cast<std::size_t>(node_of.at(joint))] = node_of.at(parent);
  return remapped;
}

}  // namespace sinew
