// The WebXR hand's hierarchy from its joint names (formats/xr_hand_joints.h).

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "formats/xr_hand_joints.h"

using namespace sinew;

namespace {

// The 25 joint names in the generic-hand model's node order, then its mesh and its armature.
std::vector<std::string> hand_nodes() {
  std::vector<std::string> names{"wrist"};
  for (const std::string finger :
       {"thumb", "index-finger", "middle-finger", "ring-finger", "pinky-finger"}) {
    for (const std::string bone :
         {"metacarpal", "phalanx-proximal", "phalanx-intermediate", "phalanx-distal", "tip"}) {
      if (finger != "thumb" || bone != "phalanx-intermediate") names.push_back(finger + "-" + bone);
    }
  }
  names.push_back("r_handMeshNode");
  names.push_back("Armature");
  return names;
}

}  // namespace

TEST_CASE("a flat WebXR hand hangs its joints as their names say; any other file as it is") {
  const std::vector<std::string> names = hand_nodes();
  REQUIRE(names.size() == 27);
  const std::vector<int> flat(26, 26);  // every node under the armature (26), itself a root
  std::vector<int> parents = flat;
  parents.push_back(-1);
  const auto hung = xr_hand_parents(names, parents);
  REQUIRE(hung);
  CHECK((*hung)[0] == 26);   // the wrist keeps its parent
  CHECK((*hung)[1] == 0);    // thumb-metacarpal: the wrist
  CHECK((*hung)[3] == 2);    // thumb-phalanx-distal: the proximal phalanx (no intermediate)
  CHECK((*hung)[5] == 0);    // index-finger-metacarpal
  CHECK((*hung)[9] == 8);    // index-finger-tip: the distal phalanx
  CHECK((*hung)[24] == 23);  // pinky-finger-tip
  CHECK((*hung)[25] == 26);  // the mesh node keeps its parent
  CHECK((*hung)[26] == -1);
  std::vector<std::string> missing = names;
  missing[9] = "index-tip";
  CHECK(!xr_hand_parents(missing, parents));
  std::vector<int> nested = *hung;  // already a hierarchy: kept
  CHECK(!xr_hand_parents(names, nested));
}
