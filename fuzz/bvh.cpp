// BVH motion capture (formats/bvh.md), as mocap-to-vectors reads it.
#include "formats/bvh.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_bvh("fuzz.bvh", sinew::fuzz::text_of(data, size)); });
  return 0;
}
