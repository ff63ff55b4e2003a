#include <cmath>

#include <catch2/catch.hpp>

#include "lib/simulation/replay.h"
#include "tests/unit/error_text.h"
#include "tests/unit/test_rigs.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

Replay run(const Rig& rig, const std::vector<std::pair<std::string, double>>& activations,
           int frames, MuscleDriveSettings settings = {}, PhysicsOptions physics = {},
           ReplayOptions options = {}) {
  const auto world = make_physics_world(rig, physics);
  ConstantActivations source(rig, activations);
  MuscleDrive drive(rig, settings);
  options.frames = frames;
  return replay(*world, source, drive, options);
}

// A source that gives what it is told, to test the loop's checks.
class FixedSource final : public ActivationSource {
 public:
  explicit FixedSource(Eigen::VectorXd a) : a_(std::move(a)) {}
  void activations(int, double, const std::vector<Eigen::Isometry3d>&,
                   Eigen::VectorXd& a) override {
    a = a_;
  }

 private:
  Eigen::VectorXd a_;
};

}  // namespace

TEST_CASE("a replay records every frame: times, poses, joints, tip, activations, tensions") {
  const Rig rig = test::box_finger();
  const Replay replay = run(rig, {{"flexor", 0.5}}, 10);
  REQUIRE(replay.times.size() == 10);
  CHECK(replay.frame_rate == 30);
  CHECK(replay.times[0] == 0);
  CHECK(replay.times[9] == Approx(9.0 / 30));
  REQUIRE(replay.X_WB.size() == 10);
  CHECK(replay.X_WB[0][3].isApprox(rig.bodies[3].X_WB));
  CHECK(replay.joint_positions[9][0] > 0.05);  // the flexor flexes the MCP
  REQUIRE(replay.tip_W.size() == 10);
  REQUIRE(replay.tip_W[9].size() == 1);
  CHECK(replay.tip_W[9][0].isApprox(replay.X_WB[9][3] * rig.end_effectors[0].p_BE_B));
  CHECK(replay.activations[4] == Eigen::Vector2d(0.5, 0));
  CHECK(replay.tensions[4] == Eigen::Vector2d(5, 0));  // a·F, F = 10 N
}

TEST_CASE("the same inputs replay to the same numbers") {
  const Rig rig = test::box_finger();
  MuscleDriveSettings noisy;
  noisy.noise = 0.2;
  noisy.seed = 11;
  const Replay a = run(rig, {{"flexor", 0.5}, {"extensor", 0.2}}, 30, noisy);
  const Replay b = run(rig, {{"flexor", 0.5}, {"extensor", 0.2}}, 30, noisy);
  CHECK(a.joint_positions == b.joint_positions);
  CHECK(a.activations == b.activations);
  CHECK(a.activations[3] != a.activations[4]);  // noise changes them frame by frame
}

TEST_CASE("a disabled muscle records and exerts nothing") {
  const Rig rig = test::box_finger();
  MuscleDriveSettings settings;
  settings.disabled = {"flexor"};
  const Replay replay = run(rig, {{"flexor", 1}}, 15, settings);
  const Replay idle = run(rig, {}, 15);
  CHECK(replay.activations[14] == Eigen::Vector2d::Zero());
  CHECK(replay.joint_positions[14] == idle.joint_positions[14]);
}

TEST_CASE("a moving base carries the finger") {
  const Rig rig = test::box_finger();
  ReplayOptions options;
  for (int f = 0; f < 10; ++f) {
    Eigen::Isometry3d X = rig.bodies[0].X_WB;
    X.translation() += Eigen::Vector3d(0, 0, 0.01 * f);
    options.base_poses.push_back(X);
  }
  PhysicsOptions physics;
  physics.gravity = false;
  const Replay replay = run(rig, {}, 10, {}, physics, options);
  CHECK(replay.X_WB[9][0].translation().z() == Approx(0.09));
  CHECK(replay.tip_W[9][0].z() == Approx(0.09).margin(1e-6));
  options.base_poses.pop_back();
  CHECK_THROWS_WITH(run(rig, {}, 10, {}, physics, options), Catch::Contains("9 frames"));
}

TEST_CASE("held joints follow their prescribed motion, whatever the muscles and gravity") {
  const Rig rig = test::box_finger();
  const auto coordinates = static_cast<Eigen::Index>(joint_coordinates(rig).size());
  ReplayOptions options;
  // Every coordinate bending at 2 rad/s from rest.
  options.held_joints = [coordinates](double elapsed, Eigen::VectorXd& q, Eigen::VectorXd& v) {
    q = Eigen::VectorXd::Constant(coordinates, 2 * elapsed);
    v = Eigen::VectorXd::Constant(coordinates, 2);
  };
  const Replay held = run(rig, {}, 10, {}, {}, options);
  const Replay free = run(rig, {}, 10);
  for (int f = 1; f < 10; ++f) {
    // Recorded after the frame's last step, which starts at the prescribed state and carries
    // it on at its rate: within what gravity adds over that one step of the prescribed angle.
    const double expected = 2 * f / held.frame_rate;
    for (Eigen::Index i = 0; i < coordinates; ++i) {
      INFO("frame " << f << ", coordinate " << i);
      CHECK(held.joint_positions[f][i] == Approx(expected).margin(1e-3));
    }
  }
  // Without them the same finger hangs under gravity instead.
  CHECK(std::abs(free.joint_positions[9][0] - held.joint_positions[9][0]) > 0.2);
}

TEST_CASE("a blow-up is an Error naming the frame") {
  const Rig rig = test::box_finger();
  MuscleDriveSettings settings;
  settings.force = 1e20;
  const std::string message = error_text([&] { run(rig, {{"flexor", 1}}, 10, settings); });
  CHECK(message.rfind("the simulation blew up at frame ", 0) == 0);
}

TEST_CASE("a runaway joint is a blow-up, by the bounds asked for") {
  const Rig rig = test::box_finger();
  ReplayOptions options;
  options.limits.max_speed = 0.5;  // rad/s: a full flexor is far faster
  CHECK_THAT(error_text([&] {
               run(rig, {{"flexor", 1}}, 10, {}, {}, options);
             }),
             Catch::Contains("at frame 2 (t = 0.0333") &&
                 Catch::Contains("per second, beyond the bound 0.5"));
}

TEST_CASE("a source giving activations outside 0..1 stops the replay, naming frame and muscle") {
  const Rig rig = test::box_finger();
  const auto world = make_physics_world(rig, PhysicsOptions{});
  FixedSource source(Eigen::Vector2d(0.5, 1.5));
  MuscleDrive drive(rig, {});
  ReplayOptions options;
  options.frames = 3;
  CHECK(error_text([&] { replay(*world, source, drive, options); }) ==
        "frame 1: the activation of muscle extensor is 1.5, outside [0, 1]");
}

TEST_CASE("with collisions, a curling finger stops on its own base") {
  Rig rig = test::box_finger();
  for (Joint& joint : rig.joints) joint.axes[0].upper = M_PI;  // room to curl through the base
  PhysicsOptions free, colliding;
  colliding.collisions = true;
  ReplayOptions thesis;  // its normal forces curl the finger as far as the joints let it
  thesis.model = MuscleModel::Thesis;
  MuscleDriveSettings settings;
  settings.force = 1;
  const Replay through = run(rig, {{"flexor", 1}}, 60, settings, free, thesis);
  const Replay stopped = run(rig, {{"flexor", 1}}, 60, settings, colliding, thesis);
  const double curl_through = through.joint_positions.back().sum();
  const double curl_stopped = stopped.joint_positions.back().sum();
  INFO(curl_through << " " << curl_stopped);
  CHECK(curl_through > curl_stopped + 0.3);
}

TEST_CASE("the activations a replay recorded, replayed as a table, give the same motion") {
  const Rig rig = test::box_finger();
  MuscleDriveSettings noisy;
  noisy.noise = 0.3;
  noisy.seed = 5;
  const Replay first = run(rig, {{"flexor", 0.6}, {"extensor", 0.1}}, 20, noisy);
  // Per muscle, its recorded activation at every frame time: what a .sto table holds.
  std::vector<std::pair<int, TimeCurve>> columns;
  for (int m = 0; m < 2; ++m) {
    std::vector<double> values;
    for (const Eigen::VectorXd& a : first.activations) values.push_back(a[m]);
    columns.emplace_back(m, TimeCurve(first.times, values));
  }
  TableActivations table(2, columns);
  const auto world = make_physics_world(rig, PhysicsOptions{});
  MuscleDrive plain(rig, {});
  ReplayOptions options;
  options.frames = 20;
  const Replay second = replay(*world, table, plain, options);
  CHECK(second.activations == first.activations);
  CHECK(second.joint_positions == first.joint_positions);
}

TEST_CASE("the worst limit violation is the farthest any coordinate went past its range") {
  const Rig rig = test::box_finger();  // MCP, PIP, DIP flexion: 0–90°, 0–110°, 0–90°
  Replay replay;
  replay.joint_positions = {Eigen::Vector3d(0.5, 1.0, 0.2), Eigen::Vector3d(-0.01, 1.0, 0.2),
                            Eigen::Vector3d(0.5, 110 * M_PI / 180 + 0.03, 0.2)};
  CHECK(worst_limit_violation(rig, replay) == Approx(0.03));
  replay.joint_positions.pop_back();
  CHECK(worst_limit_violation(rig, replay) == Approx(0.01));
  replay.joint_positions.pop_back();
  CHECK(worst_limit_violation(rig, replay) == 0);
}

TEST_CASE(
    "a replay records every end effector's tip; two fingers on a kinematic base move as each "
    "alone") {
  const Rig alone = test::box_finger();
  const Rig both = test::two_box_fingers();
  const Replay one = run(alone, {{"flexor", 0.5}}, 20);
  const Replay two = run(both, {{"flexor", 0.5}, {"extensor2", 0.3}}, 20);
  REQUIRE(two.tip_W.size() == 20);
  REQUIRE(two.tip_W[19].size() == 2);
  const int distal2 = both.body_index("Distal2");
  CHECK(two.tip_W[19][1].isApprox(two.X_WB[19][distal2] * both.end_effectors[1].p_BE_B));
  CHECK(two.X_WB[19][distal2].translation().y() >
        both.bodies[distal2].X_WB.translation().y());  // extended
  // No contact, a base that does not move: the first finger moves as it does alone.
  for (int b = 0; b < 4; ++b)
    CHECK((two.X_WB[19][b].matrix() - one.X_WB[19][b].matrix()).norm() < 1e-9);
  CHECK((two.tip_W[19][0] - one.tip_W[19][0]).norm() < 1e-9);
}
