#include <catch2/catch.hpp>

#include "lib/muscle/muscle_drive.h"

using namespace sinew;

namespace {

Rig rig_with_forces(std::vector<double> forces) {
  Rig rig;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    Muscle muscle;
    muscle.name = "m" + std::to_string(i);
    muscle.max_force = forces[i];
    rig.muscles.push_back(muscle);
  }
  return rig;
}

}  // namespace

TEST_CASE("tensions are a·K·K(t)·F per muscle") {
  const Rig rig = rig_with_forces({10, 20, 30});
  MuscleDriveSettings settings;
  settings.force_scales = {{"m1", 0.5}};
  settings.force_scale_curves = {{"m2", TimeCurve({0, 2}, {1, 3})}};
  const MuscleDrive drive(rig, settings);
  Eigen::VectorXd tension;
  drive.tensions(Eigen::Vector3d(1, 0.5, 0.5), 1.0, tension);
  CHECK(tension[0] == Approx(10));
  CHECK(tension[1] == Approx(5));   // 0.5 · 0.5 · 20
  CHECK(tension[2] == Approx(30));  // 0.5 · 2 · 30
  CHECK(drive.force_magnitudes()[1] == Approx(10));
}

TEST_CASE("one F for every muscle replaces the rig's") {
  const Rig rig = rig_with_forces({10, 0});
  MuscleDriveSettings settings;
  settings.force = 2;
  const MuscleDrive drive(rig, settings);
  CHECK(drive.force_magnitudes() == Eigen::Vector2d(2, 2));
}

TEST_CASE("disabled muscles get no activation") {
  const Rig rig = rig_with_forces({10, 10});
  MuscleDriveSettings settings;
  settings.disabled = {"m0"};
  MuscleDrive drive(rig, settings);
  Eigen::VectorXd a = Eigen::Vector2d(1, 0.7);
  drive.shape(a);
  CHECK(a == Eigen::Vector2d(0, 0.7));
}

TEST_CASE("noise on activations is seeded, clamped to 0..1 and restartable") {
  const Rig rig = rig_with_forces({10, 10, 10});
  MuscleDriveSettings settings;
  settings.noise = 0.5;
  settings.seed = 3;
  MuscleDrive drive(rig, settings), same(rig, settings);
  std::vector<Eigen::VectorXd> first;
  bool changed = false;
  for (int frame = 0; frame < 50; ++frame) {
    Eigen::VectorXd a = Eigen::Vector3d(0, 0.5, 1), b = a;
    drive.shape(a);
    same.shape(b);
    CHECK(a == b);
    CHECK(a.minCoeff() >= 0);
    CHECK(a.maxCoeff() <= 1);
    changed = changed || a[1] != 0.5;
    first.push_back(a);
  }
  CHECK(changed);
  drive.restart_noise();
  Eigen::VectorXd a = Eigen::Vector3d(0, 0.5, 1);
  drive.shape(a);
  CHECK(a == first[0]);
}

TEST_CASE("a muscle drive rejects unknown names, negative scales and missing forces") {
  const Rig rig = rig_with_forces({10, 0});
  MuscleDriveSettings settings;
  settings.disabled = {"m1"};
  CHECK_NOTHROW(MuscleDrive(rig, settings));
  settings.disabled = {};
  CHECK_THROWS_WITH(MuscleDrive(rig, settings),
                    Catch::Contains("muscle m1 has no force magnitude"));
  settings.force = 1;
  settings.force_scales = {{"m9", 1}};
  CHECK_THROWS_WITH(MuscleDrive(rig, settings), Catch::Contains("unknown muscle 'm9'"));
  settings.force_scales = {{"m0", -1}};
  CHECK_THROWS_AS(MuscleDrive(rig, settings), Error);
  settings.force_scales = {};
  settings.noise = -0.1;
  CHECK_THROWS_AS(MuscleDrive(rig, settings), Error);
}
