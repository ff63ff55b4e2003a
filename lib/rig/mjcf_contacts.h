#pragma once
// The contact shapes and the object of an MJCF model, for rig-import mjcf --contacts and
// --object (formats/rig.md, "Contacts"): each geom that collides, on the rig body it is fixed
// in, on the object, or in the world where its body never moves (a table, the floor).

#include <string>
#include <vector>

#include "lib/rig/mjcf_model.h"
#include "lib/rig/rig.h"

namespace sinew {

// What the contacts' import kept and left out, for the report.
struct MjcfContactReport {
  int on_bodies = 0, on_object = 0, in_world = 0;
  std::vector<std::string> left_out;  // "GEOM: why"
};

// Adds to `rig` the object (the MuJoCo body named `object`; empty: none) and the contact geoms
// of `model`: those of the rig's bodies (`rig_body`: per MuJoCo body, its rig body or −1), of
// the object, and of the bodies welded to the world. A mesh geom keeps the convex hull of its
// vertices (what MuJoCo collides with). The object must be one body outside the rig with
// contact geoms, free: a free joint, or three slides along its frame's x, y, z and then three
// hinges about them at its origin (MyoSuite's MyoDM objects); anything else is an Error at
// the model's file.
void add_mjcf_contacts(const MjcfModel& model, const std::vector<int>& rig_body,
                       const std::string& object, Rig& rig, MjcfContactReport& report);

}  // namespace sinew
