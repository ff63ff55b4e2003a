#pragma once
// Seeded random numbers that are the same on every machine and library: the 64-bit Mersenne
// Twister (its output is fixed by the C++ standard) turned into uniform and normal variates
// by formulas written here, not by std::*_distribution, whose algorithms each standard
// library chooses for itself.

#include <cstdint>
#include <random>

namespace sinew {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform on [0, 1): the top 53 bits of one engine output.
  double uniform();
  // Standard normal N(0, 1), by the Box–Muller transform (both values of a pair are used).
  double normal();

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace sinew
