#pragma once
// The generalised forces of wrenches on bodies, as mj_applyFT computes them, without its
// cost, for the chains sinew's rigs are made of. Part of the MuJoCo backend.
//
// Each body's wrench is its total force F and its total moment M about the world origin.
// One pass from the leaves to the root sums them over subtrees; a hinge joint with world
// axis u through the anchor a then takes u·(M_sub − a × F_sub), a slide joint u·F_sub.
// mj_applyFT gets the same numbers from a 3×nv Jacobian per body, built on MuJoCo's stack:
// a fifth of a step of the forefinger for three bodies. A model with a ball or free joint
// goes through mj_applyFT still.

#include <vector>

#include <mujoco/mujoco.h>

namespace sinew {

class WrenchToJoints {
 public:
  explicit WrenchToJoints(const mjModel* m);

  // qfrc (nv) += the generalised forces of the wrenches `force` and `moment` (nbody × 3
  // each, N and N·m about the world origin, in W), with the joint axes and anchors of the
  // kinematics in `d`. `force` and `moment` are used as scratch and come back summed over
  // subtrees.
  void add(const mjModel* m, mjData* d, mjtNum* force, mjtNum* moment, mjtNum* qfrc) const;

 private:
  bool hinges_and_slides_ = true;
};

}  // namespace sinew
