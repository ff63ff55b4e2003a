#include "lib/motion/smoothing_spline.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "lib/core/error.h"

using namespace sinew;

TEST_CASE("a smoothing spline keeps a straight line, and its rate", "[smoothing_spline]") {
  std::vector<double> line;
  for (int i = 0; i < 20; ++i) line.push_back(0.5 + 0.25 * i);
  const SmoothingSpline spline(line, 0.1, 2);
  for (double t : {0.0, 0.37, 1.0, 1.9}) {
    CHECK(spline.value(t) == Approx(0.5 + 2.5 * t).margin(1e-12));
    CHECK(spline.rate(t) == Approx(2.5).margin(1e-10));
    CHECK(spline.acceleration(t) == Approx(0).margin(1e-9));
  }
}

TEST_CASE("a smoothing spline follows slow motion with its derivatives and damps fast noise",
          "[smoothing_spline]") {
  // 1 Hz motion sampled at 50 Hz, with ±1 mrad of 25 Hz noise on top; cutoff 8 Hz.
  const double step = 0.02, w = 2 * std::acos(-1.0);
  std::vector<double> samples;
  for (int i = 0; i < 100; ++i) samples.push_back(std::sin(w * i * step) + 1e-3 * (i % 2 ? 1 : -1));
  const SmoothingSpline spline(samples, step, 8);
  for (double t : {0.5, 0.77, 1.2}) {  // away from the natural ends
    CHECK(spline.value(t) == Approx(std::sin(w * t)).margin(2e-3));
    CHECK(spline.rate(t) == Approx(w * std::cos(w * t)).margin(0.05));
    CHECK(spline.acceleration(t) == Approx(-w * w * std::sin(w * t)).margin(1.5));
  }
  // Raw second differences of the samples see the noise as ±10 rad/s².
  CHECK(std::abs((samples[51] - 2 * samples[50] + samples[49]) / (step * step)) > 9);
}

TEST_CASE("a smoothing spline needs two values, a step and a cutoff", "[smoothing_spline]") {
  CHECK_THROWS_AS(SmoothingSpline({1.0}, 0.1, 5), Error);
  CHECK_THROWS_AS(SmoothingSpline({1.0, 2.0}, 0, 5), Error);
  CHECK_THROWS_AS(SmoothingSpline({1.0, 2.0}, 0.1, 0), Error);
}
