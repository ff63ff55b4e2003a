// A saved population (formats/gao.md), as train-controller reads it (--resume, --population-file).
#include "formats/gao.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_gao("fuzz.gao", sinew::fuzz::text_of(data, size)); });
  return 0;
}
