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

}  // namespace sinew
