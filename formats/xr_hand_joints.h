#pragma once
// The WebXR / OpenXR hand joints (wrist, thumb-metacarpal, ..., pinky-finger-tip: the WebXR Hand
// Input spec's 25 names). Hand models of that convention (@webxr-input-profiles/assets'
// generic-hand) hang every joint node flat from the armature: the hierarchy is only in the names.

#include <optional>
#include <string>
#include <vector>

namespace sinew {

// The parent each node should have where `names` (one per node) hold all 25 joint names and none
// of those nodes hangs from another of them (`parents`: each node's parent, −1 for a root): per
// node, its joint's parent node by the convention (a metacarpal's the wrist's, a phalanx's the
// bone's before it), or its own parent for the wrist and every other node. nullopt where the
// file is not such a flat hand (it keeps its own hierarchy).
std::optional<std::vector<int>> xr_hand_parents(const std::vector<std::string>& names,
                                                const std::vector<int>& parents);

}  // namespace sinew
