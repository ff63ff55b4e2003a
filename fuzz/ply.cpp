// A PLY mesh, ASCII or binary (formats/meshes.md), as hull-gen reads it.
#include "formats/bone_meshes.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, "bone.ply");
  sinew::fuzz::refuses_cleanly([&] { sinew::read_bone_meshes(input.path(), std::nullopt); });
  return 0;
}
