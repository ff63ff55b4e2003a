#include "lib/physics/mujoco_forces.h"

namespace sinew {

WrenchToJoints::WrenchToJoints(const mjModel* m) {
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) hinges_and_slides_ = false;
  }
}

void WrenchToJoints::add(const mjModel* m, mjData* d, mjtNum* force, mjtNum* moment,
                         mjtNum* qfrc) const {
  if (!hinges_and_slides_) {
    const mjtNum origin[3] = {0, 0, 0};
    for (int b = 1; b < m->nbody; ++b)
      mj_applyFT(m, d, force + 3 * b, moment + 3 * b, origin, b, qfrc);
    return;
  }
  // MuJoCo numbers bodies parents first: children are summed into parents going backwards.
  // Plain arithmetic throughout: MuJoCo's mju_ helpers are calls into the shared library.
  for (int b = m->nbody - 1; b > 0; --b) {
    const mjtNum* F = force + 3 * b;
    const mjtNum* M = moment + 3 * b;
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const mjtNum* u = d->xaxis + 3 * j;
      mjtNum along[3] = {F[0], F[1], F[2]};  // slide: the force itself
      if (m->jnt_type[j] == mjJNT_HINGE) {   // hinge: the moment about the anchor, M − a × F
        const mjtNum* a = d->xanchor + 3 * j;
        along[0] = M[0] - (a[1] * F[2] - a[2] * F[1]);
        along[1] = M[1] - (a[2] * F[0] - a[0] * F[2]);
        along[2] = M[2] - (a[0] * F[1] - a[1] * F[0]);
      }
      qfrc[m->jnt_dofadr[j]] += u[0] * along[0] + u[1] * along[1] + u[2] * along[2];
    }
    const int parent = m->body_parentid[b];
    for (int i = 0; i < 3; ++i) {
      force[3 * parent + i] += F[i];
      moment[3 * parent + i] += M[i];
    }
  }
}

}  // namespace sinew
