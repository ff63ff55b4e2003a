#pragma once
// Rigs built in code for the tests of the physics backend and the simulation loop.

#include "lib/rig/rig.h"

namespace sinew::test {

// A box finger like the thesis's forefinger: a kinematic base box, then proximal, middle and
// distal phalanges (4, 2.5 and 2 cm long, 1 cm square, bone density) along −x, joined by
// hinges about z ("MCP", "PIP", "DIP", axis "flexion", limits 0–90°, 0–110°, 0–90°;
// flexion turns the finger towards −y, the palm). Springs 0.02 N·m/rad, damping
// 0.002 N·m·s/rad. Muscles (F = 10 N): "flexor" under the phalanges and "extensor" above
// them, both from the base to the distal phalanx, locators 5 mm off the bone. Gravity −y.
Rig box_finger();

// Two box fingers on one base: box_finger's, then a copy 3 cm along +z whose bodies, joints
// and muscles are named as the first's with a "2" ("Proximal2", "MCP2", "flexor2"; the base
// is shared), with end effectors "tip" and "tip2", one chain each.
Rig two_box_fingers();

}  // namespace sinew::test
