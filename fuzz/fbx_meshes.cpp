// FBX meshes, ASCII and binary (formats/meshes.md), through assimp as hull-gen reads them: each
// node's mesh, a skinned mesh's vertices to the bone that weighs each most.
#include "formats/bone_meshes.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, "scene.fbx");
  sinew::fuzz::refuses_cleanly([&] { sinew::read_bone_meshes(input.path(), std::nullopt); });
  return 0;
}
