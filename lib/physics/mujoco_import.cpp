#include "lib/physics/mujoco_import.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/physics/mujoco_model.h"

namespace sinew {
namespace {

std::string name_of(const mjModel* m, mjtObj type, int id, const char* fallback) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : std::string(fallback) + std::to_string(id);
}

Eigen::Vector3d vector_at(const mjtNum* values, int index) {
  return {values[3 * index], values[3 * index + 1], values[3 * index + 2]};
}

// MuJoCo's 3×3 matrices are row-major.
Eigen::Matrix3d matrix_at(const mjtNum* values, int index) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = values[9 * index + 3 * r + c];
  }
  return R;
}

Eigen::Isometry3d body_pose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = matrix_at(d->xmat, body);
  X.translation() = vector_at(d->xpos, body);
  return X;
}

// Positions (and what follows from them) at the joint positions in d->qpos.
void run_kinematics(const mjModel* m, mjData* d) {
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_tendon(m, d);
}

MjcfJoint::Kind joint_kind(int type) {
  switch (type) {
    case mjJNT_FREE:
      return MjcfJoint::Kind::Free;
    case mjJNT_BALL:
      return MjcfJoint::Kind::Ball;
    case mjJNT_SLIDE:
      return MjcfJoint::Kind::Slide;
    default:
      return MjcfJoint::Kind::Hinge;
  }
}

// Points on the surface of primitive geom `g` in its own frame, enough for its hull: a
// latitude-longitude grid of the unit sphere (poles, seven rings of sixteen) stretched to the
// sphere, ellipsoid or capsule (its halves moved out along z by the half-length), two rings of
// the grid's equator for a cylinder, the corners of a box. Empty for other types.
std::vector<Eigen::Vector3d> primitive_points(const mjModel* m, int g) {
  const Eigen::Vector3d size = vector_at(m->geom_size, g);
  std::vector<Eigen::Vector3d> sphere;
  const double pi = 3.14159265358979323846;
  for (int i = 0; i <= 8; ++i) {
    const double polar = pi * i / 8;
    for (int j = 0; j < (i == 0 || i == 8 ? 1 : 16); ++j) {
      const double azimuth = 2 * pi * j / 16;
      sphere.emplace_back(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                          std::cos(polar));
    }
  }
  // The equator's z is cos(π/2), 6e-17, not 0.
  auto on_equator = [](const Eigen::Vector3d& p) { return std::abs(p.z()) < 1e-12; };
  std::vector<Eigen::Vector3d> points;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      for (const Eigen::Vector3d& p : sphere) points.push_back(size[0] * p);
      break;
    case mjGEOM_ELLIPSOID:
      for (const Eigen::Vector3d& p : sphere) points.push_back(p.cwiseProduct(size));
      break;
    case mjGEOM_CAPSULE:  // the equator ring at both ends of the cylindrical part
      for (const Eigen::Vector3d& p : sphere) {
        points.push_back(size[0] * p + Eigen::Vector3d(0, 0, p.z() >= 0 ? size[1] : -size[1]));
        if (on_equator(p)) points.push_back(size[0] * p - Eigen::Vector3d(0, 0, size[1]));
      }
      break;
    case mjGEOM_CYLINDER:
      for (const Eigen::Vector3d& p : sphere) {
        if (!on_equator(p)) continue;
        for (double z : {-size[1], size[1]})
          points.emplace_back(size[0] * p.x(), size[0] * p.y(), z);
      }
      break;
    case mjGEOM_BOX:
      for (int corner = 0; corner < 8; ++corner) {
        points.emplace_back(corner & 1 ? size[0] : -size[0], corner & 2 ? size[1] : -size[1],
                            corner & 4 ? size[2] : -size[2]);
      }
      break;
    default:
      break;
  }
  return points;
}

std::vector<MjcfBody> read_bodies(const mjModel* m, const mjData* d) {
  std::vector<MjcfBody> bodies(m->nbody);
  for (int b = 0; b < m->nbody; ++b) {
    MjcfBody& body = bodies[b];
    body.name = name_of(m, mjOBJ_BODY, b, "body");
    body.parent = b == 0 ? -1 : m->body_parentid[b];
    body.X_WM = body_pose(d, b);
    body.mass = m->body_mass[b];
    body.p_WCm = vector_at(d->xipos, b);
    Eigen::Matrix3d R_WI = matrix_at(d->ximat, b);  // the principal axes of inertia in W
    body.inertia_W = R_WI * vector_at(m->body_inertia, b).asDiagonal() * R_WI.transpose();
  }
  // MuJoCo stores a mesh's vertices re-centred and turned to the mesh's principal axes; the
  // geom's pose holds the offset, so the geom frame takes them back to where the file put them.
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_MESH) continue;
    const int mesh = m->geom_dataid[g];
    const Eigen::Matrix3d R_WG = matrix_at(d->geom_xmat, g);
    const Eigen::Vector3d p_WG = vector_at(d->geom_xpos, g);
    const float* vertices = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      Eigen::Vector3d p_G(vertices[3 * v], vertices[3 * v + 1], vertices[3 * v + 2]);
      bodies[m->geom_bodyid[g]].mesh_points_W.push_back(p_WG + R_WG * p_G);
    }
  }
  // A body without mesh geoms (MyoSuite's myofinger: capsules and a nail) is its primitive
  // geoms, except those a tendon wraps around (its pulleys and condyles, not bone).
  std::vector<bool> wrapped(static_cast<std::size_t>(m->ngeom), false);
  for (int w = 0; w < m->nwrap; ++w) {
    if (m->wrap_type[w] == mjWRAP_SPHERE || m->wrap_type[w] == mjWRAP_CYLINDER)
      wrapped[static_cast<std::size_t>(m->wrap_objid[w])] = true;
  }
  std::vector<std::vector<Eigen::Vector3d>> primitive_points_W(bodies.size());
  for (int g = 0; g < m->ngeom; ++g) {
    if (wrapped[static_cast<std::size_t>(g)] || !bodies[m->geom_bodyid[g]].mesh_points_W.empty())
      continue;
    const Eigen::Matrix3d R_WG = matrix_at(d->geom_xmat, g);
    const Eigen::Vector3d p_WG = vector_at(d->geom_xpos, g);
    for (const Eigen::Vector3d& p_G : primitive_points(m, g))
      primitive_points_W[m->geom_bodyid[g]].push_back(p_WG + R_WG * p_G);
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].mesh_points_W.empty()) bodies[b].mesh_points_W = primitive_points_W[b];
  }
  return bodies;
}

MjcfGeom::Type geom_type(int type) {
  switch (type) {
    case mjGEOM_PLANE:
      return MjcfGeom::Type::Plane;
    case mjGEOM_SPHERE:
      return MjcfGeom::Type::Sphere;
    case mjGEOM_CAPSULE:
      return MjcfGeom::Type::Capsule;
    case mjGEOM_ELLIPSOID:
      return MjcfGeom::Type::Ellipsoid;
    case mjGEOM_CYLINDER:
      return MjcfGeom::Type::Cylinder;
    case mjGEOM_BOX:
      return MjcfGeom::Type::Box;
    case mjGEOM_MESH:
      return MjcfGeom::Type::Mesh;
    default:
      return MjcfGeom::Type::Other;
  }
}

// The geoms that collide (contype or conaffinity set), at the rest pose.
std::vector<MjcfGeom> read_contact_geoms(const mjModel* m, const mjData* rest) {
  std::vector<MjcfGeom> geoms;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    MjcfGeom geom;
    geom.name = name_of(m, mjOBJ_GEOM, g, "geom");
    geom.body = m->geom_bodyid[g];
    geom.type = geom_type(m->geom_type[g]);
    geom.size = vector_at(m->geom_size, g);
    geom.X_WG.linear() = matrix_at(rest->geom_xmat, g);
    geom.X_WG.translation() = vector_at(rest->geom_xpos, g);
    if (m->geom_type[g] == mjGEOM_MESH) {
      const int mesh = m->geom_dataid[g];
      const float* vertices = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v)
        geom.mesh_vertices_G.emplace_back(vertices[3 * v], vertices[3 * v + 1],
                                          vertices[3 * v + 2]);
    }
    geom.contype = m->geom_contype[g];
    geom.conaffinity = m->geom_conaffinity[g];
    geom.condim = m->geom_condim[g];
    geom.friction = vector_at(m->geom_friction, g);
    geom.margin = m->geom_margin[g];
    std::copy(m->geom_solref + mjNREF * g, m->geom_solref + mjNREF * g + 2, geom.solref.begin());
    std::copy(m->geom_solimp + mjNIMP * g, m->geom_solimp + mjNIMP * g + 5, geom.solimp.begin());
    geoms.push_back(std::move(geom));
  }
  return geoms;
}

std::vector<MjcfJoint> read_joints(const mjModel* m) {
  std::vector<MjcfJoint> joints(m->njnt);
  for (int j = 0; j < m->njnt; ++j) {
    MjcfJoint& joint = joints[j];
    joint.name = name_of(m, mjOBJ_JOINT, j, "joint");
    joint.kind = joint_kind(m->jnt_type[j]);
    joint.body = m->jnt_bodyid[j];
    joint.axis_M = vector_at(m->jnt_axis, j);
    joint.p_MA_M = vector_at(m->jnt_pos, j);
    joint.limited = m->jnt_limited[j];
    joint.lower = m->jnt_range[2 * j];
    joint.upper = m->jnt_range[2 * j + 1];
    joint.qpos0 = m->qpos0[m->jnt_qposadr[j]];
    joint.damping = m->dof_damping[m->jnt_dofadr[j]];
    joint.armature = m->dof_armature[m->jnt_dofadr[j]];
    joint.stiffness = m->jnt_stiffness[j];
  }
  return joints;
}

std::vector<MjcfSite> read_sites(const mjModel* m, const mjData* rest) {
  std::vector<MjcfSite> sites(m->nsite);
  for (int s = 0; s < m->nsite; ++s) {
    sites[s].name = name_of(m, mjOBJ_SITE, s, "site");
    sites[s].body = m->site_bodyid[s];
    sites[s].p_W = vector_at(rest->site_xpos, s);
  }
  // A wrapping geom's wrap_prm is its side site, or −1.
  for (int w = 0; w < m->nwrap; ++w) {
    const int type = m->wrap_type[w];
    if (type == mjWRAP_SITE) sites[m->wrap_objid[w]].on_tendon = true;
    if ((type == mjWRAP_SPHERE || type == mjWRAP_CYLINDER) && m->wrap_prm[w] >= 0) {
      sites[static_cast<int>(m->wrap_prm[w])].on_tendon = true;
    }
  }
  return sites;
}

// Tendon t's definition: its sites and wrapping geoms in order, where they lie at rest.
std::vector<MjcfTendonElement> tendon_elements(const mjModel* m, const mjData* rest, int t) {
  std::vector<MjcfTendonElement> elements;
  for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
    const int type = m->wrap_type[w], object = m->wrap_objid[w];
    MjcfTendonElement element;
    if (type == mjWRAP_SITE) {
      element.kind = MjcfTendonElement::Kind::Site;
      element.name = name_of(m, mjOBJ_SITE, object, "site");
      element.body = m->site_bodyid[object];
      element.X_W.translation() = vector_at(rest->site_xpos, object);
    } else if (type == mjWRAP_SPHERE || type == mjWRAP_CYLINDER) {
      element.kind = type == mjWRAP_SPHERE ? MjcfTendonElement::Kind::Sphere
                                           : MjcfTendonElement::Kind::Cylinder;
      element.name = name_of(m, mjOBJ_GEOM, object, "geom");
      element.body = m->geom_bodyid[object];
      element.X_W.linear() = matrix_at(rest->geom_xmat, object);
      element.X_W.translation() = vector_at(rest->geom_xpos, object);
      element.radius = m->geom_size[3 * object];
      element.half_length = type == mjWRAP_CYLINDER ? m->geom_size[3 * object + 1] : 0;
      const int side = static_cast<int>(m->wrap_prm[w]);
      if (side >= 0) {
        element.side_site = name_of(m, mjOBJ_SITE, side, "site");
        element.side_body = m->site_bodyid[side];
        element.p_W_side = vector_at(rest->site_xpos, side);
      }
    } else {
      continue;  // a pulley: such tendons are not imported
    }
    elements.push_back(std::move(element));
  }
  return elements;
}

// The reference pose of the wrapped paths, in d->qpos.
void set_reference_pose(const mjModel* m, mjData* d, WrapReference reference) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  if (reference != WrapReference::MidRange) return;
  for (int j = 0; j < m->njnt; ++j) {
    if ((m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) && m->jnt_limited[j]) {
      d->qpos[m->jnt_qposadr[j]] = (m->jnt_range[2 * j] + m->jnt_range[2 * j + 1]) / 2;
    }
  }
}

// The spatial tendons' paths: their sites where they lie at rest (`rest`), and the points
// where MuJoCo's path touches a wrapping geom at the reference pose (`reference`), carried
// to rest with the geom's body.
std::vector<MjcfTendon> read_tendons(const mjModel* m, const mjData* rest,
                                     const mjData* reference) {
  std::vector<MjcfTendon> tendons;
  for (int t = 0; t < m->ntendon; ++t) {
    MjcfTendon tendon;
    tendon.name = name_of(m, mjOBJ_TENDON, t, "tendon");
    std::vector<int> sites;  // the sites of its definition, in order
    bool spatial = true;
    for (int w = m->tendon_adr[t]; w < m->tendon_adr[t] + m->tendon_num[t]; ++w) {
      switch (m->wrap_type[w]) {
        case mjWRAP_JOINT:
          spatial = false;
          break;
        case mjWRAP_PULLEY:
          tendon.has_pulley = true;
          break;
        case mjWRAP_SITE:
          sites.push_back(m->wrap_objid[w]);
          break;
        case mjWRAP_SPHERE:
        case mjWRAP_CYLINDER:
          ++tendon.wraps;
          break;
        default:
          break;
      }
    }
    if (!spatial) continue;  // a fixed tendon couples joints: no path to import
    tendon.elements = tendon_elements(m, rest, t);
    tendon.stiffness = m->tendon_stiffness[t];
    tendon.damping = m->tendon_damping[t];
    tendon.spring_length = m->tendon_lengthspring[t];
    tendon.length_at_reference = reference->ten_length[t];
    std::size_t next_site = 0;
    int previous_geom = -1;
    for (int p = reference->ten_wrapadr[t];
         p < reference->ten_wrapadr[t] + reference->ten_wrapnum[t]; ++p) {
      const int object = reference->wrap_obj[p];
      MjcfPathPoint point;
      if (object == -1 && next_site < sites.size()) {
        const int site = sites[next_site++];
        point.name = name_of(m, mjOBJ_SITE, site, "site");
        point.body = m->site_bodyid[site];
        point.p_W = vector_at(rest->site_xpos, site);
      } else if (object >= 0) {
        point.name = name_of(m, mjOBJ_GEOM, object, "geom");
        point.on_wrap = true;
        point.body = m->geom_bodyid[object];
        const Eigen::Vector3d p_M =
            body_pose(reference, point.body).inverse() * vector_at(reference->wrap_xpos, p);
        point.p_W = body_pose(rest, point.body) * p_M;
        if (object != previous_geom)
          ++tendon.wraps_touched;  // a touched geom gives two points in a row
      } else {
        continue;  // a pulley's marker
      }
      previous_geom = object;
      tendon.path.push_back(point);
    }
    tendons.push_back(std::move(tendon));
  }
  return tendons;
}

MjcfActuator::Kind actuator_kind(const mjModel* m, int u) {
  const int dyn = m->actuator_dyntype[u], gain = m->actuator_gaintype[u],
            bias = m->actuator_biastype[u];
  if (dyn == mjDYN_MUSCLE && gain == mjGAIN_MUSCLE && bias == mjBIAS_MUSCLE)
    return MjcfActuator::Kind::Muscle;
  if (dyn == mjDYN_NONE && gain == mjGAIN_FIXED && bias == mjBIAS_NONE)
    return MjcfActuator::Kind::Motor;
  if (dyn == mjDYN_NONE && gain == mjGAIN_FIXED && bias == mjBIAS_AFFINE)
    return MjcfActuator::Kind::PositionServo;
  return MjcfActuator::Kind::General;
}

// The tendon index of each model tendon in `tendons` (fixed tendons are left out there).
std::vector<MjcfActuator> read_actuators(const mjModel* m, const std::vector<MjcfTendon>& tendons) {
  std::vector<MjcfActuator> actuators;
  for (int u = 0; u < m->nu; ++u) {
    MjcfActuator actuator;
    actuator.name = name_of(m, mjOBJ_ACTUATOR, u, "actuator");
    if (m->actuator_trntype[u] == mjTRN_TENDON) {
      const std::string tendon = name_of(m, mjOBJ_TENDON, m->actuator_trnid[2 * u], "tendon");
      for (std::size_t t = 0; t < tendons.size(); ++t) {
        if (tendons[t].name == tendon) actuator.tendon = static_cast<int>(t);
      }
    }
    const mjtNum* gain = m->actuator_gainprm + mjNGAIN * u;
    actuator.kind = actuator_kind(m, u);
    std::copy(gain, gain + actuator.gain.size(), actuator.gain.begin());
    std::copy(m->actuator_dynprm + mjNDYN * u, m->actuator_dynprm + mjNDYN * u + 2,
              actuator.time_constants.begin());
    std::copy(m->actuator_lengthrange + 2 * u, m->actuator_lengthrange + 2 * u + 2,
              actuator.length_range.begin());
    if (m->actuator_gaintype[u] == mjGAIN_MUSCLE && gain[2] > 0) {
      actuator.force = gain[2];  // the muscle's peak active force
    } else if (m->actuator_gaintype[u] == mjGAIN_MUSCLE && gain[2] < 0 && gain[3] > 0 &&
               m->actuator_acc0[u] > 0) {
      // force="-1" (MyoSuite's myofinger): MuJoCo scales the peak force as scale / acc0 when
      // it runs (mju_muscleGain), the acceleration unit force gives at qpos0.
      actuator.force = gain[3] / m->actuator_acc0[u];
    } else if (m->actuator_forcelimited[u]) {
      actuator.force = std::max(std::abs(m->actuator_forcerange[2 * u]),
                                std::abs(m->actuator_forcerange[2 * u + 1]));
    }
    actuators.push_back(actuator);
  }
  return actuators;
}

}  // namespace

MjcfModel load_mjcf_model(const std::string& path, const MjcfLoadOptions& options) {
  MujocoModel model = load_mujoco_model_file(path);
  const mjModel* m = model.get();
  MujocoData rest(mj_makeData(m)), reference(mj_makeData(m));
  mju_copy(rest->qpos, m->qpos0, m->nq);
  run_kinematics(m, rest.get());
  set_reference_pose(m, reference.get(), options.wrap_reference);
  run_kinematics(m, reference.get());

  MjcfModel out;
  out.source = path;
  out.name = m->names;  // the model's name comes first in MuJoCo's name buffer
  out.gravity = vector_at(m->opt.gravity, 0);
  out.bodies = read_bodies(m, rest.get());
  out.joints = read_joints(m);
  out.sites = read_sites(m, rest.get());
  out.contact_geoms = read_contact_geoms(m, rest.get());
  out.tendons = read_tendons(m, rest.get(), reference.get());
  out.actuators = read_actuators(m, out.tendons);
  return out;
}

std::vector<std::array<double, 2>> mjcf_length_ranges(const std::string& path,
                                                      const std::vector<std::string>& actuators) {
  MujocoModel model = load_mujoco_model_file(path, true);
  std::vector<std::array<double, 2>> ranges;
  for (const std::string& name : actuators) {
    const int u = mj_name2id(model.get(), mjOBJ_ACTUATOR, name.c_str());
    if (u < 0) throw Error({path, 0}, "MuJoCo: no actuator named '" + name + "'");
    ranges.push_back({model->actuator_lengthrange[2 * u], model->actuator_lengthrange[2 * u + 1]});
  }
  return ranges;
}

TendonLengths mjcf_tendon_lengths(const std::string& path, const std::vector<std::string>& joints,
                                  const std::vector<std::vector<double>>& rows) {
  MujocoModel model = load_mujoco_model_file(path);
  const mjModel* m = model.get();
  MujocoData data(mj_makeData(m));
  mjData* d = data.get();
  std::vector<int> address;
  for (const std::string& name : joints) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (joint < 0 || (m->jnt_type[joint] != mjJNT_HINGE && m->jnt_type[joint] != mjJNT_SLIDE)) {
      throw Error({path, 0}, "MuJoCo: no hinge or slide joint named '" + name + "'");
    }
    address.push_back(m->jnt_qposadr[joint]);
  }
  TendonLengths out;
  for (int t = 0; t < m->ntendon; ++t) out.tendons.push_back(name_of(m, mjOBJ_TENDON, t, "tendon"));
  for (const std::vector<double>& row : rows) {
    if (row.size() != address.size())
      throw Error("a pose of " + std::to_string(row.size()) + " values for " +
                  std::to_string(address.size()) + " joints");
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (std::size_t c = 0; c < row.size(); ++c) d->qpos[address[c]] = row[c];
    run_kinematics(m, d);
    out.lengths.emplace_back(d->ten_length, d->ten_length + m->ntendon);
  }
  return out;
}

}  // namespace sinew
