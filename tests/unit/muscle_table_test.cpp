#include <catch2/catch.hpp>

#include "formats/mot.h"
#include "formats/muscle_table.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

namespace {

Rig two_muscles() {
  Rig rig;
  rig.name = "finger";
  for (const char* name : {"flexor", "extensor"}) {
    Muscle muscle;
    muscle.name = name;
    rig.muscles.push_back(muscle);
  }
  return rig;
}

std::vector<std::pair<int, TimeCurve>> curves(const std::string& text,
                                              MuscleTableKind kind = MuscleTableKind::Activation) {
  return muscle_curves(two_muscles(), parse_mot("a.sto", text).table, kind);
}

}  // namespace

TEST_CASE("activation tables name muscles with or without .activation") {
  const auto c =
      curves("inDegrees=no\nendheader\ntime\textensor.activation\tflexor\n0\t0\t1\n1\t0.5\t0\n");
  REQUIRE(c.size() == 2);
  CHECK(c[0].first == 1);
  CHECK(c[0].second.at(0.5) == Approx(0.25));
  CHECK(c[1].first == 0);
  CHECK(c[1].second.at(2) == 0);
}

TEST_CASE("force scale tables take .force_scale columns and any value not negative") {
  const auto c =
      curves("endheader\ntime flexor.force_scale\n0 1\n2 3\n", MuscleTableKind::ForceScale);
  REQUIRE(c.size() == 1);
  CHECK(c[0].second.at(1) == Approx(2));
}

TEST_CASE("muscle table errors name the file and line") {
  CHECK(error_text([] { curves("endheader\ntime thumb\n0 1\n"); }) ==
        "a.sto:2: unknown muscle 'thumb' (the rig's muscles: flexor, extensor)");
  CHECK(error_text([] { curves("endheader\ntime flexor flexor.activation\n0 1 1\n"); }) ==
        "a.sto:2: muscle flexor has two columns");
  CHECK(error_text([] { curves("endheader\ntime flexor\n0 1\n0.5 1.5\n"); }) ==
        "a.sto:4: muscle flexor: activation 1.5 is outside [0, 1]");
  CHECK(error_text([] { curves("endheader\ntime flexor\n0 -2\n", MuscleTableKind::ForceScale); }) ==
        "a.sto:3: muscle flexor: force scale -2 is negative");
  CHECK(error_text([] { curves("endheader\ntime\n0\n"); }) ==
        "a.sto:2: the table names none of the muscles of rig 'finger' (flexor, extensor)");
  CHECK(error_text([] { curves("endheader\ntime flexor\n"); }) == "a.sto:2: the table has no rows");
}

TEST_CASE("a muscle table written reads back as the same curves") {
  const Rig rig = two_muscles();
  const CoordinateTable table =
      muscle_table(rig, {0, 0.5}, {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(1, 0)},
                   MuscleTableKind::Activation);
  CHECK(table.columns == std::vector<std::string>{"flexor.activation", "extensor.activation"});
  const auto c = muscle_curves(rig, parse_mot("a.sto", format_mot(table, "activations")).table,
                               MuscleTableKind::Activation);
  CHECK(c[1].second.values() == std::vector<double>{0.2, 0});
}
