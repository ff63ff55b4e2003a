#pragma once
// A rig as MuJoCo XML (MJCF, for MuJoCo 2.2.2): rig-import's --mjcf output and the model the
// MuJoCo backend builds its world from. Plain text; no MuJoCo headers here.
//
// The contract (names are what the backend looks things up by):
//   <compiler angle="radian">; <option gravity= timestep= integrator= solver="PGS"> and contacts
//             off unless asked (the physics options'); lengths in metres, SI throughout;
//             with constraint_rows and no contacts, <size njmax=> the rows it can have.
//   mesh      one asset per body, named as the body: the hull's vertices (in B) and
//             triangles inline (vertex=, face=), or with hull_files its file
//             "sinew.hull.K.msh" (K: the body's index in Rig::bodies; hull_mesh_files);
//             none without bone_geoms.
//   body      one per rig body, named as it, nested as the rig's tree; its frame is B
//             (pos/quat relative to the parent's B, or to the world for the root).
//   inertial  explicit on every body: pos (centre of mass in B), mass, fullinertia
//             (Ixx Iyy Izz Ixy Ixz Iyz about the centre of mass, B's axes).
//   geom      one mesh geom per body (type="mesh", mesh= the body's name), named as the body;
//             it collides (contype, conaffinity 1) only with PhysicsOptions::collisions.
//             None without bone_geoms (unless collisions).
//   joint     one per JointAxis, named "JOINT.AXIS" (e.g. "MCPJnt.flexion"), in the order of
//             the rig's axes: hinge (rotation) or slide (translation), pos = J's origin in
//             the child's B, axis = the axis in B, limited/range (radians or metres),
//             stiffness, springref, damping, armature (the physics options'), and the
//             near-hard limits sinew simulates with (solreflimit, solimplimit: kLimitSoftness).
//             A fixjnt gives no joint: the child is welded.
//   root      kinematic: welded to the world, and mocap="true" when mocap_kinematic_root
//             (so the simulation can move it by its animation); dynamic: a free joint
//             named "ROOTBODY.free". A kinematic body below a moving joint keeps its
//             joints (MJCF has no kinematic flag): the simulation must drive them.
//   site      one per locator at its tendon point (p_BL_B + height·normal_B), named
//             "MUSCLE.STRAND.LOCATOR" (0-based, origin 0), in the locator's body; and one
//             for the end effector, named as it, in its body (with muscle_paths only).
//   tendon    one <spatial> per strand, named "MUSCLE.STRAND", through its sites from
//             origin to insertion (with muscle_paths only); with joint_wraps, a segment that
//             passes over a joint wraps around a cylinder geom there, "MUSCLE.STRAND.wrapK"
//             (K: the segment's end site), of the via-point model's radius (its rest moment
//             arm, lib/paths/joint_wrap.h) about the joint's axis, kept to the tendon's side
//             by the site "MUSCLE.STRAND.wrapK.side" (placed by lib/paths/side_sites.h); the
//             geoms have no contacts.
//   actuator  with muscle_paths: one <general> per strand, named as its tendon, ctrl the
//             muscle's activation in [0, 1], force −a·F/strands along the tendon (a pull of
//             a·F shared by the strands, as sinew's muscles: no force-length or -velocity
//             curve, no activation dynamics).
//   contact   one <exclude> per joint: two bones joined by a joint never collide (MuJoCo
//             filters parent and child only where neither is welded to the world).
//   contacts  with PhysicsOptions::model_contacts, the rig's contact geoms (Rig::contacts,
//             unnamed, group 4) in their bodies and the world's in <worldbody>, a mesh one's
//             hull an asset "sinew.contact.K" (K: its index in Rig::contacts); the object a free
//             body named as it (joint "OBJECT.free") where the model placed it; a kinematic root
//             (with mocap_kinematic_root) is then a free body ("ROOT.free") held by a stiff <weld>
//             to the mocap body "sinew.base_target", which the simulation moves.
//   equality  one <joint> per coupling: joint1 = "JOINT.AXIS" coupled, joint2 = the
//             reference, polycoef = "0 ratio 0 0 0" (q1 = ratio·q2, a soft constraint).

#include <string>
#include <vector>

#include "lib/physics/physics_world.h"
#include "lib/rig/rig.h"

namespace sinew {

// Joint limits nearly hard. MuJoCo's default soft limits (time constant 20 ms, impedance
// 0.9–0.95) let a light phalanx pulled by a 10 N tendon sink tens of degrees past its limit:
// the violation at rest is about (1 − d)/d · a/k, a the acceleration the muscle alone would
// give, k the limit's stiffness. Here d = 0.9999 and the time constant is the least MuJoCo
// keeps stable, two steps, with critical damping.
struct LimitSoftness {
  double time_constant_steps = 2;                        // solref[0], in time steps
  double damping_ratio = 1;                              // solref[1]
  double impedance_low = 0.99, impedance_high = 0.9999;  // solimp[0], solimp[1]
  double width = 0.001;  // solimp[2], rad (m): the impedance reaches 0.9999 this far past the limit
};
inline constexpr LimitSoftness kLimitSoftness{};

struct MjcfOptions {
  // Time step, gravity, integrator, contacts and armature: the world's (PhysicsOptions).
  PhysicsOptions physics;
  bool mocap_kinematic_root = true;  // see above
  // Sites and tendons along the muscle paths, to look at the rig in MuJoCo's viewer. The
  // physics backend computes the muscles itself and leaves them out: MuJoCo would update
  // them at every step (about half the cost of a step of the forefinger).
  bool muscle_paths = true;
  // With muscle_paths: the via-point model's wrap cylinders at the joints (else the tendons
  // run straight from site to site, sinew's `straight` model).
  bool joint_wraps = true;
  // The rig's MJCF muscles (Muscle::model: the native muscle model's) in place of sinew's paths:
  // their sites and wrapping geoms (the model's names, contacts off), spatial tendons (the
  // model's names) and <muscle> actuators named as the rig's muscles, with every parameter
  // written out (force, scale, time constants, range, lmin, lmax, vmax, fpmax, fvmax,
  // lengthrange; ctrl the excitation in [0, 1]). Muscles without them are left out.
  bool model_muscles = false;
  // The bodies' hulls as MuJoCo binary mesh files beside the model (hull_mesh_files), not
  // written out in the text, which MuJoCo reads a number at a time (MyoHand's index finger,
  // simulate --track as a whole process: 0.06 -> 0.04 s). For a model compiled from memory
  // with those files.
  bool hull_files = false;
  // The bones' hulls as mesh geoms (and their mesh assets). Off, a body is its inertial alone:
  // what the physics backend builds when the bones collide with nothing, since MuJoCo places
  // every geom at every step (a fifth of a constant replay of MyoHand's index finger). With
  // PhysicsOptions::collisions they are written whatever this says.
  bool bone_geoms = true;
  // Room for only the constraint rows the model can have (<size njmax>: its joint limits and
  // couplings) when it has no contacts. MuJoCo otherwise sizes every mjData for 500 rows and
  // clears them all (a third of a finger's tracker as a whole process); a model that a user
  // may give contacts keeps them.
  bool constraint_rows = false;
};

// A file the model names, for MuJoCo's virtual file system: its name and its bytes.
struct MjcfFile {
  std::string name, bytes;
};

// Each body's hull as MuJoCo's binary mesh file (.msh: the vertex and face counts, then the
// vertices as floats and the triangles as ints), named as rig_to_mjcf's hull_files names them.
std::vector<MjcfFile> hull_mesh_files(const Rig& rig);

// Whether any muscle of `rig` is an MJCF muscle (Muscle::model).
bool has_model_muscles(const Rig& rig);

std::string rig_to_mjcf(const Rig& rig, const MjcfOptions& options = {});

// The MJCF names of a joint axis, a strand's tendon and a locator's site (see above).
std::string mjcf_joint_name(const std::string& joint, const std::string& axis);
std::string mjcf_tendon_name(const Muscle& muscle, std::size_t strand);
std::string mjcf_site_name(const Muscle& muscle, std::size_t strand, std::size_t locator);

}  // namespace sinew
