// A rig (formats/rig.md), as simulate and train-controller read it.
#include "formats/rig_file.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_rig("fuzz.rig", sinew::fuzz::text_of(data, size)); });
  return 0;
}
