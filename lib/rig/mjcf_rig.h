#pragma once
// A rig from a MuJoCo model (rig-import --mjcf IN.xml; formats/rig.md, "MJCF import"):
//
//  - Root: the body given, else the hand's base: the nearest common ancestor of the
//    model's fingers (the unbranched chains of bodies below a branching body that hold a
//    joint), then up through bodies without joints to the first body that has joints of
//    its own. On MyoHand: the lunate (carpals and metacarpals 2–5 are welded to it). Only
//    the root's subtree is kept, and with `fingers` only the fingers holding those bodies
//    move (the others keep their welded metacarpals in the base).
//    The root's own joints and those above it become the rig's base joints
//    (Rig::base_joints): not simulated, they place the root, so that a motion's wrist
//    columns move the kinematic base.
//  - Bodies: per kept body, the convex hull of its mesh geoms' vertices (cut to a vertex
//    budget if asked), with mass properties from the exact hull's volume at the density (or
//    the model's own inertial values);
//    frame B has W's axes at the centre of mass, as every rig body (rig.h).
//  - Joints: per kept body but the root, one rig joint holding all its MuJoCo hinges and
//    slides as axes, in their MJCF order (MuJoCo composes a body's joints the same way), its
//    frame J at their shared anchor with W's axes at rest, like the bodies' frames (so a
//    chain's root frame is the same taken from its first joint or from that joint's body),
//    an axis's direction the MJCF axis turned into W; ranges from the model; springs (by
//    default by the joint's place along its finger, finger_stiffness()) and dampers from
//    the options, not the model's (formats/rig.md). No joints: a fixjnt (a weld). Names: one
//    MuJoCo joint keeps its name, and its axis is named after the name's last '_' ("pm2_flexion",
//    axis "flexion"); several whose names share a prefix ending in '_' are one joint named
//    by the prefix, axes by the rest ("mcp2_flexion", "mcp2_abduction": joint "mcp2", axes
//    "flexion", "abduction"); otherwise the joint is named as the body and the axes keep the
//    MuJoCo names. So a motion table's column <joint>_<axis> (or <joint> for one axis) is
//    the MuJoCo joint's name.
//  - Muscles: per actuator that drives a spatial tendon, one muscle of one strand, named as
//    the actuator, force F = the actuator's (a muscle's peak force) × force_scale. The path:
//    the tendon's sites, and where it touches a wrapping geom at the reference pose (see
//    lib/physics/mujoco_import.h), those points as via points on the geom's body. A point
//    on a body above the root moves onto the root where it lies at rest; a muscle that
//    runs over another body the rig leaves out (a finger left out) is left out. Each point becomes
//    a locator whose tendon point is the point itself (ray_hull.h's
//    locator_for_tendon_point). A muscle whose locators all end up on kinematic bodies
//    could move nothing and is left out.
//  - Kinematic: the given bodies, else the root and every body welded to it.
//  - End effector (optional): on the named body, at the site given (on the body or on a
//    body welded to it), else at the body's one site that no tendon uses, where it has
//    exactly one (MyoHand's fingertip sites, IFtip ..., where MyoDM's captures end), else at
//    its hull vertex farthest from its joint's origin (a fingertip); its chain starts at the
//    joint into the finger's first body (the top of the unbranched chain that holds the
//    body): on MyoHand's index finger the weld of the metacarpal, so that the chain's first vector
//    is the metacarpal, which moves with the kinematic base, as the thesis's forefinger chain
//    starts at its wrist joint.

#include <optional>
#include <string>
#include <vector>

#include "lib/geometry/bone_hull.h"
#include "lib/rig/mjcf_contacts.h"
#include "lib/rig/mjcf_model.h"
#include "lib/rig/rig.h"
#include "lib/rig/rig_builder.h"

namespace sinew {

// An end effector to import: its body, and the model's site at its point.
struct MjcfEndEffector {
  std::string body;
  std::string site =
      "";  // empty: the body's one site no tendon uses, if just one, else its farthest hull vertex
};

struct MjcfRigOptions {
  std::string name = "rig";
  std::string root;  // empty: the hand's base (see above)
  // Bodies whose fingers to keep (one finger, or a few, for a network of its own); empty:
  // every finger. The others' moving bodies (from their first joint on) are left out, and so
  // are the muscles that run over them; their welded bodies (metacarpals) stay in the base.
  std::vector<std::string> fingers;
  std::optional<std::vector<std::string>>
      kinematic;  // nullopt: the root and the bodies welded to it
  enum class Inertia { Mesh, Model };
  Inertia inertia = Inertia::Mesh;
  HullOptions hull;  // density (with Inertia::Mesh) and vertex budget of the bones' hulls
  // N·m/rad, of every rotation axis; nullopt: by the joint's place along its finger
  // (finger_stiffness()).
  std::optional<double> stiffness;
  double damping = RigBuildOptions().damping;  // N·m·s/rad, of every rotation axis
  // Every axis's damping and spring stiffness the model's own (its <joint damping, stiffness>)
  // in place of `stiffness` and `damping` above: MyoHand as shipped.
  bool model_joint_dynamics = false;
  std::vector<JointSetting> joint_settings;  // overrides, applied in order
  // Each muscle's F: its own given (`forces`, newtons), else `force` for every muscle, else
  // the actuator's own; then times `force_scale` and its own factor in `force_scales`.
  std::vector<MuscleForce> forces;
  std::optional<double> force;
  double force_scale = 1;
  std::vector<std::pair<std::string, double>> force_scales;
  SourceLocation force_scales_source;          // where they were given, for messages
  std::vector<MjcfEndEffector> end_effectors;  // one fingertip each, in order; empty: none
  // How far outside its hull a point may lie and still count as on it, as a fraction of
  // the hull's size (its bounding-box diagonal).
  double locator_tolerance = 1e-3;
  // The model's contact geoms (lib/rig/mjcf_contacts.h), and the body a grasp holds (its
  // name; empty: none, and contact geoms only with `contacts`).
  bool contacts = false;
  std::string object;
};

// The default spring of a rotation axis of the `place`-th moving joint along a finger, from
// its base (1: the MCP, or the thumb's CMC; 2: the PIP, the thumb's MP; 3 and on: the DIP,
// IP): 0.1, 0.05, 0.02 N·m/rad. Stiffer towards the palm, as passive finger joints are: with
// one spring for all, every flexor (moment arms about 9 : 6 : 4 mm at MCP : PIP : DIP on
// MyoHand's index finger) bends the MCP first, and a capture's PIP-led grasps are out of
// reach (formats/rig.md, "MJCF import").
double finger_stiffness(int place);

// What the import left out or moved, for the user and the tests.
struct MjcfRigReport {
  std::string root;
  std::vector<std::string> left_out_bodies;  // outside the root's subtree, MuJoCo order
  std::vector<std::string> root_joints;  // the joints at and above the root: the rig's base joints
  // Per rig coordinate: the rig joint, its axis, and the MuJoCo joint it came from.
  struct Coordinate {
    std::string joint, axis, mjcf_joint;
  };
  std::vector<Coordinate> coordinates;
  // Per rig muscle: the MuJoCo tendon it follows (muscle i of the rig, strand 0).
  std::vector<std::string> muscle_tendons;
  std::vector<std::string> left_out_muscles;  // "NAME: why"
  int points_moved_to_root = 0;               // path points outside the kept subtree
  int wrap_points = 0;                        // via points from wrapping geoms
  int wraps_untouched = 0;                    // wrapping geoms the reference path did not touch
  // Per end effector, in order: how far its point lies from its body's hull vertex farthest
  // from its joint (m; 0 at that vertex), and, when it lies at that vertex because the body
  // has several sites that no tendon uses, those sites (the import does not guess).
  struct EndPoint {
    double from_farthest_vertex = 0;
    std::vector<std::string> candidate_sites;
  };
  std::vector<EndPoint> end_points;
  std::optional<MjcfContactReport> contacts;  // with contacts or an object
};

// The rig of `model`. Anything the rig cannot hold — a ball or free joint or a joint with a
// non-zero rest position (ref) in the kept subtree, joints of one body with different
// anchors, a kept body without a mesh, an unknown root, kinematic body, end-effector body,
// end-effector site (or one on another body), joint setting or muscle force, a muscle without
// a force — is a sinew::Error at the file.
Rig rig_from_mjcf(const MjcfModel& model, const MjcfRigOptions& options,
                  MjcfRigReport* report = nullptr);

}  // namespace sinew
