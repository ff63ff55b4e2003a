// The MuJoCo backend of PhysicsWorld. The model comes from rig_to_mjcf (the one Rig → MJCF
// path), compiled from memory, with the run-time options (time step, gravity, integrator,
// contacts, armature, limit softness) in it.
//
// The kinematic base: a kinematic root is a mocap body (rig_to_mjcf's mocap_kinematic_root),
// so its pose is set directly and the bodies welded to it follow; the finger hangs from it by
// its joints. Only such a base is kinematic: a kinematic body below a moving joint is refused.
//
// Each step is mj_step1 (positions, velocities: the state the muscle model reads) and
// mj_step2 (forces, constraints, integration), with the accumulated point forces put into
// qfrc_applied in between (as mj_applyFT would, mujoco_forces.h). MuJoCo resets a simulation whose
// numbers go bad (NaN or beyond 1e10); that reset is reported as an Error, never passed on as a
// state.

#include <algorithm>
#include <array>

#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_forces.h"
#include "lib/physics/mujoco_model.h"
#include "lib/physics/physics_world.h"

namespace sinew {
namespace {

// The bodies welded to the root by fixed joints: the kinematic base a mocap root carries.
std::vector<bool> welded_to_root(const Rig& rig) {
  std::vector<bool> welded(rig.bodies.size(), false);
  if (!rig.bodies.empty()) welded[0] = true;
  for (std::size_t b = 1; b < rig.bodies.size(); ++b) {
    const Joint* joint = rig.joint_to(rig.bodies[b].name);
    const int parent = joint ? rig.body_index(joint->parent) : -1;
    welded[b] = joint && joint->axes.empty() && parent >= 0 && welded[parent];
  }
  return welded;
}

void check_kinematic_bodies(const Rig& rig) {
  const std::vector<bool> base = welded_to_root(rig);
  for (std::size_t b = 0; b < rig.bodies.size(); ++b) {
    if (rig.bodies[b].kinematic && !(base[b] && rig.bodies[0].kinematic)) {
      throw Error("body " + rig.bodies[b].name +
                  " is kinematic but not part of a kinematic base (a kinematic root and the bodies "
                  "welded to it): "
                  "the MuJoCo backend moves only such a base");
    }
  }
}

int find_id(const mjModel* m, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw Error("MuJoCo model: no " + std::string(what) + " named '" + name + "'");
  return id;
}

class MujocoWorld final : public PhysicsWorld {
 public:
  MujocoWorld(const Rig& rig, const PhysicsOptions& options);

  double time() const override { return data_->time; }
  Eigen::Isometry3d body_pose(int body) const override;
  void body_poses(std::vector<Eigen::Isometry3d>& X_WB) const override;
  Eigen::VectorXd joint_positions() const override;
  Eigen::VectorXd joint_velocities() const override;
  double mechanical_energy() const override;
  void set_joint_positions(const Eigen::VectorXd& q) override;
  void set_joint_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) override;
  void set_base_pose(const Eigen::Isometry3d& X_WB, BaseMove move) override;
  void apply_force(int body, const Eigen::Vector3d& force_W, const Eigen::Vector3d& p_W) override;
  void apply_forces(const std::vector<PointForce>& forces) override;
  void step() override;
  Eigen::VectorXd generalized_forces(const std::vector<PointForce>& forces) const override;
  Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& qacc) const override;
  void set_excitations(const Eigen::VectorXd& u) override;
  Eigen::VectorXd muscle_activations() const override;
  void muscle_torques(Eigen::MatrixXd& per_activation, Eigen::VectorXd& passive) const override;
  void activation_range(int steps, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd excitations_for(const Eigen::VectorXd& a, int steps) const override;
  bool has_object() const override { return object_body_ >= 0; }
  Eigen::Isometry3d object_pose() const override;
  Eigen::Vector3d object_velocity() const override;
  void set_object_pose(const Eigen::Isometry3d& X_WO) override;
  void apply_object_force(const Eigen::Vector3d& force_W, const Eigen::Vector3d& p_W) override;
  std::vector<ObjectContact> object_contacts() const override;
  Eigen::VectorXd contact_forces() const override { return contact_forces_; }
  WorldState save_state() const override;
  void restore_state(const WorldState& state) override;

 private:
  // The mean activation of MuJoCo actuator `actuator` over `steps` steps from activation `act`
  // under excitation `ctrl`, as MuJoCo integrates it (Euler: act += dt · act_dot, each step's
  // force from the activation at its start).
  double mean_activation(int actuator, double act, double ctrl, int steps) const;
  // Brings positions and velocities (kinematics, mass matrix, passive forces) up to date
  // with the state: mj_step1, once per state change.
  void ensure_forward() const;
  // The object's body and its free joint, or an Error where the world has none.
  void check_object() const;
  // Adds a point force on MuJoCo body `id` to those gathered for the next step.
  void gather_force(int id, const Eigen::Vector3d& force_W, const Eigen::Vector3d& p_W);
  // contact_forces_ from the step just taken (its constraint forces are gone at the next
  // mj_step1).
  void gather_contact_forces();
  // X_WB of MuJoCo body `id`, from the kinematics.
  void pose_of(int id, Eigen::Isometry3d& X) const;
  // An Error when MuJoCo has found (and reset) a bad state since the world was made or
  // last restored.
  void check_engine_warnings() const;

  MujocoModel model_;
  MujocoData data_;
  std::unique_ptr<WrenchToJoints> wrench_to_joints_;
  std::vector<int> body_id_;              // rig body → MuJoCo body
  std::vector<char> movable_;             // rig body has degrees of freedom
  std::vector<int> qpos_, dof_;           // per joint coordinate: MuJoCo qpos and qvel address
  int mocap_ = -1;                        // the kinematic root's mocap index, or −1
  int base_qpos_ = -1, base_dof_ = -1;    // a welded base's free joint (mjcf.h), or −1
  int object_body_ = -1;                  // the object's MuJoCo body, or −1
  int object_qpos_ = 0, object_dof_ = 0;  // its free joint's addresses
  Eigen::VectorXd contact_forces_;        // of the last step
  std::vector<int> actuator_;             // per rig muscle: its MuJoCo actuator, or −1
  // Point forces gathered for the next step, per MuJoCo body (nbody × 3): their sum and
  // their moment about the world origin (N, N·m, in W).
  std::vector<mjtNum> force_, moment_;
  bool pushed_ = false;        // any force gathered
  MujocoModel inverse_model_;  // the model without its joint limits, for inverse dynamics
  MujocoData scratch_;  // a copy of the state for inverse dynamics, which writes into its data
  mutable bool forward_ = false;
};

MujocoWorld::MujocoWorld(const Rig& rig, const PhysicsOptions& options)
    : PhysicsWorld(rig, options) {
  check_physics_options(options);
  check_kinematic_bodies(rig);
  // The model carries the physics options (time step, gravity, integrator, contacts, the
  // joints' armature and near-hard limits, the PGS solver): rig-import --mjcf exports the same.
  model_ = load_world_model(rig, options);
  mjModel* m = model_.get();
  data_.reset(mj_makeData(m));
  if (!data_) throw Error("MuJoCo: cannot allocate the simulation data");

  for (const Body& body : rig.bodies) {
    const int id = find_id(m, mjOBJ_BODY, body.name, "body");
    body_id_.push_back(id);
    movable_.push_back(m->body_weldid[id] != 0 && !body.kinematic);
  }
  for (const JointCoordinate& c : joint_coordinates(rig)) {
    const Joint& joint = rig.joints[c.joint];
    const int id =
        find_id(m, mjOBJ_JOINT, mjcf_joint_name(joint.name, joint.axes[c.axis].name), "joint");
    qpos_.push_back(m->jnt_qposadr[id]);
    dof_.push_back(m->jnt_dofadr[id]);
  }
  if (!rig.bodies.empty() && rig.bodies[0].kinematic) {
    mocap_ = m->body_mocapid[body_id_[0]];
    if (mocap_ < 0) {  // a welded base: its target is the mocap body
      mocap_ = m->body_mocapid[find_id(m, mjOBJ_BODY, "sinew.base_target", "body")];
      const int joint = find_id(m, mjOBJ_JOINT, rig.bodies[0].name + ".free", "joint");
      base_qpos_ = m->jnt_qposadr[joint];
      base_dof_ = m->jnt_dofadr[joint];
    }
  }
  for (const Muscle& muscle : rig.muscles)
    actuator_.push_back(options.model_muscles && muscle.model
                            ? find_id(m, mjOBJ_ACTUATOR, muscle.name, "actuator")
                            : -1);
  if (options.model_contacts && rig.object && !rig.contacts.empty()) {
    object_body_ = find_id(m, mjOBJ_BODY, rig.object->name, "body");
    const int joint = find_id(m, mjOBJ_JOINT, rig.object->name + ".free", "joint");
    object_qpos_ = m->jnt_qposadr[joint];
    object_dof_ = m->jnt_dofadr[joint];
  }
  contact_forces_.setZero(static_cast<Eigen::Index>(dof_.size()));
  wrench_to_joints_ = std::make_unique<WrenchToJoints>(m);
  force_.assign(3 * m->nbody, 0);
  moment_.assign(3 * m->nbody, 0);
  inverse_model_.reset(mj_copyModel(nullptr, m));
  if (!inverse_model_) throw Error("MuJoCo: cannot copy the model");
  inverse_model_->opt.disableflags |= mjDSBL_LIMIT;
  // Contacts are the caller's to add (contact_forces): for accelerations asked of the joints
  // alone, the inverse contact model would find the forces of an object that does not move.
  if (options.model_contacts) inverse_model_->opt.disableflags |= mjDSBL_CONTACT;
  scratch_.reset(mj_makeData(inverse_model_.get()));
  if (!scratch_) throw Error("MuJoCo: cannot allocate the simulation data");
}

void MujocoWorld::ensure_forward() const {
  if (forward_) return;
  mj_step1(model_.get(), data_.get());
  check_engine_warnings();
  forward_ = true;
}

void MujocoWorld::check_engine_warnings() const {
  static constexpr std::array<std::pair<int, const char*>, 3> bad = {
      {{mjWARN_BADQPOS, "positions"},
       {mjWARN_BADQVEL, "velocities"},
       {mjWARN_BADQACC, "accelerations"}}};
  for (const auto& [warning, what] : bad) {
    if (data_->warning[warning].number > 0) {
      throw Error(std::string("MuJoCo found a bad number (NaN or beyond 1e10) in the ") + what);
    }
  }
  // Never a constraint dropped for want of room (rig_to_mjcf's constraint_rows).
  if (data_->warning[mjWARN_CNSTRFULL].number > 0) {
    throw Error("MuJoCo had no room for the constraints (njmax " + std::to_string(model_->njmax) +
                ")");
  }
}

Eigen::Isometry3d MujocoWorld::body_pose(int body) const {
  ensure_forward();
  Eigen::Isometry3d X;
  pose_of(body_id_[body], X);
  return X;
}

void MujocoWorld::body_poses(std::vector<Eigen::Isometry3d>& X_WB) const {
  ensure_forward();
  X_WB.resize(body_id_.size());
  for (std::size_t b = 0; b < body_id_.size(); ++b) pose_of(body_id_[b], X_WB[b]);
}

void MujocoWorld::pose_of(int id, Eigen::Isometry3d& X) const {
  const mjtNum* x = data_->xpos + 3 * id;
  const mjtNum* R = data_->xmat + 9 * id;  // row-major
  X.matrix() << R[0], R[1], R[2], x[0], R[3], R[4], R[5], x[1], R[6], R[7], R[8], x[2], 0, 0, 0, 1;
}

Eigen::VectorXd MujocoWorld::joint_positions() const {
  Eigen::VectorXd q(static_cast<Eigen::Index>(qpos_.size()));
  for (std::size_t i = 0; i < qpos_.size(); ++i) q[i] = data_->qpos[qpos_[i]];
  return q;
}

Eigen::VectorXd MujocoWorld::joint_velocities() const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(dof_.size()));
  for (std::size_t i = 0; i < dof_.size(); ++i) v[i] = data_->qvel[dof_[i]];
  return v;
}

double MujocoWorld::mechanical_energy() const {
  ensure_forward();
  // MuJoCo computes energy only while its flag is on; on only here, steps skip the work.
  mjModel* m = model_.get();
  m->opt.enableflags |= mjENBL_ENERGY;
  mj_energyPos(m, data_.get());
  mj_energyVel(m, data_.get());
  m->opt.enableflags &= ~mjENBL_ENERGY;
  return data_->energy[0] + data_->energy[1];
}

void MujocoWorld::set_joint_positions(const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(qpos_.size())) {
    throw Error("the rig has " + std::to_string(qpos_.size()) + " joint coordinates, not " +
                std::to_string(q.size()));
  }
  for (std::size_t i = 0; i < qpos_.size(); ++i)
    data_->qpos[qpos_[i]] = q[static_cast<Eigen::Index>(i)];
  mju_zero(data_->qvel, model_->nv);
  mju_zero(data_->qacc_warmstart, model_->nv);
  mju_zero(data_->act, model_->na);  // at rest: the muscles too
  forward_ = false;
}

void MujocoWorld::set_joint_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const auto n = static_cast<Eigen::Index>(qpos_.size());
  if (q.size() != n || v.size() != n) {
    throw Error("the rig has " + std::to_string(n) + " joint coordinates, not " +
                std::to_string(q.size()) + " positions and " + std::to_string(v.size()) + " rates");
  }
  for (std::size_t i = 0; i < qpos_.size(); ++i) {
    data_->qpos[qpos_[i]] = q[static_cast<Eigen::Index>(i)];
    data_->qvel[dof_[i]] = v[static_cast<Eigen::Index>(i)];
  }
  forward_ = false;
}

void MujocoWorld::set_base_pose(const Eigen::Isometry3d& X_WB, BaseMove move) {
  if (mocap_ < 0)
    throw Error("the rig's root " + rig().bodies.front().name +
                " is not kinematic: it has no base to move");
  const Eigen::Quaterniond q(X_WB.linear());
  mjtNum* pos = data_->mocap_pos + 3 * mocap_;
  mjtNum* quat = data_->mocap_quat + 4 * mocap_;
  for (int i = 0; i < 3; ++i) pos[i] = X_WB.translation()[i];
  quat[0] = q.w();
  quat[1] = q.x();
  quat[2] = q.y();
  quat[3] = q.z();
  if (base_qpos_ >= 0 && move == BaseMove::Place) {
    mju_copy(data_->qpos + base_qpos_, pos, 3);
    mju_copy(data_->qpos + base_qpos_ + 3, quat, 4);
    mju_zero(data_->qvel + base_dof_, 6);
  }
  forward_ = false;
}

void MujocoWorld::apply_force(int body, const Eigen::Vector3d& force_W,
                              const Eigen::Vector3d& p_W) {
  apply_forces({PointForce{body, force_W, p_W}});
}

void MujocoWorld::apply_forces(const std::vector<PointForce>& forces) {
  for (const PointForce& f : forces) {
    if (movable_[f.body]) gather_force(body_id_[f.body], f.force_W, f.p_W);
  }
}

void MujocoWorld::gather_force(int id, const Eigen::Vector3d& v, const Eigen::Vector3d& p) {
  mjtNum* F = force_.data() + 3 * id;
  mjtNum* M = moment_.data() + 3 * id;
  F[0] += v[0];
  F[1] += v[1];
  F[2] += v[2];
  M[0] += p[1] * v[2] - p[2] * v[1];
  M[1] += p[2] * v[0] - p[0] * v[2];
  M[2] += p[0] * v[1] - p[1] * v[0];
  pushed_ = true;
}

void MujocoWorld::check_object() const {
  if (object_body_ < 0)
    throw Error("the world has no object (a rig with an object, and model contacts)");
}

Eigen::Isometry3d MujocoWorld::object_pose() const {
  check_object();
  ensure_forward();
  Eigen::Isometry3d X;
  pose_of(object_body_, X);
  return X;
}

Eigen::Vector3d MujocoWorld::object_velocity() const {
  check_object();
  const mjtNum* v = data_->qvel + object_dof_;  // a free joint's: linear (in W), then angular
  return {v[0], v[1], v[2]};
}

void MujocoWorld::set_object_pose(const Eigen::Isometry3d& X_WO) {
  check_object();
  const Eigen::Quaterniond q(X_WO.linear());
  mjtNum* qpos = data_->qpos + object_qpos_;
  for (int i = 0; i < 3; ++i) qpos[i] = X_WO.translation()[i];
  qpos[3] = q.w();
  qpos[4] = q.x();
  qpos[5] = q.y();
  qpos[6] = q.z();
  mju_zero(data_->qvel + object_dof_, 6);
  forward_ = false;
}

void MujocoWorld::apply_object_force(const Eigen::Vector3d& force_W, const Eigen::Vector3d& p_W) {
  check_object();
  gather_force(object_body_, force_W, p_W);
}

std::vector<ObjectContact> MujocoWorld::object_contacts() const {
  std::vector<ObjectContact> contacts;
  if (object_body_ < 0) return contacts;
  ensure_forward();  // mj_step1 finds the contacts
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& contact = d->contact[c];
    const int body1 = m->geom_bodyid[contact.geom1], body2 = m->geom_bodyid[contact.geom2];
    // The frame's first row is the normal, from geom1 to geom2.
    const int hand = body1 == object_body_ ? body2 : body2 == object_body_ ? body1 : -1;
    const auto found = std::find(body_id_.begin(), body_id_.end(), hand);
    if (hand < 0 || found == body_id_.end()) continue;
    const double sign = body2 == object_body_ ? 1 : -1;
    contacts.push_back(
        {static_cast<int>(found - body_id_.begin()),
         Eigen::Vector3d(contact.pos[0], contact.pos[1], contact.pos[2]),
         sign * Eigen::Vector3d(contact.frame[0], contact.frame[1], contact.frame[2])});
  }
  return contacts;
}

void MujocoWorld::gather_contact_forces() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  contact_forces_.setZero(static_cast<Eigen::Index>(dof_.size()));
  if (d->nefc == 0) return;
  // Jᵀf over the contact rows of the step's constraints alone.
  std::vector<mjtNum> force(d->efc_force, d->efc_force + d->nefc), qfrc(m->nv, 0);
  for (int row = 0; row < d->nefc; ++row) {
    const int type = d->efc_type[row];
    if (type != mjCNSTR_CONTACT_FRICTIONLESS && type != mjCNSTR_CONTACT_PYRAMIDAL &&
        type != mjCNSTR_CONTACT_ELLIPTIC)
      force[row] = 0;
  }
  mj_mulJacTVec(m, d, qfrc.data(), force.data());
  for (std::size_t i = 0; i < dof_.size(); ++i)
    contact_forces_[static_cast<Eigen::Index>(i)] = qfrc[dof_[i]];
}

void MujocoWorld::step() {
  ensure_forward();
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  if (pushed_) {
    wrench_to_joints_->add(m, d, force_.data(), moment_.data(), d->qfrc_applied);
    std::fill(force_.begin(), force_.end(), 0);
    std::fill(moment_.begin(), moment_.end(), 0);
    pushed_ = false;
  }
  mj_step2(m, d);
  if (options().model_contacts) gather_contact_forces();
  mju_zero(d->qfrc_applied, m->nv);
  forward_ = false;
  check_engine_warnings();
}

Eigen::VectorXd MujocoWorld::generalized_forces(const std::vector<PointForce>& forces) const {
  ensure_forward();
  const mjModel* m = model_.get();
  std::vector<mjtNum> force(3 * m->nbody, 0), moment(3 * m->nbody, 0), qfrc(m->nv, 0);
  for (const PointForce& f : forces) {
    if (!movable_[f.body]) continue;
    const Eigen::Vector3d moment_W = f.p_W.cross(f.force_W);
    for (int k = 0; k < 3; ++k) {
      force[3 * body_id_[f.body] + k] += f.force_W[k];
      moment[3 * body_id_[f.body] + k] += moment_W[k];
    }
  }
  wrench_to_joints_->add(m, data_.get(), force.data(), moment.data(), qfrc.data());
  Eigen::VectorXd tau(static_cast<Eigen::Index>(dof_.size()));
  for (std::size_t i = 0; i < dof_.size(); ++i) tau[static_cast<Eigen::Index>(i)] = qfrc[dof_[i]];
  return tau;
}

Eigen::VectorXd MujocoWorld::inverse_dynamics(const Eigen::VectorXd& qacc) const {
  if (qacc.size() != static_cast<Eigen::Index>(dof_.size())) {
    throw Error("the rig has " + std::to_string(dof_.size()) + " joint coordinates, not " +
                std::to_string(qacc.size()) + " accelerations");
  }
  const mjModel* m = inverse_model_.get();
  mjData* d = scratch_.get();
  // The state only: mj_inverse computes everything else from it, and the whole of mjData
  // (mj_copyData: its arena too) is most of a controller's cost when it asks every frame.
  const mjData* state = data_.get();
  d->time = state->time;
  mju_copy(d->qpos, state->qpos, m->nq);
  mju_copy(d->qvel, state->qvel, m->nv);
  mju_copy(d->act, state->act, m->na);
  mju_copy(d->mocap_pos, state->mocap_pos, 3 * m->nmocap);
  mju_copy(d->mocap_quat, state->mocap_quat, 4 * m->nmocap);
  mju_zero(d->qacc, m->nv);
  for (std::size_t i = 0; i < dof_.size(); ++i)
    d->qacc[dof_[i]] = qacc[static_cast<Eigen::Index>(i)];
  mj_inverse(m, d);
  Eigen::VectorXd tau(static_cast<Eigen::Index>(dof_.size()));
  for (std::size_t i = 0; i < dof_.size(); ++i)
    tau[static_cast<Eigen::Index>(i)] = d->qfrc_inverse[dof_[i]];
  return tau;
}

void MujocoWorld::set_excitations(const Eigen::VectorXd& u) {
  if (u.size() != static_cast<Eigen::Index>(actuator_.size()))
    throw Error("the rig has " + std::to_string(actuator_.size()) + " muscles, not " +
                std::to_string(u.size()) + " excitations");
  for (std::size_t k = 0; k < actuator_.size(); ++k) {
    if (actuator_[k] >= 0) data_->ctrl[actuator_[k]] = u[static_cast<Eigen::Index>(k)];
  }
}

Eigen::VectorXd MujocoWorld::muscle_activations() const {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(actuator_.size()));
  for (std::size_t k = 0; k < actuator_.size(); ++k) {
    const int u = actuator_[k];
    // MuJoCo 2.2 keeps the actuators with a state (activation dynamics) last, one act each.
    if (u >= 0 && model_->actuator_dyntype[u] != mjDYN_NONE)
      a[static_cast<Eigen::Index>(k)] = data_->act[u - (model_->nu - model_->na)];
  }
  return a;
}

void MujocoWorld::muscle_torques(Eigen::MatrixXd& per_activation, Eigen::VectorXd& passive) const {
  ensure_forward();  // lengths, velocities and moment arms of the state
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const Eigen::Index coordinates = static_cast<Eigen::Index>(dof_.size());
  per_activation.setZero(coordinates, static_cast<Eigen::Index>(actuator_.size()));
  passive.setZero(coordinates);
  for (std::size_t k = 0; k < actuator_.size(); ++k) {
    const int u = actuator_[k];
    if (u < 0) continue;
    const mjtNum* range = m->actuator_lengthrange + 2 * u;
    const mjtNum gain = mju_muscleGain(d->actuator_length[u], d->actuator_velocity[u], range,
                                       m->actuator_acc0[u], m->actuator_gainprm + mjNGAIN * u);
    const mjtNum bias = mju_muscleBias(d->actuator_length[u], range, m->actuator_acc0[u],
                                       m->actuator_biasprm + mjNBIAS * u);
    const mjtNum* moment = d->actuator_moment + static_cast<std::size_t>(u) * m->nv;  // dense
    for (Eigen::Index i = 0; i < coordinates; ++i) {
      const mjtNum arm = moment[dof_[static_cast<std::size_t>(i)]];
      per_activation(i, static_cast<Eigen::Index>(k)) = arm * gain;
      passive[i] += arm * bias;
    }
  }
}

double MujocoWorld::mean_activation(int actuator, double act, double ctrl, int steps) const {
  const mjtNum* prm = model_->actuator_dynprm + mjNDYN * actuator;
  double sum = 0;
  for (int k = 0; k < steps; ++k) {
    sum += act;
    act += model_->opt.timestep * mju_muscleDynamics(ctrl, act, prm);
  }
  return sum / steps;
}

void MujocoWorld::activation_range(int steps, Eigen::VectorXd& lower,
                                   Eigen::VectorXd& upper) const {
  const Eigen::VectorXd now = muscle_activations();
  lower.setZero(now.size());
  upper.setOnes(now.size());
  for (std::size_t k = 0; k < actuator_.size(); ++k) {
    if (actuator_[k] < 0) continue;
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    lower[i] = mean_activation(actuator_[k], now[i], 0, steps);
    upper[i] = mean_activation(actuator_[k], now[i], 1, steps);
  }
}

Eigen::VectorXd MujocoWorld::excitations_for(const Eigen::VectorXd& a, int steps) const {
  const Eigen::VectorXd now = muscle_activations();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(a.size());
  for (std::size_t k = 0; k < actuator_.size(); ++k) {
    const int actuator = actuator_[k];
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    if (actuator < 0 || i >= a.size()) continue;
    if (mean_activation(actuator, now[i], 1, steps) <= a[i]) {
      u[i] = 1;
      continue;
    }
    if (mean_activation(actuator, now[i], 0, steps) >= a[i]) continue;  // 0
    double low = 0, high = 1;  // the mean rises with the excitation: bisection
    for (int iteration = 0; iteration < 48; ++iteration) {
      const double middle = (low + high) / 2;
      (mean_activation(actuator, now[i], middle, steps) < a[i] ? low : high) = middle;
    }
    u[i] = (low + high) / 2;
  }
  return u;
}

WorldState MujocoWorld::save_state() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  WorldState state;
  std::vector<double>& v = state.values;
  v.push_back(d->time);
  v.insert(v.end(), d->qpos, d->qpos + m->nq);
  v.insert(v.end(), d->qvel, d->qvel + m->nv);
  v.insert(v.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
  v.insert(v.end(), d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  v.insert(v.end(), d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
  v.insert(v.end(), d->act, d->act + m->na);
  return state;
}

void MujocoWorld::restore_state(const WorldState& state) {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  const std::size_t size = 1 + m->nq + 2 * m->nv + 7 * m->nmocap + m->na;
  if (state.values.size() != size)
    throw Error("a saved state of another world cannot be restored here");
  const double* v = state.values.data();
  d->time = *v++;
  auto take = [&v](mjtNum* target, int count) {
    std::copy(v, v + count, target);
    v += count;
  };
  take(d->qpos, m->nq);
  take(d->qvel, m->nv);
  take(d->qacc_warmstart, m->nv);
  take(d->mocap_pos, 3 * m->nmocap);
  take(d->mocap_quat, 4 * m->nmocap);
  take(d->act, m->na);
  std::fill(force_.begin(), force_.end(), 0);
  std::fill(moment_.begin(), moment_.end(), 0);
  pushed_ = false;
  contact_forces_.setZero();
  mju_zero(d->qfrc_applied, m->nv);
  for (mjWarningStat& warning : d->warning)
    warning = mjWarningStat{};  // a blown-up world may start again
  forward_ = false;
}

}  // namespace

std::unique_ptr<PhysicsWorld> make_physics_world(const Rig& rig, const PhysicsOptions& options) {
  return std::make_unique<MujocoWorld>(rig, options);
}

}  // namespace sinew
