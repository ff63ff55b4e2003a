// FBX animation, ASCII and binary (formats/fbx-animation.md), through assimp as mocap-to-vectors
// reads it: the first animation, sampled at 30 frames per second (its default).
#include "formats/fbx_animation.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, "clip.fbx");
  sinew::fuzz::refuses_cleanly([&] { sinew::read_fbx_animation(input.path(), "", 30); });
  return 0;
}
