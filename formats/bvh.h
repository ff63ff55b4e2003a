#pragma once
// Biovision hierarchy files (.bvh): a joint tree with channels, then one line of channel
// values per frame. See formats/bvh.md.

#include <string>

#include "lib/motion/skeleton_clip.h"

namespace sinew {

// Parses BVH text into a clip in the file's own length unit (usually cm); `file_name` is
// used in messages and as the clip's source. End Sites become joints named "<parent> End
// Site". Malformed input is a sinew::Error with file and line.
SkeletonClip parse_bvh(const std::string& file_name, const std::string& text);
SkeletonClip read_bvh_file(const std::string& path);

// The BVH text of `clip`, in the clip's length unit: roots with the six channels Xposition
// Yposition Zposition and the three rotations in `rotation_order` (a permutation of "XYZ";
// "ZXY": Zrotation Xrotation Yrotation), other joints with the three rotations and their
// translation in the parent as OFFSET, End Sites as End Site (the
// parent's name + " End Site" read back as the same name). A joint that moves relative to
// its parent other than by turning, or a scale other than 1, is a sinew::Error: BVH offsets
// are fixed. parse_bvh reads the text back to the same poses, up to rounding.
std::string format_bvh(const SkeletonClip& clip, const std::string& rotation_order = "ZXY");

}  // namespace sinew
