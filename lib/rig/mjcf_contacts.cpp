#include "lib/rig/mjcf_contacts.h"

#include "lib/core/error.h"

namespace sinew {
namespace {

// Whether MuJoCo body `b` never moves: it and every body above it have no joints.
bool welded_to_world(const MjcfModel& model, int b) {
  for (int body = b; body > 0; body = model.bodies[body].parent) {
    for (const MjcfJoint& joint : model.joints) {
      if (joint.body == body) return false;
    }
  }
  return true;
}

// The joints of body `b`, in order.
std::vector<const MjcfJoint*> joints_of(const MjcfModel& model, int b) {
  std::vector<const MjcfJoint*> joints;
  for (const MjcfJoint& joint : model.joints) {
    if (joint.body == b) joints.push_back(&joint);
  }
  return joints;
}

// A free joint, or MyoDM's six: slides along x, y, z, then hinges about x, y, z, at O's origin.
bool is_free(const std::vector<const MjcfJoint*>& joints) {
  if (joints.size() == 1) return joints[0]->kind == MjcfJoint::Kind::Free;
  if (joints.size() != 6) return false;
  for (std::size_t k = 0; k < 6; ++k) {
    const MjcfJoint& joint = *joints[k];
    const MjcfJoint::Kind kind = k < 3 ? MjcfJoint::Kind::Slide : MjcfJoint::Kind::Hinge;
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(static_cast<Eigen::Index>(k % 3));
    if (joint.kind != kind || !joint.axis_M.isApprox(axis, 1e-9) || !joint.p_MA_M.isZero(1e-12) ||
        joint.qpos0 != 0)
      return false;
  }
  return true;
}

RigObject make_object(const MjcfModel& model, int b, const Rig& rig) {
  const MjcfBody& body = model.bodies[b];
  const SourceLocation at{model.source, 0};
  if (rig.find_body(body.name))
    throw Error(at,
                "the object '" + body.name + "' is a body of the rig (choose the root below it)");
  for (const MjcfBody& other : model.bodies) {
    if (other.parent == b)
      throw Error(at, "the object '" + body.name + "' has a body below it ('" + other.name +
                          "'): an object is one body");
  }
  if (!is_free(joints_of(model, b)))
    throw Error(at, "the object '" + body.name +
                        "' is not a free body: it needs a free joint, or three slides along its "
                        "x, y, z and three hinges about them (as MyoSuite's MyoDM objects)");
  if (!(body.mass > 0)) throw Error(at, "the object '" + body.name + "' has no mass");
  RigObject object;
  object.name = body.name;
  object.X_WO = body.X_WM;
  const Eigen::Matrix3d R_OW = body.X_WM.linear().transpose();
  object.mass.mass = body.mass;
  object.mass.center_of_mass = body.X_WM.inverse() * body.p_WCm;
  object.mass.inertia = R_OW * body.inertia_W * R_OW.transpose();
  return object;
}

ContactGeom::Shape shape_of(MjcfGeom::Type type) {
  switch (type) {
    case MjcfGeom::Type::Plane:
      return ContactGeom::Shape::Plane;
    case MjcfGeom::Type::Sphere:
      return ContactGeom::Shape::Sphere;
    case MjcfGeom::Type::Capsule:
      return ContactGeom::Shape::Capsule;
    case MjcfGeom::Type::Ellipsoid:
      return ContactGeom::Shape::Ellipsoid;
    case MjcfGeom::Type::Cylinder:
      return ContactGeom::Shape::Cylinder;
    case MjcfGeom::Type::Box:
      return ContactGeom::Shape::Box;
    default:
      return ContactGeom::Shape::Mesh;
  }
}

}  // namespace

void add_mjcf_contacts(const MjcfModel& model, const std::vector<int>& rig_body,
                       const std::string& object, Rig& rig, MjcfContactReport& report) {
  int object_body = -1;
  if (!object.empty()) {
    for (std::size_t b = 1; b < model.bodies.size(); ++b) {
      if (model.bodies[b].name == object) object_body = static_cast<int>(b);
    }
    if (object_body < 0)
      throw Error({model.source, 0}, "the object: no body '" + object + "' in the model");
    rig.object = make_object(model, object_body, rig);
  }
  for (const MjcfGeom& mjcf : model.contact_geoms) {
    ContactGeom geom;
    geom.name = mjcf.name;
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    if (rig_body[mjcf.body] >= 0) {
      const Body& body = rig.bodies[rig_body[mjcf.body]];
      geom.body = body.name;
      X_WB = body.X_WB;
    } else if (mjcf.body == object_body) {
      geom.body = object;
      X_WB = rig.object->X_WO;
    } else if (welded_to_world(model, mjcf.body)) {
      geom.body = "world";
    } else {
      report.left_out.push_back(mjcf.name + ": on " + model.bodies[mjcf.body].name +
                                ", which moves outside the rig");
      continue;
    }
    if (mjcf.type == MjcfGeom::Type::Other) {
      report.left_out.push_back(mjcf.name + ": a height field or another shape sinew lacks");
      continue;
    }
    geom.shape = shape_of(mjcf.type);
    geom.size = mjcf.size;
    geom.X_BG = X_WB.inverse() * mjcf.X_WG;
    if (geom.shape == ContactGeom::Shape::Mesh) {
      try {
        geom.mesh = convex_hull(mjcf.mesh_vertices_G);
      } catch (const Error& e) {
        report.left_out.push_back(mjcf.name + ": its mesh " + e.what());
        continue;
      }
    }
    geom.contype = mjcf.contype;
    geom.conaffinity = mjcf.conaffinity;
    geom.condim = mjcf.condim;
    geom.friction = mjcf.friction;
    geom.margin = mjcf.margin;
    geom.solref = mjcf.solref;
    geom.solimp = mjcf.solimp;
    (geom.body == "world"  ? report.in_world
     : geom.body == object ? report.on_object
                           : report.on_bodies)++;
    rig.contacts.push_back(std::move(geom));
  }
  if (rig.object && report.on_object == 0)
    throw Error({model.source, 0},
                "the object '" + object + "' has no contact geoms (contype or conaffinity set)");
}

}  // namespace sinew
