#pragma once
// The rig: bones as rigid bodies, the joints between them, the locator muscles on them and
// the end effector. rig-import builds it, the .rig file stores it (formats/rig.md), and the
// physics backend builds a world from it. Everything is in SI units (m, kg, s, rad, N).
//
// Frames (Drake's notation): W is the world at the rig's rest pose, B a body's frame, J a
// joint's frame. X_WB is the pose of B in W; p_BL_B is point L measured from B's origin,
// expressed in B.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/core/error.h"
#include "lib/geometry/convex_hull.h"

namespace sinew {

struct Body {
  std::string name;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // rest pose
  ConvexHull hull;                                         // collision shape, vertices in B
  MassProperties mass;                                     // centre of mass and inertia in B
  bool kinematic = false;  // moved only by its animation (§6.4), never by forces
};

// The thesis's joint types (table 4.2): revjnt, sphjnt, fixjnt, and a 6-DoF joint.
enum class JointType { Revolute, Spherical, Fixed, SixDof };

// One degree of freedom of a joint: a rotation about, or a translation along, a unit axis of
// the joint frame J. The coordinate is 0 at the rest pose.
struct JointAxis {
  enum class Kind { Rotation, Translation };
  std::string name;  // "flexion", "abduction", "twist", "x", ...
  Kind kind = Kind::Rotation;
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();  // unit vector in J
  bool limited = true;
  double lower = 0, upper = 0;  // rad (rotation) or m (translation), at the rest pose 0
  double stiffness = 0;         // spring, N·m/rad or N/m, towards `spring_rest`
  double spring_rest = 0;       // rad or m
  double damping = 0;           // N·m·s/rad or N·s/m
};

// Every axis a joint of `type` can move along, in the order they compose (parent side
// first), unlimited and without springs: revjnt flexion (z); sphjnt abduction (y), flexion
// (z); fixjnt none; d6jnt x, y, z (translations), twist (x), abduction (y), flexion (z).
std::vector<JointAxis> joint_type_axes(JointType type);

struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  std::string parent;                                      // body nearer the rig's root
  std::string child;                                       // body the joint moves
  Eigen::Isometry3d X_WJ = Eigen::Isometry3d::Identity();  // joint frame at rest
  std::vector<JointAxis> axes;  // in the order they compose, parent side first; none for fixjnt
};

// One coordinate made to follow another: q_joint.axis = ratio · q_reference.axis
// (eq. 4.7: θ_DIP = ⅔ θ_PIP), held as a soft equality.
struct JointCoupling {
  std::string joint, axis;
  std::string reference_joint, reference_axis;
  double ratio = 2.0 / 3.0;
};

// A muscle locator moved onto its body's hull (eq. 4.13–4.16).
struct MuscleLocator {
  std::string body;
  Eigen::Vector3d p_BL_B = Eigen::Vector3d::Zero();  // on the hull's surface
  Eigen::Vector3d normal_B =
      Eigen::Vector3d::UnitY();  // outward unit normal (the locator's y axis)
  double height = 0;  // m: the tendon runs at p_BL_B + height·normal_B (the moment arm's offset)

  Eigen::Vector3d tendon_point_B() const { return p_BL_B + height * normal_B; }
};

// A muscle group (§4.3.4): one activation a ∈ [0, 1] drives it, with force magnitude F
// (eq. 4.11). Each strand is an ordered locator path, origin first, insertion last; a group
// of several strands shares its force equally between them.
// A point of an MJCF tendon's path as the model defines it, in the rig's bodies: a site, or a
// wrapping geom (a sphere or a cylinder) with its side site where it has one.
struct ModelTendonSite {
  std::string name;  // the model's site name
  std::string body;  // the rig body it is fixed in (a body above the root: the root)
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
};
struct ModelTendonWrap {
  enum class Shape { Sphere, Cylinder };
  std::string name;  // the model's geom name
  std::string body;
  Shape shape = Shape::Cylinder;
  double radius = 0;
  double half_length = 0;  // a cylinder's; 0 for a sphere
  Eigen::Isometry3d X_BG =
      Eigen::Isometry3d::Identity();    // the geom's frame in B (z: a cylinder's axis)
  std::optional<ModelTendonSite> side;  // its side site
};
struct ModelTendonPoint {
  std::optional<ModelTendonSite> site;  // exactly one of the two
  std::optional<ModelTendonWrap> wrap;
};

// A muscle as the MJCF model defines it (MuJoCo's <muscle> actuator on a spatial tendon), kept
// by rig-import mjcf for the `native` muscle model: MuJoCo computes its path, length, moment arms,
// activation dynamics and force (formats/rig.md, "Model muscles"). Its peak force is the
// Muscle's max_force.
struct ModelMuscle {
  std::string tendon;  // the model's tendon name
  std::vector<ModelTendonPoint> path;
  double tendon_stiffness = 0, tendon_damping = 0, spring_length = 0;  // the tendon's own
  std::array<double, 2> time_constants{0.01, 0.04};  // activation, deactivation, s
  std::array<double, 2> range{0.75, 1.05};           // operating lengths, in optimal fibre lengths
  double scale = 200;  // force = scale / acc0 where the force is not given
  double lmin = 0.5, lmax = 1.6, vmax = 1.5, fpmax = 1.3, fvmax = 1.2;
  std::array<double, 2> length_range{0, 0};  // the actuator's lengthrange, m
};

struct Muscle {
  std::string name;
  double max_force = 0;  // F, newtons
  std::vector<std::vector<MuscleLocator>> strands;
  std::optional<ModelMuscle> model;  // from an MJCF muscle actuator (the native model's)
};

// The end of a chain (the .end file): a point on the last body of a finger.
struct EndEffector {
  // Where p_BE_B comes from: the .end file, a site of the MJCF model, the body's hull vertex
  // farthest from its joint (an MJCF body without a tip site), or a skeleton joint's rest
  // place (rig-import skeleton --tip); Unrecorded in a rig file that does not say
  // (formats/rig.md, "End effectors").
  enum class Point { Unrecorded, EndFile, Site, FarthestHullVertex, SkeletonJoint };
  std::string name;
  std::string body;
  Eigen::Vector3d p_BE_B = Eigen::Vector3d::Zero();
  std::string chain_start_joint;  // linkID: the joint the chain starts from
  Point point = Point::Unrecorded;
  std::string site;  // with Point::Site, the site's name; with Point::SkeletonJoint, the joint's
};

// A contact shape as an MJCF model defines it (a MuJoCo geom that collides: contype or
// conaffinity set), kept by rig-import mjcf: MyoHand's skin capsules on the hand's bodies, the
// parts of a grasp's object, the table (formats/rig.md, "Contacts"). MuJoCo decides which
// pairs touch from contype and conaffinity, as in the model.
struct ContactGeom {
  enum class Shape { Plane, Sphere, Capsule, Ellipsoid, Cylinder, Box, Mesh };
  std::string name;  // the model's geom name
  // The rig body it is fixed in, the object's name (Rig::object), or "world" (the scenery).
  std::string body;
  Shape shape = Shape::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // MuJoCo's geom size, m
  // The geom's frame in the body's frame (B; the object's O; W for the world).
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  ConvexHull mesh;  // Shape::Mesh: the shape MuJoCo collides with (its convex hull), in G
  int contype = 1, conaffinity = 1, condim = 3;
  Eigen::Vector3d friction = Eigen::Vector3d(1, 0.005, 0.0001);  // sliding, torsional, rolling
  double margin = 0;                                             // m
  std::array<double, 2> solref{0.02, 1};
  std::array<double, 5> solimp{0.9, 0.95, 0.001, 0.5, 2};
};

// "plane", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh" (MuJoCo's geom types),
// and back (false for another name).
std::string contact_shape_name(ContactGeom::Shape shape);
bool parse_contact_shape(const std::string& text, ContactGeom::Shape& shape);

// The body a hand grasps (a MyoDM clip's object): free in the world, moved only by gravity and
// its contacts (and pushes). Its frame O is the model's body frame; a captured object motion
// gives O's pose relative to X_WO, where the model places it (formats/rig.md, "Contacts").
struct RigObject {
  std::string name;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  MassProperties mass;  // centre of mass and inertia in O (its volume unused)
};

struct Rig {
  std::string name;
  // Root first, every parent before its children; body 0 is the root.
  std::vector<Body> bodies;
  // Ordered as their children are in `bodies`.
  std::vector<Joint> joints;
  // The joints that place the root, outermost first (an MJCF import's: the wrist and forearm
  // joints above the hand's base, lib/rig/mjcf_rig.h): not simulated, they turn the whole rig
  // about their frames at rest, so a motion's columns for them move the kinematic root.
  // parent and child name the model's bodies they joined; those need not be in the rig.
  std::vector<Joint> base_joints;
  std::vector<Muscle> muscles;
  std::vector<JointCoupling> couplings;
  // One per chain the rig offers, in order (a fingertip each: one for a finger, five for a
  // whole hand); empty: none.
  std::vector<EndEffector> end_effectors;
  Eigen::Vector3d gravity = Eigen::Vector3d(0, -9.81, 0);  // m/s², in W
  // What touches (PhysicsOptions::model_contacts): contact shapes on the bodies, the object's
  // and the world's, and the object itself; none in a rig of the thesis's files.
  std::vector<ContactGeom> contacts;
  std::optional<RigObject> object;

  const Body* find_body(const std::string& name) const;
  const Joint* find_joint(const std::string& name) const;
  const Muscle* find_muscle(const std::string& name) const;
  // The first end effector on `body`, or null: where a chain ending at that body ends.
  const EndEffector* end_effector_on(const std::string& body) const;
  int body_index(const std::string& name) const;  // −1 when absent
  // The joint whose child is `body`, or null for the root.
  const Joint* joint_to(const std::string& body) const;
};

}  // namespace sinew
