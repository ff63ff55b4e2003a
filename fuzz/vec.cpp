// Vector chains, .vec and .trn (formats/vec.md), as pose-query and train-controller read them.
#include "formats/vec.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_vec("fuzz.vec", sinew::fuzz::text_of(data, size)); });
  return 0;
}
