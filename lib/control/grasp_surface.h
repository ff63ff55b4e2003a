#pragma once
// The captured fingers moved onto their object's surface, frame by frame: a target a grasp can
// hold. MyoDM's captured fingers sit up to 27 mm inside their objects (issue 27), so a tracker
// that follows them meets the object's top first and presses it onto the table. At every frame,
// with the object at its captured pose, each of the fingers' contacts with it deeper than
// `depth` is moved out along its normal, to `depth`, by damped least squares on the contacts'
// rows
//   n·J_p·Δq = d + depth     (d: the contact's distance, negative inside; J_p its point's Jacobian)
// repeated as the contacts change, within the joints' limits. The base stays where the capture
// has it (moving it too lifted fewer objects: docs/decisions/grasps.md), so a contact on the
// base itself stays as deep as it is. Frames whose hand does not touch the object are left as
// they are.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/control/inverse_kinematics.h"
#include "lib/physics/physics_world.h"

namespace sinew {

// What the tracker follows where a grasp's object is: the capture as fitted, or the capture
// moved onto the object's surface.
enum class GraspTargets { Capture, Surface };
// "capture" or "surface", and back (false for another name).
std::string grasp_targets_name(GraspTargets targets);
bool parse_grasp_targets(const std::string& text, GraspTargets& targets);
std::vector<std::string> grasp_targets_names();

struct SurfaceSettings {
  double depth = 0.002;   // m: how deep into the object a contact is left (the squeeze)
  int iterations = 20;    // the least-squares rounds per frame, the contacts found again each
  double damping = 1e-5;  // per rad², against the contacts' rows (m; a finger's lever is ~5 cm)
};

// `fit` (fit_rig_to_capture, its roots held where the replay holds them: X_W_root set) with its
// fingers moved onto the surface of the rig's object at `object_poses` (one per frame of
// `fit`), in a world of `physics` (its model contacts on).
std::vector<IkFrame> fit_onto_object_surface(const Rig& rig, const PhysicsOptions& physics,
                                             const std::vector<IkFrame>& fit,
                                             const std::vector<Eigen::Isometry3d>& object_poses,
                                             const SurfaceSettings& settings);

}  // namespace sinew
