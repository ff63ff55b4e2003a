// The physical checks of the simulation on the thesis's forefinger sample (issue: flexors
// flex, extensors extend, abductor and adductor go to opposite sides, rest stays at rest,
// doubling F is faster, disabled flexors cannot flex, limits hold, energy does not grow, full
// flexion reaches the clip's poses), for both muscle models. The thesis model's forces are about
// twenty times the via-point model's at the same F (a normal force at every locator, far from the
// joints), so it runs at F = 0.5 N where the via-point model runs at the rig's 10 N; and as its
// forces do not fade as a joint nears its limit, it strikes the limits faster and runs at a 2 ms
// step (16 per frame) where the via-point model keeps its limits at the default 4 ms.

#include <cmath>

#include <catch2/catch.hpp>

#include "lib/simulation/replay.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;

namespace {

constexpr double kDegree = M_PI / 180;

const Rig& forefinger() {
  static const Rig rig = test::forefinger_rig();
  return rig;
}

const std::vector<std::string> kFlexors = {"muscleGrp_distalFLEX", "muscleGrp_interFLEX",
                                           "muscleGrp_proxiFLEX"};
const std::vector<std::string> kExtensors = {"muscleGrp_distalEXT", "muscleGrp_interEXT",
                                             "muscleGrp_proxiEXT"};

// Joint coordinates of the sample: MCP abduction, MCP flexion, PIP flexion, DIP flexion.
enum { kAbduction, kMcp, kPip, kDip };

struct Run {
  MuscleModel model = MuscleModel::ViaPoint;
  double force_scale = 1;  // on the model's F
  bool gravity = true;
  std::vector<std::string> disabled;
};

Run with_model(MuscleModel model) {
  Run run;
  run.model = model;
  return run;
}

double model_force(const Run& run) {
  return (run.model == MuscleModel::Thesis ? 0.5 : 10) * run.force_scale;
}

// `seconds` of the muscles `active` at activation 1, from `start` (the rest pose when empty).
Replay simulate(const Run& run, const std::vector<std::string>& active, double seconds,
                WorldState* start = nullptr, WorldState* end = nullptr) {
  PhysicsOptions physics;
  physics.gravity = run.gravity;
  if (run.model == MuscleModel::Thesis) physics.substeps = 16;
  const auto world = make_physics_world(forefinger(), physics);
  if (start) world->restore_state(*start);
  std::vector<std::pair<std::string, double>> named;
  for (const std::string& muscle : active) named.push_back({muscle, 1.0});
  ConstantActivations source(forefinger(), named);
  MuscleDriveSettings settings;
  settings.force = model_force(run);
  settings.disabled = run.disabled;
  MuscleDrive drive(forefinger(), settings);
  ReplayOptions options;
  options.model = run.model;
  options.frames = static_cast<int>(std::lround(seconds * physics.rate())) + 1;
  Replay replay = sinew::replay(*world, source, drive, options);
  if (end) *end = world->save_state();
  return replay;
}

double mean_flexion(const Eigen::VectorXd& q) { return (q[kMcp] + q[kPip] + q[kDip]) / 3; }

// The first time (s) the mean of the MCP, PIP and DIP flexions reaches `angle`, between
// frames by linear interpolation, or infinity.
double time_to_flexion(const Replay& replay, double angle) {
  for (std::size_t f = 1; f < replay.times.size(); ++f) {
    const double before = mean_flexion(replay.joint_positions[f - 1]),
                 after = mean_flexion(replay.joint_positions[f]);
    if (after >= angle) {
      return replay.times[f - 1] +
             (angle - before) / (after - before) * (replay.times[f] - replay.times[f - 1]);
    }
  }
  return INFINITY;
}

const std::vector<MuscleModel> kModels = {MuscleModel::ViaPoint, MuscleModel::Thesis};

}  // namespace

TEST_CASE("forefinger: the sample's joint coordinates are MCP abduction and flexion, PIP, DIP") {
  const std::vector<JointCoordinate> c = joint_coordinates(forefinger());
  REQUIRE(c.size() == 4);
  CHECK(coordinate_name(forefinger(), c[kAbduction]) == "MCPJnt.abduction");
  CHECK(coordinate_name(forefinger(), c[kMcp]) == "MCPJnt.flexion");
  CHECK(coordinate_name(forefinger(), c[kPip]) == "PIPJnt.flexion");
  CHECK(coordinate_name(forefinger(), c[kDip]) == "DIPJnt.flexion");
}

TEST_CASE("forefinger: the flexors flex MCP, PIP and DIP; then the extensors extend them") {
  for (MuscleModel model : kModels) {
    INFO(muscle_model_name(model));
    const Run run = with_model(model);
    WorldState flexed;
    const Replay flexing = simulate(run, kFlexors, 1.0, nullptr, &flexed);
    const Eigen::VectorXd& q_flexed = flexing.joint_positions.back();
    for (int joint : {kMcp, kPip, kDip}) CHECK(q_flexed[joint] > 10 * kDegree);
    const Replay extending = simulate(run, kExtensors, 1.0, &flexed);
    const Eigen::VectorXd& q_extended = extending.joint_positions.back();
    for (int joint : {kMcp, kPip, kDip}) CHECK(q_extended[joint] < q_flexed[joint] - 10 * kDegree);
    CHECK(worst_limit_violation(forefinger(), flexing) < 2 * kDegree);
    CHECK(worst_limit_violation(forefinger(), extending) < 2 * kDegree);
  }
}

TEST_CASE("forefinger: full flexion reaches the clip's poses only with tendons held on the bone") {
  // The sample clip flexes the MCP to 80° and the PIP to 100°. Straight tendon segments
  // lose their moment arm past about 60° and level off near 66°; held at each joint
  // (joint_wrap.h) the flexors bend every joint to its limit, which holds within 2°, and the
  // finger comes to rest there.
  const Replay held = simulate(with_model(MuscleModel::ViaPoint), kFlexors, 3.0);
  const Eigen::VectorXd& q = held.joint_positions.back();
  CHECK(q[kMcp] > 85 * kDegree);
  CHECK(q[kPip] > 100 * kDegree);
  CHECK(q[kDip] > 80 * kDegree);
  CHECK(worst_limit_violation(forefinger(), held) < 2 * kDegree);
  const std::size_t n = held.joint_positions.size();
  CHECK((held.joint_positions[n - 1] - held.joint_positions[n - 2]).norm() < 0.01 * kDegree);
  const Eigen::VectorXd q_straight =
      simulate(with_model(MuscleModel::Straight), kFlexors, 3.0).joint_positions.back();
  CHECK(q_straight[kMcp] < 70 * kDegree);
  CHECK(q_straight[kPip] < 70 * kDegree);
}

TEST_CASE("forefinger: held tendons grade the pose with the activation") {
  // A quarter of the flexors' force (as at a quarter of their activation) bends the PIP and
  // the DIP partway: the limits do not take over as soon as a tendon pulls.
  Run run = with_model(MuscleModel::ViaPoint);
  run.force_scale = 0.25;
  const Eigen::VectorXd q_quarter = simulate(run, kFlexors, 2.0).joint_positions.back();
  run.force_scale = 1;
  const Eigen::VectorXd q_full = simulate(run, kFlexors, 2.0).joint_positions.back();
  CHECK(q_quarter[kPip] > 20 * kDegree);
  CHECK(q_quarter[kPip] < q_full[kPip] - 20 * kDegree);
  CHECK(q_quarter[kDip] < q_full[kDip] - 20 * kDegree);
}

TEST_CASE("forefinger: the abductor and the adductor move the finger to opposite sides") {
  for (MuscleModel model : kModels) {
    INFO(muscle_model_name(model));
    const Replay abducting = simulate(with_model(model), {"muscleGrp_ABD"}, 1.0);
    const Replay adducting = simulate(with_model(model), {"muscleGrp_ADD"}, 1.0);
    CHECK(abducting.joint_positions.back()[kAbduction] > 5 * kDegree);
    CHECK(adducting.joint_positions.back()[kAbduction] < -5 * kDegree);
    CHECK(worst_limit_violation(forefinger(), abducting) < 2 * kDegree);
    CHECK(worst_limit_violation(forefinger(), adducting) < 2 * kDegree);
  }
}

TEST_CASE(
    "forefinger: without activation (and gravity) the finger stays at its springs' rest pose") {
  Run run;
  run.gravity = false;
  const Replay idle = simulate(run, {}, 1.0);
  for (const Eigen::VectorXd& q : idle.joint_positions) CHECK(q.cwiseAbs().maxCoeff() < 1e-9);
  // Under gravity it sags to rest at the pose where the springs carry the weight.
  const Replay sagging = simulate(Run{}, {}, 6.0);
  const std::size_t n = sagging.joint_positions.size();
  CHECK(sagging.joint_positions[n - 1][kMcp] > 2 * kDegree);
  CHECK((sagging.joint_positions[n - 1] - sagging.joint_positions[n - 2]).norm() < 0.01 * kDegree);
}

TEST_CASE("forefinger: doubling F reaches the same pose sooner") {
  for (MuscleModel model : kModels) {
    INFO(muscle_model_name(model));
    Run single = with_model(model), doubled = with_model(model);
    doubled.force_scale = 2;
    const Replay with_f = simulate(single, kFlexors, 1.0);
    const Replay with_2f = simulate(doubled, kFlexors, 1.0);
    // Half the mean flexion F reaches in the end.
    const double halfway = mean_flexion(with_f.joint_positions.back()) / 2;
    const double t1 = time_to_flexion(with_f, halfway), t2 = time_to_flexion(with_2f, halfway);
    INFO("halfway at " << t1 << " s with F, at " << t2 << " s with 2F");
    CHECK(t1 < 1);
    CHECK(t2 < 0.75 * t1);
    CHECK(worst_limit_violation(forefinger(), with_2f) < 2 * kDegree);
  }
}

TEST_CASE("forefinger: disabled flexors cannot flex the finger") {
  for (MuscleModel model : kModels) {
    INFO(muscle_model_name(model));
    Run disabled = with_model(model);
    disabled.disabled = kFlexors;
    const Replay tried = simulate(disabled, kFlexors, 1.0);
    const Replay idle = simulate(with_model(model), {}, 1.0);
    CHECK(tried.joint_positions.back() == idle.joint_positions.back());
    CHECK(tried.activations.back().isZero());
  }
}

TEST_CASE("forefinger: with no input, the mechanical energy does not grow") {
  const auto world = make_physics_world(forefinger(), PhysicsOptions{});
  const double start = world->mechanical_energy();
  double previous = start, worst_rise = 0;
  for (int i = 0; i < 8 * 60; ++i) {
    world->step();
    const double energy = world->mechanical_energy();
    worst_rise = std::max(worst_rise, energy - previous);
    previous = energy;
  }
  CHECK(previous < start);
  CHECK(worst_rise <= 1e-12);
}

TEST_CASE(
    "forefinger: with the DIP coupled to the PIP (eq. 4.7) the DIP flexes two thirds as far") {
  RigBuildOptions coupled;
  coupled.couple_dip_pip = true;
  const Rig rig = test::forefinger_rig(coupled);
  const auto world = make_physics_world(rig, PhysicsOptions{});
  std::vector<std::pair<std::string, double>> flexors;
  for (const std::string& muscle : kFlexors) flexors.push_back({muscle, 1.0});
  ConstantActivations source(rig, flexors);
  MuscleDrive drive(rig, {});
  ReplayOptions options;
  options.frames = 31;
  const Eigen::VectorXd q = replay(*world, source, drive, options).joint_positions.back();
  CHECK(q[kPip] > 30 * kDegree);
  CHECK(q[kDip] == Approx(2.0 / 3.0 * q[kPip]).epsilon(0.02));
}
