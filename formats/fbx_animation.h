#pragma once
// FBX skeletal animation, read through assimp (binary and ASCII FBX; sinew never writes
// FBX). See formats/fbx-animation.md.

#include <optional>
#include <string>

#include "lib/motion/skeleton_clip.h"

namespace sinew {

// Whether this build of sinew reads FBX (it was built with assimp).
bool can_read_fbx();

// The animation `animation` (its name, or its index as a number; empty: the first) of the
// FBX file `path`, sampled every 1/`sample_rate` seconds from its first key to its last, as
// a clip over every node of assimp's scene (named as in the file, "node<i>" when unnamed,
// "<name>#<i>" for a second node of the same name). assimp bakes the FBX curves into keys
// (pivots, pre- and post-rotations folded in); between keys sinew interpolates linearly,
// slerping rotations. A skin's bone that is a leaf node gets an End Site from the vertices it
// weighs most (formats/fbx-animation.md, "End bones"), `tip_length` (the file's unit) long
// where given; with `tip_length`, every leaf node. The clip declares the file's unit
// (UnitScaleFactor, cm by default). An unreadable file, an unknown animation, or a build
// without assimp is a sinew::Error.
SkeletonClip read_fbx_animation(const std::string& path, const std::string& animation,
                                double sample_rate,
                                std::optional<double> tip_length = std::nullopt);

}  // namespace sinew
