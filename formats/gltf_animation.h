#pragma once
// glTF 2.0 skeletal animation (.gltf, .glb): the node tree and one animation's translation,
// rotation and scale channels, sampled into frames. See formats/gltf-animation.md.

#include <optional>
#include <string>

#include "lib/motion/skeleton_clip.h"

namespace sinew {

// The animation `animation` (its name, or its index as a number; empty: the first) of the
// glTF file `path`, sampled every 1/`sample_rate` seconds from its first key to its last,
// as a clip over every node of the file (named after the node, "node<i>" when it has no
// name, "<name>#<i>" for a second node of the same name). LINEAR, STEP and CUBICSPLINE
// samplers; LINEAR rotations slerp. Units as the file's: metres, by the specification.
// A leaf node whose bone goes on past it gets an End Site: a skin's joint without a child,
// from the vertices it weighs most (formats/gltf-animation.md, "End bones"), `tip_length`
// (the file's unit) long where given; with `tip_length`, every leaf node. A file without
// animations (and `animation` empty) gives its rest pose as the one frame, with a warning.
// Malformed input, out-of-bounds accessors and an unknown animation are a
// sinew::Error naming the file.
SkeletonClip read_gltf_animation(const std::string& path, const std::string& animation,
                                 double sample_rate,
                                 std::optional<double> tip_length = std::nullopt);

}  // namespace sinew
