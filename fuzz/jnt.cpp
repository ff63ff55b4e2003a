// The thesis's joints (formats/jnt.md), as rig-import thesis reads them.
#include "formats/jnt.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_jnt("fuzz.jnt", sinew::fuzz::text_of(data, size)); });
  return 0;
}
