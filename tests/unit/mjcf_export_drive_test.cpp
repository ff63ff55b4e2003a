// The MJCF export as a model of its own: driven in plain MuJoCo by an activation table
// through its actuators, it moves as simulate moves the rig on the same table.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "formats/muscle_table.h"
#include "lib/muscle/activation_source.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/mujoco_model.h"
#include "lib/rig/mjcf_rig.h"
#include "lib/simulation/simulate.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;

namespace {

const double kDegrees = 180 / std::acos(-1.0);

// The joint coordinates (joint_coordinates order) frame by frame of `xml` stepped in MuJoCo
// alone, every actuator's ctrl set each frame to its muscle's activation in `replay`.
std::vector<Eigen::VectorXd> drive_in_mujoco(const std::string& xml, const Rig& rig,
                                             const Replay& replay, int substeps) {
  MujocoModel model = load_mujoco_model(xml);
  MujocoData data(mj_makeData(model.get()));
  std::vector<int> qpos, actuator_muscle(static_cast<std::size_t>(model->nu), -1);
  for (const JointCoordinate& c : joint_coordinates(rig)) {
    const Joint& joint = rig.joints[c.joint];
    const std::string name = mjcf_joint_name(joint.name, joint.axes[c.axis].name);
    qpos.push_back(model->jnt_qposadr[mj_name2id(model.get(), mjOBJ_JOINT, name.c_str())]);
  }
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    if (rig.muscles[m].model) {  // the model's own muscle: one actuator, named as the muscle
      const int id = mj_name2id(model.get(), mjOBJ_ACTUATOR, rig.muscles[m].name.c_str());
      REQUIRE(id >= 0);
      actuator_muscle[static_cast<std::size_t>(id)] = static_cast<int>(m);
      continue;
    }
    for (std::size_t s = 0; s < rig.muscles[m].strands.size(); ++s) {
      const std::string name = mjcf_tendon_name(rig.muscles[m], s);
      const int id = mj_name2id(model.get(), mjOBJ_ACTUATOR, name.c_str());
      REQUIRE(id >= 0);
      actuator_muscle[static_cast<std::size_t>(id)] = static_cast<int>(m);
    }
  }
  std::vector<Eigen::VectorXd> positions;
  for (std::size_t f = 0; f < replay.activations.size(); ++f) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(qpos.size()));
    for (std::size_t i = 0; i < qpos.size(); ++i)
      q[static_cast<Eigen::Index>(i)] = data->qpos[qpos[i]];
    positions.push_back(q);
    for (int u = 0; u < model->nu; ++u) data->ctrl[u] = replay.activations[f][actuator_muscle[u]];
    for (int step = 0; step < substeps; ++step) mj_step(model.get(), data.get());
  }
  return positions;
}

// The largest difference of any joint coordinate over the frames, degrees.
double worst_difference(const std::vector<Eigen::VectorXd>& a,
                        const std::vector<Eigen::VectorXd>& b) {
  double worst = 0;
  for (std::size_t f = 0; f < a.size(); ++f)
    worst = std::max(worst, (a[f] - b[f]).cwiseAbs().maxCoeff());
  return worst * kDegrees;
}

// simulate's replay of `table` with `model`, and the exported rig driven by the same table:
// their worst difference, and how far the exported rig moved (degrees).
std::pair<double, double> replay_and_drive(const Rig& rig, MuscleModel model,
                                           const std::vector<std::pair<int, TimeCurve>>& table,
                                           double seconds) {
  TableActivations source(static_cast<int>(rig.muscles.size()), table);
  SimulateSettings settings;
  settings.drive.model = model;
  settings.frames = frames_for(seconds, settings.physics.rate());
  const Replay replay = simulate(rig, source, settings);
  MjcfOptions export_options;
  export_options.joint_wraps = model != MuscleModel::Straight;
  export_options.model_muscles = model == MuscleModel::Native;
  const std::string xml = rig_to_mjcf(rig, export_options);
  const std::vector<Eigen::VectorXd> driven =
      drive_in_mujoco(xml, rig, replay, settings.physics.substeps);
  double range = 0;  // how far the exported model moved in MuJoCo, degrees
  for (const Eigen::VectorXd& q : driven)
    range = std::max(range, (q - driven.front()).cwiseAbs().maxCoeff() * kDegrees);
  return {worst_difference(replay.joint_positions, driven), range};
}

}  // namespace

TEST_CASE("the exported MJCF driven by activations in MuJoCo alone moves as simulate does") {
  const Rig rig = test::forefinger_rig();
  const auto flex_extend =
      read_muscle_curves(test::sample_path("flex-extend.sto"), rig, MuscleTableKind::Activation);
  // Graded activations: the flexors at 0.3 against the extensors at 0.1, then the reverse.
  std::vector<std::pair<int, TimeCurve>> graded;
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    const bool flexor = rig.muscles[m].name.find("FLEX") != std::string::npos;
    const bool extensor = rig.muscles[m].name.find("EXT") != std::string::npos;
    if (flexor || extensor)
      graded.push_back(
          {static_cast<int>(m),
           TimeCurve({0, 0.2, 1, 1.2, 2}, flexor ? std::vector<double>{0, 0.3, 0.3, 0.1, 0.1}
                                                 : std::vector<double>{0, 0.1, 0.1, 0.3, 0.3})});
  }
  for (const auto& [name, table, seconds] : {std::make_tuple("flex-extend.sto", flex_extend, 3.4),
                                             std::make_tuple("graded", graded, 2.0)}) {
    INFO(name);
    // Straight tendons: MuJoCo's spatial tendons are sinew's segments, force for force.
    const auto [straight, straight_range] =
        replay_and_drive(rig, MuscleModel::Straight, table, seconds);
    CHECK(straight_range > 20);
    CHECK(straight < 0.5);
    // Wrapped tendons: MuJoCo's wrapping cylinders are the wrapped model's, by the same rule.
    const auto [wrapped, wrapped_range] =
        replay_and_drive(rig, MuscleModel::Wrapped, table, seconds);
    CHECK(wrapped_range > 20);
    CHECK(wrapped < 0.01);
    // The via-point model: its joint wraps become the same cylinders, but its pulley at a bend's
    // corner (formats/rig.md "MJCF export") has no MJCF counterpart. They agree until a flexor's
    // line swings past the MCP axis (about 66°): measured 45° apart at worst on flex-extend.sto,
    // 5.3° on the graded table, so here only that the via-point model moves as far.
    const auto [via_point, via_point_range] =
        replay_and_drive(rig, MuscleModel::ViaPoint, table, seconds);
    CHECK(via_point_range > 20);
    CHECK(via_point < 50);
  }
}

TEST_CASE("the MJCF export of a rig with the model's own muscles moves in MuJoCo as native does") {
  // tests/data/mjcf/finger.xml: two <muscle>s (FLEX1 over a wrapping cylinder with a side site,
  // EXT1 over sites only), a general actuator and a motor, which the native model leaves out.
  const std::string path = std::string(SINEW_SOURCE_DIR) + "/tests/data/mjcf/finger.xml";
  const MjcfModel model = load_mjcf_model(path);
  Rig rig = rig_from_mjcf(model, MjcfRigOptions{});
  rig.muscles.erase(std::remove_if(rig.muscles.begin(), rig.muscles.end(),
                                   [](const Muscle& m) { return !m.model; }),
                    rig.muscles.end());
  REQUIRE(rig.muscles.size() == 2);
  const auto ranges = mjcf_length_ranges(path, {rig.muscles[0].name, rig.muscles[1].name});
  for (std::size_t m = 0; m < 2; ++m) rig.muscles[m].model->length_range = ranges[m];
  // The flexor's excitation up, then the extensor's: the activations lag, the force follows the
  // muscles' lengths and speeds.
  std::vector<std::pair<int, TimeCurve>> table;
  for (int m = 0; m < 2; ++m) {
    const bool flexor = rig.muscles[static_cast<std::size_t>(m)].name == "FLEX1";
    table.push_back({m, TimeCurve({0, 0.1, 0.6, 0.7, 1.2},
                                  flexor ? std::vector<double>{0, 0.4, 0.4, 0.05, 0.05}
                                         : std::vector<double>{0, 0.05, 0.05, 0.5, 0.5})});
  }
  const auto [native, range] = replay_and_drive(rig, MuscleModel::Native, table, 1.2);
  CHECK(range > 10);     // it moves
  CHECK(native < 1e-9);  // and MuJoCo alone, on the export, moves it the same to rounding
}
