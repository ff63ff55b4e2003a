// OpenSim tables, .mot and .sto (formats/mot.md): joint angles for mocap-to-vectors, muscle values
// for simulate.
#include "formats/mot.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sinew::fuzz::refuses_cleanly(
      [&] { sinew::parse_mot("fuzz.mot", sinew::fuzz::text_of(data, size)); });
  return 0;
}
