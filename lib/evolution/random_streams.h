#pragma once
// Independent random streams for evolution, one per (seed, generation, slot, purpose), so that
// what an individual gets never depends on the order in which others were made or evaluated:
// the same seed gives the same run at any thread count, and a resumed run draws exactly what
// the uninterrupted one would have.

#include <cstdint>

#include "lib/core/random.h"

namespace sinew {

// What a stream is for; each gets its own numbers.
enum class StreamPurpose : std::uint64_t {
  Initial = 1,
  Selection = 2,
  Crossover = 3,
  Mutation = 4,
  Sample = 5
};

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijective mix of 64 bits.
std::uint64_t mix64(std::uint64_t x);

// The stream for `slot` (an individual's place in its population) of `generation`.
Random random_stream(std::uint64_t seed, std::uint64_t generation, std::uint64_t slot,
                     StreamPurpose purpose);

}  // namespace sinew
