// The thesis's bone meshes, .bdy (formats/bdy.md), as hull-gen reads them.
#include "formats/bone_meshes.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, "bone.bdy");
  sinew::fuzz::refuses_cleanly([&] { sinew::read_bone_meshes(input.path(), std::nullopt); });
  return 0;
}
