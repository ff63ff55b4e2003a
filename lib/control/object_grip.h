#pragma once
// What makes the tracker hold a grasp's object (simulate --track --object-motion): following
// the captured fingers, which press slightly into the object, is not enough (issue 27: with
// MyoSuite's own CMC-like controller 0 of 20 objects held). The contact terms the tracker may
// add to the torque its muscles give:
//   reaction  the torque the contacts exerted on the joints in the last step, given back: the
//             fingers follow the capture as if the object were not there (and so press into it);
//   grip      the force the object needs to follow its captured path,
//               F = m·(p̈_c + Kp·(p_c − p) + Kd·(ṗ_c − ṗ) − g),
//             shared among the hand's contacts with it within their friction cones (four edges
//             each, non-negative: bounded least squares) plus a squeeze along each normal, and
//             the joint torques that push with those forces (Jᵀf).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/motion/smoothing_spline.h"
#include "lib/physics/physics_world.h"

namespace sinew {

enum class ContactTerm { None, Reaction, Grip };
// "none", "reaction", "grip", and back (false for another name).
std::string contact_term_name(ContactTerm term);
bool parse_contact_term(const std::string& text, ContactTerm& term);
std::vector<std::string> contact_term_names();

struct GripSettings {
  double kp = 100, kd = 20;  // 1/s², 1/s: the object towards its captured path
  double friction = 0.5;     // the cones' slope: below the model's (MyoDM's objects: 1)
  double squeeze = 0.5;      // N along each contact's normal, so that friction holds
};

class ObjectGrip {
 public:
  // `captured_W`: the object frame's origin per frame of the clip, `frame_time` apart, smoothed
  // as the joint coordinates are (`cutoff_hz`).
  ObjectGrip(const std::vector<Eigen::Vector3d>& captured_W, double frame_time, double cutoff_hz,
             const GripSettings& settings);
  // The joint torques (joint_positions() order) that push the object, through the hand's
  // contacts with it now, with the force it needs at time `t` of the clip; 0 without contacts.
  Eigen::VectorXd torques(const PhysicsWorld& world, double t) const;

 private:
  std::vector<SmoothingSpline> path_;  // x, y, z
  GripSettings settings_;
};

}  // namespace sinew
