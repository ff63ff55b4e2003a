#include <catch2/catch.hpp>

#include "lib/core/error.h"
#include "lib/muscle/time_curve.h"

using namespace sinew;

TEST_CASE("a time curve interpolates linearly and holds its ends") {
  const TimeCurve curve({0, 1, 3}, {0, 1, 0});
  CHECK(curve.at(-1) == 0);
  CHECK(curve.at(0.25) == Approx(0.25));
  CHECK(curve.at(1) == 1);
  CHECK(curve.at(2) == Approx(0.5));
  CHECK(curve.at(10) == 0);
  CHECK(TimeCurve({2}, {0.7}).at(0) == 0.7);
}

TEST_CASE("a time curve needs increasing times and one value each") {
  CHECK_THROWS_AS(TimeCurve({}, {}), sinew::Error);
  CHECK_THROWS_AS(TimeCurve({0, 1}, {1}), sinew::Error);
  CHECK_THROWS_AS(TimeCurve({0, 0}, {1, 2}), sinew::Error);
}
