// The thesis's end effector (formats/end.md), as rig-import thesis reads it.
#include "formats/end.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_end("fuzz.end", sinew::fuzz::text_of(data, size)); });
  return 0;
}
