#include "lib/evolution/random_streams.h"

namespace sinew {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

Random random_stream(std::uint64_t seed, std::uint64_t generation, std::uint64_t slot,
                     StreamPurpose purpose) {
  std::uint64_t h = mix64(seed);
  h = mix64(h ^ generation);
  h = mix64(h ^ slot);
  h = mix64(h ^ static_cast<std::uint64_t>(purpose));
  return Random(h);
}

}  // namespace sinew
