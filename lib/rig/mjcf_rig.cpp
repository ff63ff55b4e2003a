#include "lib/rig/mjcf_rig.h"

#include <cmath>
#include <map>

#include "lib/core/error.h"
#include "lib/geometry/bone_hull.h"
#include "lib/geometry/ray_hull.h"

namespace sinew {
namespace {

// The MuJoCo bodies' tree, and which body holds which joints.
struct BodyTree {
  std::vector<std::vector<int>> children;
  std::vector<std::vector<int>> joints;  // per body, its MuJoCo joints in order
};

BodyTree body_tree(const MjcfModel& model) {
  BodyTree tree;
  tree.children.resize(model.bodies.size());
  tree.joints.resize(model.bodies.size());
  for (std::size_t b = 1; b < model.bodies.size(); ++b)
    tree.children[model.bodies[b].parent].push_back(static_cast<int>(b));
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    tree.joints[model.joints[j].body].push_back(static_cast<int>(j));
  return tree;
}

std::vector<int> ancestors_of(const MjcfModel& model, int body) {  // body first, the world last
  std::vector<int> path;
  for (int b = body; b >= 0; b = model.bodies[b].parent) path.push_back(b);
  return path;
}

// The fingers: the top bodies of the unbranched chains, below a branching body, that hold a
// joint (MyoHand: trapezium, secondmc ... fifthmc).
std::vector<int> finger_tops(const MjcfModel& model, const BodyTree& tree) {
  const int n = static_cast<int>(model.bodies.size());
  std::vector<bool> unbranched(n), jointed(n);  // of each body's subtree
  for (int b = n - 1; b >= 0; --b) {            // children come after their parents
    unbranched[b] = tree.children[b].size() <= 1;
    jointed[b] = !tree.joints[b].empty();
    for (int child : tree.children[b]) {
      unbranched[b] = unbranched[b] && unbranched[child];
      jointed[b] = jointed[b] || jointed[child];
    }
  }
  std::vector<int> fingers;
  for (int b = 1; b < n; ++b) {
    const int parent = model.bodies[b].parent;
    if (unbranched[b] && jointed[b] && (parent == 0 || !unbranched[parent])) fingers.push_back(b);
  }
  return fingers;
}

bool is_below(const MjcfModel& model, int body, int ancestor) {
  for (int b = body; b >= 0; b = model.bodies[b].parent) {
    if (b == ancestor) return true;
  }
  return false;
}

// The hand's base (see mjcf_rig.h).
int default_root(const MjcfModel& model, const BodyTree& tree) {
  const std::vector<int> fingers = finger_tops(model, tree);
  if (fingers.empty()) throw Error({model.source, 0}, "the model has no joints to import");
  // Their nearest common ancestor: the deepest body on every finger's way to the world.
  std::vector<int> common = ancestors_of(model, fingers.front());
  for (int finger : fingers) {
    std::vector<int> path = ancestors_of(model, finger);
    std::vector<int> kept;
    for (int b : common) {
      for (int a : path) {
        if (a == b) kept.push_back(b);
      }
    }
    common = kept;
  }
  int root = common.front();
  if (root == 0)
    throw Error({model.source, 0},
                "the model's fingers meet only at the world body: name the root body");
  while (tree.joints[root].empty() && model.bodies[root].parent > 0)
    root = model.bodies[root].parent;
  return root;
}

int find_body(const MjcfModel& model, const std::string& name) {
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    if (model.bodies[b].name == name) return static_cast<int>(b);
  }
  return -1;
}

Body make_body(const MjcfModel& model, const MjcfBody& mjcf, const MjcfRigOptions& options) {
  if (mjcf.mesh_points_W.empty()) {
    throw Error({model.source, 0},
                "body '" + mjcf.name +
                    "' has no geom to make a hull of (a mesh, or a primitive no tendon wraps "
                    "around): a rig body needs one (choose a root body below it)");
  }
  BoneHull hull = make_bone_hull({mjcf.name, mjcf.mesh_points_W, {model.source, 0}}, options.hull);
  if (options.inertia == MjcfRigOptions::Inertia::Model) {
    hull.mass.mass = mjcf.mass;
    hull.mass.center_of_mass = mjcf.p_WCm;
    hull.mass.inertia = mjcf.inertia_W;
  }
  return body_from_hull(hull);
}

// The axis name after a MuJoCo joint name's last '_', or the whole name.
std::string axis_after_underscore(const std::string& name) {
  std::size_t underscore = name.rfind('_');
  return underscore == std::string::npos || underscore + 1 == name.size()
             ? name
             : name.substr(underscore + 1);
}

// The longest prefix ending in '_' that every name starts with and leaves something after
// (without the '_'), or "".
std::string shared_prefix(const std::vector<std::string>& names) {
  const std::string& first = names.front();
  for (std::size_t end = first.rfind('_'); end != std::string::npos && end > 0;
       end = first.rfind('_', end - 1)) {
    bool shared = true;
    for (const std::string& name : names) {
      shared = shared && name.size() > end + 1 && name.compare(0, end + 1, first, 0, end + 1) == 0;
    }
    if (shared) return first.substr(0, end);
  }
  return "";
}

// A joint frame J at the point p_MA_M of `body` (in its MuJoCo frame M) with W's axes at
// rest, as every rig body's frame has (so the chain's root frame is the same whether taken
// from a body or from the joint into it).
Eigen::Isometry3d joint_frame(const MjcfBody& body, const Eigen::Vector3d& p_MA_M) {
  Eigen::Isometry3d X_WJ = Eigen::Isometry3d::Identity();
  X_WJ.translation() = body.X_WM * p_MA_M;
  return X_WJ;
}

// The axis of MuJoCo joint `mjcf` of `body`: its direction turned into W (J's axes), its
// range; no spring. A ball or free joint, or one with a ref, is an Error.
JointAxis joint_axis(const MjcfModel& model, const MjcfJoint& mjcf, const MjcfBody& body) {
  if (mjcf.kind == MjcfJoint::Kind::Ball || mjcf.kind == MjcfJoint::Kind::Free) {
    throw Error({model.source, 0},
                "joint '" + mjcf.name + "' of body '" + body.name +
                    "' is a ball or free joint: the rig takes hinges and slides");
  }
  if (std::abs(mjcf.qpos0) > 1e-12) {
    throw Error({model.source, 0}, "joint '" + mjcf.name + "' has a reference position (ref) of " +
                                       std::to_string(mjcf.qpos0) +
                                       ": the rig's coordinates are 0 at qpos0 only when ref is 0");
  }
  // MuJoCo takes "nan" for a number; a rig's limits must be numbers.
  if (mjcf.limited && !(std::isfinite(mjcf.lower) && std::isfinite(mjcf.upper))) {
    throw Error({model.source, 0}, "joint '" + mjcf.name +
                                       "': its range is not two finite numbers (a 'nan' or 'inf')");
  }
  JointAxis axis;
  axis.name = axis_after_underscore(mjcf.name);
  axis.kind = mjcf.kind == MjcfJoint::Kind::Slide ? JointAxis::Kind::Translation
                                                  : JointAxis::Kind::Rotation;
  axis.axis_J = (body.X_WM.linear() * mjcf.axis_M).normalized();
  axis.limited = mjcf.limited;
  axis.lower = mjcf.limited ? mjcf.lower : 0;
  axis.upper = mjcf.limited ? mjcf.upper : 0;
  return axis;
}

// The base joints (Rig::base_joints) of `root`: one per MuJoCo joint of the root and of the
// bodies above it, outermost first, named as the MuJoCo joint, in the frame of its body at
// rest moved to its anchor.
std::vector<Joint> base_joints(const MjcfModel& model, const BodyTree& tree, int root) {
  std::vector<int> path = ancestors_of(model, root);
  std::vector<Joint> joints;
  for (auto b = path.rbegin(); b != path.rend(); ++b) {
    const MjcfBody& body = model.bodies[*b];
    for (int j : tree.joints[*b]) {
      const MjcfJoint& mjcf = model.joints[j];
      Joint joint;
      joint.name = mjcf.name;
      joint.parent = model.bodies[body.parent].name;
      joint.child = body.name;
      joint.X_WJ = joint_frame(body, mjcf.p_MA_M);
      joint.axes.push_back(joint_axis(model, mjcf, body));
      joint.type = joint.axes.front().kind == JointAxis::Kind::Rotation ? JointType::Revolute
                                                                        : JointType::SixDof;
      joints.push_back(joint);
    }
  }
  return joints;
}

// The place of body `b`'s joints along its finger: how many bodies with joints lie from it up
// to the nearest branching body (or the root), itself included.
int place_along_finger(const MjcfModel& model, const BodyTree& tree, int b, int root) {
  int place = 0;
  for (; b > 0 && b != root && tree.children[b].size() <= 1; b = model.bodies[b].parent)
    place += !tree.joints[b].empty();
  return place;
}

// `sources` receives, per "JOINT.AXIS", the MuJoCo joint it came from; `place` is the joint's
// place along its finger (place_along_finger).
Joint make_joint(const MjcfModel& model, const std::vector<int>& mjcf_joints,
                 const std::string& parent, const MjcfBody& body, int place,
                 const MjcfRigOptions& options, std::map<std::string, std::string>& sources) {
  Joint joint;
  joint.parent = parent;
  joint.child = body.name;
  joint.X_WJ = joint_frame(body, Eigen::Vector3d::Zero());
  if (mjcf_joints.empty()) {
    joint.name = body.name;
    joint.type = JointType::Fixed;
    return joint;
  }
  std::vector<std::string> names;
  for (int j : mjcf_joints) names.push_back(model.joints[j].name);
  const std::string prefix = names.size() > 1 ? shared_prefix(names) : "";
  joint.name = names.size() == 1 ? names.front() : !prefix.empty() ? prefix : body.name;
  const Eigen::Vector3d& anchor = model.joints[mjcf_joints.front()].p_MA_M;
  joint.X_WJ = joint_frame(body, anchor);
  bool slide = false;
  for (int j : mjcf_joints) {
    const MjcfJoint& mjcf = model.joints[j];
    if ((mjcf.p_MA_M - anchor).norm() > 1e-9) {
      throw Error({model.source, 0},
                  "the joints of body '" + body.name +
                      "' have different anchors: a rig joint turns about one point");
    }
    JointAxis axis = joint_axis(model, mjcf, body);
    axis.name = names.size() == 1 ? axis_after_underscore(mjcf.name)
                : !prefix.empty() ? mjcf.name.substr(prefix.size() + 1)
                                  : mjcf.name;
    if (options.model_joint_dynamics) {
      axis.stiffness = mjcf.stiffness;
      axis.damping = mjcf.damping;
    } else if (axis.kind == JointAxis::Kind::Rotation) {
      axis.stiffness = options.stiffness ? *options.stiffness : finger_stiffness(place);
      axis.damping = options.damping;
    }
    slide = slide || axis.kind == JointAxis::Kind::Translation;
    sources[joint.name + "." + axis.name] = mjcf.name;
    joint.axes.push_back(axis);
  }
  joint.type = slide                    ? JointType::SixDof
               : joint.axes.size() == 1 ? JointType::Revolute
                                        : JointType::Spherical;
  return joint;
}

// The MuJoCo muscle of actuator `actuator` as the rig keeps it (rig.h's ModelMuscle): its
// tendon's sites and wrapping geoms in the rig's bodies (one above the root on the root, where it
// lies at rest), or nullopt with the reason in `why`.
std::optional<ModelMuscle> model_muscle(const MjcfModel& model, const MjcfActuator& actuator,
                                        const Rig& rig, const std::vector<int>& rig_body, int root,
                                        std::string& why) {
  const MjcfTendon& tendon = model.tendons[actuator.tendon];
  // The rig body of a model body, or −1 where the rig leaves it out.
  auto body_in_rig = [&](int body) {
    if (rig_body[body] >= 0) return rig_body[body];
    if (is_below(model, root, body)) return 0;
    why = "its path runs over '" + model.bodies[body].name + "', which the rig leaves out";
    return -1;
  };
  ModelMuscle out;
  out.tendon = tendon.name;
  out.tendon_stiffness = tendon.stiffness;
  out.tendon_damping = tendon.damping;
  out.spring_length = tendon.spring_length;
  for (const MjcfTendonElement& element : tendon.elements) {
    const int body = body_in_rig(element.body);
    if (body < 0) return std::nullopt;
    const Body& B = rig.bodies[body];
    ModelTendonPoint point;
    if (element.kind == MjcfTendonElement::Kind::Site) {
      point.site =
          ModelTendonSite{element.name, B.name, B.X_WB.inverse() * element.X_W.translation()};
    } else {
      ModelTendonWrap wrap;
      wrap.name = element.name;
      wrap.body = B.name;
      wrap.shape = element.kind == MjcfTendonElement::Kind::Sphere
                       ? ModelTendonWrap::Shape::Sphere
                       : ModelTendonWrap::Shape::Cylinder;
      wrap.radius = element.radius;
      wrap.half_length = element.half_length;
      wrap.X_BG = B.X_WB.inverse() * element.X_W;
      if (!element.side_site.empty()) {
        const int side = body_in_rig(element.side_body);
        if (side < 0) return std::nullopt;
        const Body& S = rig.bodies[side];
        wrap.side = ModelTendonSite{element.side_site, S.name, S.X_WB.inverse() * element.p_W_side};
      }
      point.wrap = std::move(wrap);
    }
    out.path.push_back(std::move(point));
  }
  out.time_constants = actuator.time_constants;
  const std::array<double, 9>& gain = actuator.gain;  // range, force, scale, lmin, ..., fvmax
  out.range = {gain[0], gain[1]};
  out.scale = gain[3];
  out.lmin = gain[4];
  out.lmax = gain[5];
  out.vmax = gain[6];
  out.fpmax = gain[7];
  out.fvmax = gain[8];
  out.length_range = actuator.length_range;
  return out;
}

// The muscle of actuator `actuator`, or nullopt with the reason in `why`.
std::optional<Muscle> make_muscle(const MjcfModel& model, const MjcfActuator& actuator,
                                  const Rig& rig, const std::vector<int>& rig_body, int root,
                                  const MjcfRigOptions& options, MjcfRigReport& report,
                                  std::string& why) {
  const MjcfTendon& tendon = model.tendons[actuator.tendon];
  if (tendon.has_pulley) {
    why = "its tendon branches (pulleys)";
    return std::nullopt;
  }
  std::vector<MuscleLocator> strand;
  for (const MjcfPathPoint& point : tendon.path) {
    int body = rig_body[point.body];
    if (body < 0 && !is_below(model, root, point.body)) {
      why = "its path runs over '" + model.bodies[point.body].name + "', which the rig leaves out";
      return std::nullopt;
    }
    if (body < 0) {
      body = 0;
      ++report.points_moved_to_root;
    }
    report.wrap_points += point.on_wrap;
    const Body& rig_body_ = rig.bodies[body];
    const Eigen::Vector3d p_B = rig_body_.X_WB.inverse() * point.p_W;
    HullTendonLocator placed = locator_for_tendon_point(
        rig_body_.hull, p_B, options.locator_tolerance * hull_size(rig_body_.hull));
    MuscleLocator locator;
    locator.body = rig_body_.name;
    locator.p_BL_B = placed.point;
    locator.normal_B = placed.normal;
    locator.height = placed.height;
    // Two points in one place (a site on a wrap's side, a moved point) give a segment of no
    // direction.
    if (!strand.empty() && strand.back().body == locator.body &&
        (strand.back().tendon_point_B() - locator.tendon_point_B()).norm() < 1e-9) {
      continue;
    }
    strand.push_back(locator);
  }
  report.wraps_untouched += tendon.wraps - tendon.wraps_touched;
  if (strand.size() < 2) {
    why = "its path collapses to one point";
    return std::nullopt;
  }
  bool moves = false;
  for (const MuscleLocator& locator : strand)
    moves = moves || !rig.find_body(locator.body)->kinematic;
  if (!moves) {
    why = "it pulls only on kinematic bodies";
    return std::nullopt;
  }
  Muscle muscle;
  muscle.name = actuator.name;
  std::optional<double> force = options.force ? options.force : actuator.force;
  for (const MuscleForce& given : options.forces) {
    if (given.group == actuator.name) force = given.newtons;
  }
  if (!force) {
    throw Error({model.source, 0}, "actuator '" + actuator.name +
                                       "' is no muscle and has no force range: give its force " +
                                       actuator.name + "=N");
  }
  double scale = options.force_scale;
  for (const auto& [name, factor] : options.force_scales) {
    if (name == actuator.name) scale *= factor;
  }
  muscle.max_force = *force * scale;
  muscle.strands.push_back(std::move(strand));
  if (actuator.kind == MjcfActuator::Kind::Muscle) {
    muscle.model = model_muscle(model, actuator, rig, rig_body, root, why);
    if (!muscle.model) return std::nullopt;
  }
  return muscle;
}

// The top of the bodies welded together with `body` (each joined to its parent by no joint):
// two bodies move as one when their tops are the same.
int weld_top(const MjcfModel& model, const BodyTree& tree, int body) {
  while (body > 0 && tree.joints[body].empty()) body = model.bodies[body].parent;
  return body;
}

int find_site(const MjcfModel& model, const std::string& name) {
  for (std::size_t s = 0; s < model.sites.size(); ++s) {
    if (model.sites[s].name == name) return static_cast<int>(s);
  }
  return -1;
}

// The site at the end effector's point: the one asked for, else the body's one site that no
// tendon uses (a fingertip site: MyoHand's IFtip), or −1 (the farthest hull vertex). Several
// such sites go into `candidates`, unchosen: which one is the tip is the user's to say.
int end_site(const MjcfModel& model, const BodyTree& tree, int body, const MjcfEndEffector& wanted,
             std::vector<std::string>& candidates) {
  const std::string option = "end effector " + wanted.body + ":" + wanted.site;
  if (!wanted.site.empty()) {
    const int site = find_site(model, wanted.site);
    if (site < 0)
      throw Error({model.source, 0}, option + ": no site '" + wanted.site + "' in the model");
    const int on = model.sites[site].body;
    if (weld_top(model, tree, on) != weld_top(model, tree, body)) {
      throw Error({model.source, 0}, option + ": site '" + wanted.site + "' is on body '" +
                                         model.bodies[on].name + "', neither '" + wanted.body +
                                         "' nor a body welded to it");
    }
    return site;
  }
  std::vector<int> free;  // the body's sites that no tendon uses
  for (std::size_t s = 0; s < model.sites.size(); ++s) {
    if (model.sites[s].body == body && !model.sites[s].on_tendon)
      free.push_back(static_cast<int>(s));
  }
  if (free.size() == 1) return free.front();
  for (int s : free) candidates.push_back(model.sites[s].name);
  return -1;
}

EndEffector make_end_effector(const MjcfModel& model, const BodyTree& tree, const Rig& rig,
                              const MjcfEndEffector& wanted, MjcfRigReport::EndPoint& point) {
  const std::string& name = wanted.body;
  const Body* body = rig.find_body(name);
  if (!body) throw Error({model.source, 0}, "end effector: no body '" + name + "' in the rig");
  const Joint* joint = rig.joint_to(name);
  if (!joint)
    throw Error({model.source, 0},
                "end effector: '" + name + "' is the root: it has no joint to a chain");
  // The tip without a site: the hull vertex farthest from the body's joint.
  const Eigen::Vector3d p_BJ = body->X_WB.inverse() * joint->X_WJ.translation();
  Eigen::Vector3d p_BV_B = Eigen::Vector3d::Zero();
  double farthest = -1;
  for (const Eigen::Vector3d& v : body->hull.vertices) {
    if ((v - p_BJ).norm() > farthest) {
      farthest = (v - p_BJ).norm();
      p_BV_B = v;
    }
  }
  EndEffector end;
  end.name = name + "_tip";
  end.body = name;
  end.p_BE_B = p_BV_B;
  end.point = EndEffector::Point::FarthestHullVertex;
  const int site = end_site(model, tree, find_body(model, name), wanted, point.candidate_sites);
  if (site >= 0) {
    end.p_BE_B = body->X_WB.inverse() * model.sites[site].p_W;
    end.point = EndEffector::Point::Site;
    end.site = model.sites[site].name;
  }
  point.from_farthest_vertex = (end.p_BE_B - p_BV_B).norm();
  // The chain starts at the joint into the finger's first body: up from the body while the
  // parent carries only this branch and is not the root.
  auto children = [&rig](const std::string& body) {
    int count = 0;
    for (const Joint& j : rig.joints) count += j.parent == body;
    return count;
  };
  const Joint* start = joint;
  bool moving = !joint->axes.empty();
  while (start->parent != rig.bodies.front().name && children(start->parent) == 1) {
    start = rig.joint_to(start->parent);
    moving = moving || !start->axes.empty();
  }
  if (!moving) throw Error({model.source, 0}, "end effector: no joint moves '" + name + "'");
  end.chain_start_joint = start->name;
  return end;
}

// Per body, whether it moves in a finger below `root` that holds none of `keep` (bodies'
// names; empty: every finger is kept): the finger's bodies from its first joint on. Its
// welded part (a metacarpal) stays, with the kinematic base: other fingers' tendons run over
// it (MyoHand's ring finger flexors pass the third metacarpal). A name the model lacks is an
// Error.
std::vector<bool> dropped_fingers(const MjcfModel& model, const BodyTree& tree, int root,
                                  const std::vector<std::string>& keep) {
  std::vector<bool> dropped(model.bodies.size(), false);
  if (keep.empty()) return dropped;
  std::vector<int> kept;
  for (const std::string& name : keep) {
    const int body = find_body(model, name);
    if (body < 0) throw Error({model.source, 0}, "fingers: no body '" + name + "' in the model");
    kept.push_back(body);
  }
  for (int top : finger_tops(model, tree)) {
    if (!is_below(model, top, root)) continue;
    bool wanted = false;
    for (int body : kept) wanted = wanted || is_below(model, body, top);
    if (wanted) continue;
    int first_moving = top;  // an unbranched chain: one child each
    while (tree.joints[first_moving].empty() && !tree.children[first_moving].empty())
      first_moving = tree.children[first_moving].front();
    for (std::size_t b = 0; b < model.bodies.size(); ++b) {
      if (is_below(model, static_cast<int>(b), first_moving)) dropped[b] = true;
    }
  }
  return dropped;
}

}  // namespace

double finger_stiffness(int place) { return place <= 1 ? 0.1 : place == 2 ? 0.05 : 0.02; }

Rig rig_from_mjcf(const MjcfModel& model, const MjcfRigOptions& options,
                  MjcfRigReport* report_out) {
  MjcfRigReport report;
  const BodyTree tree = body_tree(model);
  // The hand's base unless a root is given (a scene with an object has no one base of fingers).
  const int root =
      options.root.empty() ? default_root(model, tree) : find_body(model, options.root);
  if (root < 0)
    throw Error({model.source, 0}, "the root: no body '" + options.root + "' in the model");
  report.root = model.bodies[root].name;
  Rig rig;
  rig.name = options.name;
  rig.gravity = model.gravity;
  std::vector<int> rig_body(model.bodies.size(), -1);  // per MuJoCo body, its rig body or −1
  std::map<std::string, std::string> sources;          // per "JOINT.AXIS", its MuJoCo joint
  const std::vector<bool> dropped = dropped_fingers(model, tree, root, options.fingers);
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const MjcfBody& mjcf = model.bodies[b];
    const bool kept = !dropped[b] && (static_cast<int>(b) == root ||
                                      (mjcf.parent >= 0 && rig_body[mjcf.parent] >= 0));
    if (!kept) {
      if (b > 0) report.left_out_bodies.push_back(mjcf.name);
      continue;
    }
    rig_body[b] = static_cast<int>(rig.bodies.size());
    rig.bodies.push_back(make_body(model, mjcf, options));
    if (static_cast<int>(b) != root) {
      rig.joints.push_back(make_joint(model, tree.joints[b], model.bodies[mjcf.parent].name, mjcf,
                                      place_along_finger(model, tree, static_cast<int>(b), root),
                                      options, sources));
    }
  }
  rig.base_joints = base_joints(model, tree, root);
  for (const Joint& joint : rig.base_joints) report.root_joints.push_back(joint.name);
  apply_joint_settings(rig, options.joint_settings);
  for (const Joint& joint : rig.joints) {
    for (const JointAxis& axis : joint.axes)
      report.coordinates.push_back({joint.name, axis.name, sources[joint.name + "." + axis.name]});
  }
  mark_kinematic_bodies(rig, options.kinematic);

  auto check_actuator = [&model](const std::string& name, const SourceLocation& source) {
    bool known = false;
    for (const MjcfActuator& actuator : model.actuators) known = known || actuator.name == name;
    if (!known) throw Error(source, "no actuator '" + name + "' in the model");
  };
  for (const MuscleForce& given : options.forces) {
    check_actuator(given.group, given.source);
    if (!(given.newtons >= 0))
      throw Error(given.source, given.group + ": a force must not be negative");
  }
  for (const auto& [name, factor] : options.force_scales)
    check_actuator(name, options.force_scales_source);
  for (const MjcfActuator& actuator : model.actuators) {
    if (actuator.tendon < 0) {
      report.left_out_muscles.push_back(actuator.name + ": it drives no spatial tendon");
      continue;
    }
    std::string why;
    if (std::optional<Muscle> muscle =
            make_muscle(model, actuator, rig, rig_body, root, options, report, why)) {
      rig.muscles.push_back(std::move(*muscle));
      report.muscle_tendons.push_back(model.tendons[actuator.tendon].name);
    } else {
      report.left_out_muscles.push_back(actuator.name + ": " + why);
    }
  }
  for (const MjcfEndEffector& end : options.end_effectors) {
    if (rig.end_effector_on(end.body))
      throw Error({model.source, 0}, "end effector: '" + end.body + "' is given twice");
    rig.end_effectors.push_back(
        make_end_effector(model, tree, rig, end, report.end_points.emplace_back()));
  }
  if (options.contacts || !options.object.empty())
    add_mjcf_contacts(model, rig_body, options.object, rig, report.contacts.emplace());
  if (report_out) *report_out = std::move(report);
  return rig;
}

}  // namespace sinew
