#pragma once
// A MuJoCo model (MJCF) as rig-import needs it to build a rig: what MuJoCo compiled from the
// file, read out by the backend (lib/physics/mujoco_import.h) into plain data, so that the
// rig builder (lib/rig/mjcf_rig.h) and its tests need no MuJoCo. Everything is in the MJCF's
// world frame W (MuJoCo's: z up) at the model's rest pose qpos0, in SI units.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace sinew {

// One MuJoCo body; index 0 is MuJoCo's world body.
struct MjcfBody {
  std::string name;
  int parent = -1;  // index of the parent body; −1 for the world body
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();  // M: MuJoCo's body frame, at qpos0
  // The vertices of the body's mesh geoms, in W at qpos0 (MuJoCo re-centres a mesh and turns
  // it to its principal axes; the backend undoes that through the geom's pose).
  std::vector<Eigen::Vector3d> mesh_points_W;
  // The model's own inertial (after MuJoCo's compiler: inertiafromgeom, boundmass, ...).
  double mass = 0;                                      // kg
  Eigen::Vector3d p_WCm = Eigen::Vector3d::Zero();      // centre of mass in W
  Eigen::Matrix3d inertia_W = Eigen::Matrix3d::Zero();  // about the centre of mass, W's axes
};

// One MuJoCo joint.
struct MjcfJoint {
  enum class Kind { Hinge, Slide, Ball, Free };
  std::string name;
  Kind kind = Kind::Hinge;
  int body = 0;                                       // the body it moves
  Eigen::Vector3d axis_M = Eigen::Vector3d::UnitZ();  // unit, in the body's frame M
  Eigen::Vector3d p_MA_M = Eigen::Vector3d::Zero();   // its anchor A in M
  bool limited = false;
  double lower = 0, upper = 0;                      // rad or m, as qpos
  double qpos0 = 0;                                 // qpos at the rest pose (the joint's ref)
  double damping = 0, stiffness = 0, armature = 0;  // the model's values, for the report
};

// One site: a named point fixed to a body.
struct MjcfSite {
  std::string name;
  int body = 0;                                   // the body it is fixed to
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // in W at qpos0
  // A spatial tendon uses it: its path passes through the site, or the site is the side
  // site of one of its wrapping geoms.
  bool on_tendon = false;
};

// One point of a spatial tendon's path: a site, or a point where the tendon touches a
// wrapping geom (a tangent point of MuJoCo's wrapped path at the reference pose).
struct MjcfPathPoint {
  std::string name;  // the site's name, or the wrapping geom's
  bool on_wrap = false;
  int body = 0;  // the body it is fixed to
  Eigen::Vector3d p_W =
      Eigen::Vector3d::Zero();  // in W at qpos0 (moved with its body from the reference pose)
};

// One element of a spatial tendon's definition, as the model writes it: a site, or a wrapping
// geom (sphere or cylinder) with its side site (an empty side_site: none). At qpos0, in W.
struct MjcfTendonElement {
  enum class Kind { Site, Sphere, Cylinder };
  Kind kind = Kind::Site;
  std::string name;  // the site's or the geom's
  int body = 0;
  Eigen::Isometry3d X_W = Eigen::Isometry3d::Identity();  // the site's place, or the geom's frame
  double radius = 0, half_length = 0;                     // a geom's size
  std::string side_site;
  int side_body = 0;
  Eigen::Vector3d p_W_side = Eigen::Vector3d::Zero();
};

// One spatial tendon.
struct MjcfTendon {
  std::string name;
  std::vector<MjcfTendonElement> elements;  // its definition, in order
  double stiffness = 0, damping = 0, spring_length = 0;
  std::vector<MjcfPathPoint> path;  // origin first
  int wraps = 0;                    // wrapping geoms in its definition
  int wraps_touched = 0;            // of those, the ones the path touched at the reference pose
  double length_at_reference = 0;   // MuJoCo's own length there, m
  bool has_pulley = false;          // branching tendons (pulleys) are not imported
};

// One geom that collides (contype or conaffinity set), as compiled: a contact shape for
// the rig (Rig::contacts). At qpos0, in W.
struct MjcfGeom {
  enum class Type { Plane, Sphere, Capsule, Ellipsoid, Cylinder, Box, Mesh, Other };
  std::string name;
  int body = 0;
  Type type = Type::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // MuJoCo's geom_size
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();  // its frame
  std::vector<Eigen::Vector3d> mesh_vertices_G;            // a mesh's (as MuJoCo keeps them), in G
  int contype = 1, conaffinity = 1, condim = 3;
  Eigen::Vector3d friction = Eigen::Vector3d(1, 0.005, 0.0001);
  double margin = 0;
  std::array<double, 2> solref{0.02, 1};
  std::array<double, 5> solimp{0.9, 0.95, 0.001, 0.5, 2};
};

// One actuator.
struct MjcfActuator {
  std::string name;
  int tendon = -1;              // index into MjcfModel::tendons, −1 when it drives something else
  std::optional<double> force;  // N: a muscle's peak force, or the largest |force range|
  // What MuJoCo compiled it to: a muscle (muscle dynamics, gain and bias: a <muscle>), a motor, a
  // position servo, or anything else.
  enum class Kind { Muscle, Motor, PositionServo, General };
  Kind kind = Kind::General;
  // A muscle's parameters as compiled (mjModel's actuator_dynprm, _gainprm, _lengthrange):
  // time constants; range, force, scale, lmin, lmax, vmax, fpmax, fvmax.
  std::array<double, 2> time_constants{0, 0};
  std::array<double, 9> gain{};
  std::array<double, 2> length_range{0, 0};
};

// "muscle", "motor", "position servo" or "general", as the import's report names them.
inline const char* actuator_kind_name(MjcfActuator::Kind kind) {
  switch (kind) {
    case MjcfActuator::Kind::Muscle:
      return "muscle";
    case MjcfActuator::Kind::Motor:
      return "motor";
    case MjcfActuator::Kind::PositionServo:
      return "position servo";
    default:
      return "general";
  }
}

struct MjcfModel {
  std::string name;                                        // the MJCF's model=
  std::string source;                                      // the file, for messages
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  // m/s², in W
  std::vector<MjcfBody> bodies;  // MuJoCo's order: parents before children
  std::vector<MjcfJoint> joints;
  std::vector<MjcfSite> sites;          // MuJoCo's order
  std::vector<MjcfGeom> contact_geoms;  // MuJoCo's order
  std::vector<MjcfTendon> tendons;
  std::vector<MjcfActuator> actuators;
};

}  // namespace sinew
