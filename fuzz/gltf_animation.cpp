// glTF and GLB animation (formats/gltf-animation.md), as mocap-to-vectors reads it: the first
// animation, sampled at 30 frames per second (its default). An input that starts as a GLB
// does ("glTF") is read as a .glb, any other as a .gltf.
#include "formats/gltf_animation.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, sinew::fuzz::gltf_file_name(data, size));
  sinew::fuzz::refuses_cleanly([&] { sinew::read_gltf_animation(input.path(), "", 30); });
  return 0;
}
