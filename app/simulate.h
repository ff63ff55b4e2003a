#pragma once
// simulate as one call: a rig driven by its muscles in the physics engine (an activation
// table, constant activations, or controller networks replaying a motion), and every output
// of the replay built in memory.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "formats/text_file.h"
#include "lib/control/muscle_tracker.h"
#include "lib/control/start_pose.h"
#include "lib/muscle/muscle_forces.h"
#include "lib/physics/physics_world.h"
#include "lib/simulation/base_motion.h"
#include "lib/simulation/replay.h"

namespace sinew {

struct SimulateRequest {
  std::string rig;  // .rig
  // What drives the muscles: exactly one of an activation table (.sto), constant activations
  // (muscle, a), or controller networks (.net, which need `motion`).
  std::string activations;
  std::vector<std::pair<std::string, double>> activate;
  std::vector<std::string> networks;
  // Or computed muscle control (the tracker) following `motion`, fitted onto the rig.
  bool track = false;
  TrackerSettings tracker;
  // Or no muscles: the joints held to `motion` (fitted onto the rig, smoothed as the tracker's
  // target) at every physics step, the object free (a grasp's captured pose held rigidly).
  bool hold_capture = false;
  std::string
      motion;  // .vec: its frames, frame time and base; the networks' input, the tracker's target
  std::optional<double> duration;  // s (default: the motion's, else the table's, else 1)
  PhysicsOptions physics;          // its frame rate: empty, the motion's (else kDefaultFrameRate)
  MuscleDriveSettings drive;       // muscle model, forces, scales, disabled muscles, noise, seed
  std::string force_scale_curves;  // .sto of force scales over time
  BaseReference base = BaseReference::FirstFrame;
  StartPose start = StartPose::Captured;
  std::vector<std::vector<std::string>> chains;  // of the replayed chains (default: the rig's)
  // The outputs' paths ("-": standard output; empty: not wanted).
  std::string output;  // the replay's vector chains (.vec), in `output_unit`
  std::string output_unit = "m";
  std::string report, bvh, gltf, activations_out, plot, tip_path;
  // The replay against its capture over time (.svg, app/tracking_plot.h); needs `motion`.
  std::string tracking_plot;
  std::string coordinates_out;  // the replay's joint coordinates (.mot, radians)
  bool no_ghost = false;        // the .glb without the captured pose (formats/gltf-replay.md)
  std::string
      track_log;  // the tracker's frames (.sto: needed and unmet torque, muscles at a bound)
  // A grasp (formats/rig.md, "Contacts"): the rig's object in the replay, from its captured
  // first pose, under gravity and the model's contacts, measured against its captured motion
  // (.sto: x y z qw qx qy qz per frame of `motion`); empty: no object, no contacts.
  std::string object_motion;
  std::vector<std::string> pushes;  // "BODY:TIME:FX,FY,FZ:DURATION" (app/grasp.h)
  std::string object_out;           // the replayed object's pose per frame (.sto, as object_motion)
  double object_mass_scale = 1;
  std::function<void(int frame, int frames)> on_frame;  // progress
};

struct SimulateResult {
  Replay replay;
  std::vector<TrackedFrame> tracked;  // the tracker's frames, where it drove the muscles
  // "file:line: warning: ...": the motion's and its fit on the rig.
  std::vector<std::string> warnings;
  std::vector<OutputFile> files;  // every output asked for, in the request's order
};

// Reads the inputs, runs the replay and builds every output; nothing is written. Errors are
// sinew::Errors naming the file or option they come from.
SimulateResult simulate_rig(const SimulateRequest& request);

}  // namespace sinew
