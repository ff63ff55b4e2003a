#include <cmath>

#include <catch2/catch.hpp>

#include "lib/core/random.h"

using namespace sinew;

TEST_CASE("seeded random numbers repeat and differ by seed") {
  Random a(7), b(7), c(8);
  for (int i = 0; i < 10; ++i) {
    const double x = a.normal();
    CHECK(x == b.normal());
    CHECK(x != c.normal());
  }
}

TEST_CASE("uniform values lie in 0..1 (1 excluded) and normal values have mean 0 and deviation 1") {
  Random random(42);
  double sum = 0, sum_squares = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform();
    REQUIRE(u >= 0);
    REQUIRE(u < 1);
    const double x = random.normal();
    sum += x;
    sum_squares += x * x;
  }
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(std::sqrt(sum_squares / n) == Approx(1).epsilon(0.01));
}
