#include <catch2/catch.hpp>

#include "formats/length_unit.h"

using namespace sinew;

TEST_CASE("length units: metres per m, cm, mm; nothing else") {
  CHECK(metres_per_unit("m") == 1.0);
  CHECK(metres_per_unit("cm") == 0.01);
  CHECK(metres_per_unit("mm") == 0.001);
  CHECK_FALSE(metres_per_unit("in"));
  CHECK_FALSE(metres_per_unit("M"));
  CHECK_FALSE(metres_per_unit(""));
}
