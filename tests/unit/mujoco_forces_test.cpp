// A test of the MuJoCo backend's own arithmetic, so it sees MuJoCo's types.
#include <catch2/catch.hpp>

#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_forces.h"
#include "lib/physics/mujoco_model.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;

namespace {

// The generalised forces of a wrench on every body at once, by mj_applyFT and by
// WrenchToJoints, for the box finger bent at every joint (so that no axis or lever is
// special).
void compare(const Rig& rig) {
  const MujocoModel model = load_mujoco_model(rig_to_mjcf(rig));
  const mjModel* m = model.get();
  MujocoData data(mj_makeData(m));
  mjData* d = data.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = 0.3 + 0.1 * i;
  mj_forward(m, d);
  const WrenchToJoints fast(m);
  const mjtNum force[3] = {0.3, -1.2, 0.7}, torque[3] = {-0.05, 0.02, 0.11},
               point[3] = {-0.03, 0.01, 0.004};
  // The torque about `point` is a moment about the origin of torque + point × force.
  const mjtNum moment_about_origin[3] = {torque[0] + point[1] * force[2] - point[2] * force[1],
                                         torque[1] + point[2] * force[0] - point[0] * force[2],
                                         torque[2] + point[0] * force[1] - point[1] * force[0]};
  std::vector<mjtNum> expected(m->nv, 0.0), actual(m->nv, 0.0);
  std::vector<mjtNum> forces(3 * m->nbody, 0.0), moments(3 * m->nbody, 0.0);
  for (int body = 1; body < m->nbody; ++body) {
    // Body b gets the wrench scaled by b, so that every body's share shows in the sum.
    for (int i = 0; i < 3; ++i) {
      forces[3 * body + i] = body * force[i];
      moments[3 * body + i] = body * moment_about_origin[i];
    }
    const mjtNum scaled_force[3] = {body * force[0], body * force[1], body * force[2]};
    const mjtNum scaled_torque[3] = {body * torque[0], body * torque[1], body * torque[2]};
    mj_applyFT(m, d, scaled_force, scaled_torque, point, body, expected.data());
  }
  fast.add(m, d, forces.data(), moments.data(), actual.data());
  for (int i = 0; i < m->nv; ++i) CHECK(actual[i] == Approx(expected[i]).margin(1e-15));
}

}  // namespace

TEST_CASE("a wrench's generalised force through hinge axes is mj_applyFT's") {
  compare(test::box_finger());
}

TEST_CASE("a body under a free joint still gets mj_applyFT's generalised force") {
  Rig rig = test::box_finger();
  rig.bodies[0].kinematic = false;  // a free root
  compare(rig);
}

TEST_CASE("slide joints take the force along their axis") {
  Rig rig = test::box_finger();
  JointAxis slide;
  slide.name = "x";
  slide.kind = JointAxis::Kind::Translation;
  slide.axis_J = Eigen::Vector3d(1, 0.5, 0).normalized();
  slide.lower = -0.01;
  slide.upper = 0.01;
  rig.joints[1].axes.insert(rig.joints[1].axes.begin(), slide);
  compare(rig);
}
