// glTF and GLB scenes (formats/meshes.md), as hull-gen reads their meshes: an input that starts
// as a GLB does ("glTF") is read as a .glb, any other as a .gltf.
#include "formats/bone_meshes.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, sinew::fuzz::gltf_file_name(data, size));
  sinew::fuzz::refuses_cleanly([&] { sinew::read_bone_meshes(input.path(), std::nullopt); });
  return 0;
}
