// A controller network (formats/net.md), as simulate reads it (--network).
#include "formats/net.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_net("fuzz.net", sinew::fuzz::text_of(data, size)); });
  return 0;
}
