// A joint-name map (formats/joint-map.md), as mocap-to-vectors reads it (--map).
#include "formats/joint_map.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_joint_map("fuzz.map", sinew::fuzz::text_of(data, size)); });
  return 0;
}
