#include "lib/physics/mujoco_model_check.h"

#include "lib/core/error.h"
#include "lib/physics/mujoco_model.h"

namespace sinew {
namespace {

Eigen::Vector3d vector_at(const mjtNum* values, int index) {
  return {values[3 * index], values[3 * index + 1], values[3 * index + 2]};
}

}  // namespace

MjcfSummary inspect_mjcf(const std::string& xml,
                         const std::map<std::string, double>& joint_positions) {
  return inspect_mjcf_poses(xml, {joint_positions}).front();
}

std::vector<MjcfSummary> inspect_mjcf_poses(
    const std::string& xml, const std::vector<std::map<std::string, double>>& poses) {
  MujocoModel model = load_mujoco_model(xml);
  const mjModel* m = model.get();
  MujocoData data(mj_makeData(m));
  mjData* d = data.get();
  std::vector<MjcfSummary> summaries;
  for (const std::map<std::string, double>& joint_positions : poses) {
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (const auto& [name, value] : joint_positions) {
      int joint = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (joint < 0 || (m->jnt_type[joint] != mjJNT_HINGE && m->jnt_type[joint] != mjJNT_SLIDE)) {
        throw Error("MuJoCo: no hinge or slide joint named '" + name + "'");
      }
      d->qpos[m->jnt_qposadr[joint]] = value;
    }
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_tendon(m, d);

    MjcfSummary summary;
    summary.bodies = m->nbody;
    summary.joints = m->njnt;
    summary.tendons = m->ntendon;
    summary.sites = m->nsite;
    summary.meshes = m->nmesh;
    summary.equalities = m->neq;
    for (int j = 0; j < m->njnt; ++j) {
      const char* name = mj_id2name(m, mjOBJ_JOINT, j);
      if (!name) continue;
      summary.joint_anchors[name] = vector_at(d->xanchor, j);
      summary.joint_axes[name] = vector_at(d->xaxis, j);
    }
    for (int s = 0; s < m->nsite; ++s) {
      if (const char* name = mj_id2name(m, mjOBJ_SITE, s))
        summary.sites_at[name] = vector_at(d->site_xpos, s);
    }
    for (int t = 0; t < m->ntendon; ++t) {
      if (const char* name = mj_id2name(m, mjOBJ_TENDON, t))
        summary.tendon_lengths[name] = d->ten_length[t];
    }
    summaries.push_back(std::move(summary));
  }
  return summaries;
}

}  // namespace sinew
