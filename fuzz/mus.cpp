// The thesis's muscle locators (formats/mus.md), as rig-import thesis reads them.
#include "formats/mus.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_mus("fuzz.mus", sinew::fuzz::text_of(data, size)); });
  return 0;
}
