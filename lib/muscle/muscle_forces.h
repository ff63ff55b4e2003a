#pragma once
// The locator muscle models: from the bodies' poses and each muscle's tension, the point
// forces the muscles exert on the bodies. Pure functions: the caller hands the forces to
// PhysicsWorld::apply_forces.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/paths/muscle_paths.h"
#include "lib/physics/point_force.h"

namespace sinew {

enum class MuscleModel {
  // The thesis (§4.3.4, fig. 4.13, eq. 4.12): at every locator a force tension·(n̂ + t̂), n̂ its
  // outward normal, t̂ towards the preceding locator (none at the origin).
  Thesis,
  // Via points: the tendon's tension along each path segment, pulling its two ends towards
  // each other, equal and opposite on the two bodies it joins. Conserves momentum. A segment
  // that passes over the joint between its two bodies is held on the bone there (wrapped over
  // a cylinder on the joint's axis, joint_wrap.h), so that it keeps its rest moment arm as the
  // joint bends.
  ViaPoint,
  // Via points joined by straight segments only, never wrapped: a segment across a joint
  // loses its moment arm as the joint bends (and turns it back past about 74° on the
  // sample's MCP).
  Straight,
  // Via points wrapped as MuJoCo wraps the MJCF export's tendons (joint_wrap.h): the via-point
  // model's cylinders, without its pulley on a bend's concave side. The export driven in plain
  // MuJoCo moves as simulate moves the rig with it.
  Wrapped,
  // The MJCF model's own muscles (Muscle::model), computed by the physics engine: paths over the
  // model's sites and wrapping geoms, first-order activation dynamics, force-length-velocity
  // and passive force (MuJoCo's <muscle>). The muscles are driven by excitations; sinew computes
  // no force of its own (muscle_forces gives none: muscle_actuation.h drives them).
  Native,
};

// "via-point", "straight", "wrapped", "thesis" or "native"; parse_muscle_model is its inverse
// (nullopt for other text).
std::string muscle_model_name(MuscleModel model);
std::optional<MuscleModel> parse_muscle_model(const std::string& name);
std::vector<std::string> muscle_model_names();  // every name, for an option's choices

// The paths `model` walks: muscle_paths(rig), with the side sites placed for the wrapped model
// (wrapped_muscle_paths).
MusclePaths model_muscle_paths(const Rig& rig, MuscleModel model);

// The muscles' forces on the bodies, appended to `forces` (cleared first).
//   paths    the rig's tendon paths (muscle_paths)
//   X_WB     #bodies poses, in Rig::bodies order
//   tension  #muscles tensions a·F (eq. 5.40), N, ≥ 0; a muscle at 0 gives no force
// Muscles only pull: a negative tension is treated as 0. The via-point model skips segments
// whose ends lie on one body (their forces cancel on it). Forces on kinematic bodies, which
// nothing but their animation moves, are left out.
void muscle_forces(const MusclePaths& paths, MuscleModel model,
                   const std::vector<Eigen::Isometry3d>& X_WB, const Eigen::VectorXd& tension,
                   std::vector<PointForce>& forces);

}  // namespace sinew
