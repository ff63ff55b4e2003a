// A saved chromosome (formats/gas.md), as train-controller reads it (--from-best).
#include "formats/gas.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_gas("fuzz.gas", sinew::fuzz::text_of(data, size)); });
  return 0;
}
