// hull-gen's hulls (formats/hulls.md), as rig-import thesis reads them.
#include "formats/hulls_file.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_hulls("fuzz.hulls", sinew::fuzz::text_of(data, size)); });
  return 0;
}
