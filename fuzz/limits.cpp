// A limits file (formats/limits.md), as rig-import reads it (--limits).
#include "formats/limits_file.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_limits("fuzz.limits", sinew::fuzz::text_of(data, size)); });
  return 0;
}
