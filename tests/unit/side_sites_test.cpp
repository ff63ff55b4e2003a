#include <catch2/catch.hpp>

#include <cmath>

#include "lib/muscle/muscle_forces.h"
#include "lib/physics/physics_world.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;

namespace {

// The MCP flexion angles (whole degrees, 0-90°) at which an extensor of the sample, pulling
// with 10 N in the wrapped model along `paths`, flexes the MCP instead of extending it.
std::vector<int> wrong_way_angles(const Rig& rig, const MusclePaths& paths) {
  const auto world = make_physics_world(rig, PhysicsOptions{});
  std::vector<int> wrong;
  for (int degrees = 0; degrees <= 90; ++degrees) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(4);  // abduction, MCP, PIP, DIP flexion
    q[1] = degrees * M_PI / 180;
    world->set_joint_positions(q);
    std::vector<Eigen::Isometry3d> X_WB;
    world->body_poses(X_WB);
    for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
      if (rig.muscles[m].name.find("EXT") == std::string::npos) continue;
      Eigen::VectorXd tension =
          Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rig.muscles.size()));
      tension[static_cast<Eigen::Index>(m)] = 10;
      std::vector<PointForce> forces;
      muscle_forces(paths, MuscleModel::Wrapped, X_WB, tension, forces);
      if (world->generalized_forces(forces)[1] > 0) wrong.push_back(degrees);
    }
  }
  return wrong;
}

}  // namespace

TEST_CASE("side sites placed so that MuJoCo's rule keeps the sample's extensors the short way") {
  const Rig rig = test::forefinger_rig();
  // Towards the rest line's nearest point, two extensors wrap the MCP's cylinder the long way
  // round between about 5° and 18° of flexion, and flex it.
  const std::vector<int> at_rest_line = wrong_way_angles(rig, muscle_paths(rig));
  REQUIRE_FALSE(at_rest_line.empty());
  CHECK(at_rest_line.front() >= 3);
  CHECK(at_rest_line.back() <= 20);
  // Placed, every extensor extends the MCP at every angle.
  CHECK(wrong_way_angles(rig, model_muscle_paths(rig, MuscleModel::Wrapped)).empty());
  // The other models keep the side sites where muscle_paths puts them.
  const MusclePaths via_point = model_muscle_paths(rig, MuscleModel::ViaPoint);
  const MusclePaths plain = muscle_paths(rig);
  for (std::size_t s = 0; s < plain.strands.size(); ++s)
    for (std::size_t c = 0; c < plain.strands[s].crossings.size(); ++c)
      if (plain.strands[s].crossings[c].wrap)
        CHECK(via_point.strands[s].crossings[c].wrap->toward_side ==
              plain.strands[s].crossings[c].wrap->toward_side);
}
