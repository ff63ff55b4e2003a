// A downstream program: a BVH capture through sinew::app (mocap-to-vectors' call, reading
// through sinew::formats), then the pose differential of two of its frames (sinew::sinew).
#include <cstdio>

#include "app/convert.h"
#include "lib/motion/pose_differential.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  sinew::ConvertRequest request;
  request.input = argv[1];
  request.conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  const sinew::Motion motion = sinew::convert_motion(request).motion;
  auto angles = [&](int i) {
    return sinew::chain_angles(motion.frames[i].chains[0], sinew::PoseSpace::Global);
  };
  std::printf("%zu frames; frames 41 and 42 differ by %.6f rad\n", motion.frames.size(),
              sinew::rms_differential(angles(40), angles(41)));
  return 0;
}
