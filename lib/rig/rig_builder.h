#pragma once
// Building a Rig from hull-gen's hulls and the thesis's joint, muscle and end-effector
// records (rig-import's work; formats/rig.md describes the result).
//
//  - Bodies: one per hull, named as the hull. A body's frame B has the world's axes at rest
//    and its origin at the body's centre of mass; hull, mass properties and locators are
//    stored in B.
//  - Joints: parent and child come from the tree walked from the root body; the joint frame
//    J is the .jnt matrix. Axes by type: revjnt flexion (J's z); sphjnt abduction (J's y)
//    then flexion (J's z); fixjnt none; d6jnt translations x, y, z, then twist (x),
//    abduction (y), flexion (z). Rotation limits default to eq. 4.1–4.4 by the joint's role
//    (finger_joints.h); d6jnt translations default to locked; any axis whose range is
//    [0, 0] is locked and left out.
//  - Muscles: each locator moved onto its body's hull by the ray cast of eq. 4.13–4.16.
//  - Kinematic bodies: the root and every body welded to it by fixjnt, unless listed.

#include <optional>
#include <string>
#include <vector>

#include "lib/geometry/bone_hull.h"
#include "lib/rig/rig.h"
#include "lib/rig/rig_records.h"

namespace sinew {

// A force magnitude F for one muscle group (eq. 4.11).
struct MuscleForce {
  std::string group;
  double newtons = 0;
  SourceLocation source;  // where it was given, for messages
};

struct RigBuildOptions {
  std::string name = "rig";
  double metres_per_unit =
      0.01;  // of the .jnt, .mus and .end records (the thesis's Maya scenes: cm)
  // The root body; empty: the body of the end effector's linkID joint farther from its
  // endlink body. Without either, building fails.
  std::string root;
  // The kinematic bodies; nullopt: the root and every body welded to it by fixjnt.
  std::optional<std::vector<std::string>> kinematic;
  double stiffness = 0.02;  // N·m/rad, spring of every rotation axis, towards the rest pose
  // N·m·s/rad, of every rotation axis. Passive finger joints are damping-dominated; 0.02
  // also helps the physics backend hold the joint limits at its default 4 ms step
  // (docs/decisions/physics-defaults.md).
  double damping = 0.02;
  std::vector<JointSetting> joint_settings;  // overrides, applied in order
  bool couple_dip_pip = false;               // eq. 4.7 for every DIP below a PIP
  double default_height = 0.002;             // m, of locators without a height
  double default_force = 10;                 // N, of muscle groups without a MuscleForce
  std::vector<MuscleForce> forces;
  // Factors on the forces: every group's, and per group by name on top of it.
  double force_scale = 1;
  std::vector<std::pair<std::string, double>> force_scales;
  SourceLocation force_scales_source;  // where they were given, for messages
  // How far outside its hull a locator's foot may lie, as a fraction of the hull's size
  // (its bounding-box diagonal).
  double locator_tolerance = 1e-3;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, -9.81, 0);  // m/s², in W (Maya's y is up)
};

// The rig of `hulls` (metres, world space) joined by `joints`, with `muscles` and the
// optional `end_effector`. Anything inconsistent — a joint or locator naming an unknown
// body, a joint graph that is not a tree, a locator the ray cast cannot place, a setting
// naming an unknown joint, axis or muscle group — is a sinew::Error at the record's
// SourceLocation.
Rig build_rig(const std::vector<BoneHull>& hulls, const std::vector<JointRecord>& joints,
              const std::vector<MuscleGroupRecord>& muscles,
              const std::optional<EndEffectorRecord>& end_effector, const RigBuildOptions& options);

// The steps build_rig shares with the MJCF import (lib/rig/mjcf_rig.h):

// The body of a hull (in W): frame B with W's axes at the hull's centre of mass; hull and
// mass properties moved into B.
Body body_from_hull(const BoneHull& hull);

// Applies `settings` in order (a later one wins), then leaves out every axis locked at 0…0.
// A setting naming a joint or axis the rig lacks, or a fixjnt, is an Error at its source.
void apply_joint_settings(Rig& rig, const std::vector<JointSetting>& settings);

// Marks the `kinematic` bodies (an unknown name is an Error); nullopt: the root and every
// body welded by a fixjnt to a kinematic body.
void mark_kinematic_bodies(Rig& rig, const std::optional<std::vector<std::string>>& kinematic);

}  // namespace sinew
