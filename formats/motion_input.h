#pragma once
// The motion files mocap-to-vectors reads, told apart by their extension.

#include <optional>
#include <string>

#include "formats/vec.h"
#include "lib/core/frame_rate.h"
#include "lib/motion/mocap_to_vectors.h"
#include "lib/motion/skeleton_clip.h"

namespace sinew {

enum class MotionFormat {
  Bvh,      // .bvh
  Gltf,     // .gltf, .glb
  Fbx,      // .fbx (through assimp, where sinew was built with it)
  Vectors,  // .vec, .trn: the thesis's motion format, already vector chains
  Mot,      // .mot, .sto: OpenSim coordinate tables
};

// The format of `path`: `declared` where given (a format's extension without the dot, as
// --format takes it: the only way to read standard input, "-", which glTF and FBX cannot
// be read from), else from the path's extension (case-insensitive). An unknown one is a
// sinew::Error listing those sinew reads.
MotionFormat motion_format(const std::string& path, const std::string& declared = "");

// The length unit a format's files are written in when they do not say ("cm", "m").
std::string default_length_unit(MotionFormat format);
// Metres per unit of `unit` ("m", "cm", "mm"), or of the format's default where it is empty;
// an unknown unit is a sinew::Error naming those known.
double metres_per_unit_or_default(const std::string& unit, MotionFormat format);

// Which animation of a file with several (glTF, FBX): its name, or its index as a number;
// empty: the first.
struct ClipRequest {
  std::string animation;
  double sample_rate =
      kDefaultFrameRate;  // frames per second at which key-framed curves are sampled
  // A glTF end bone's length (its leaf joint to the tip), in the file's unit; unset: the
  // skin's (formats/gltf-animation.md, "End bones"). Other formats refuse it.
  std::optional<double> tip_length;
};

// The skeletal motion in `path` (`format`: BVH, glTF or FBX), in the file's length unit.
SkeletonClip read_skeleton_clip(const std::string& path, const ClipRequest& request,
                                MotionFormat format);

// mocap-to-vectors in one call: reads `path` in any motion format and returns its vector
// chains (in metres) with the warnings of the reading. An OpenSim table needs a rig (its
// chains name the rig's joints); the other formats take none. `unit` is the input's length unit
// ("m", "cm", "mm"; empty: the unit the file declares (a .vec file's <unit=...>, an FBX
// file's UnitScaleFactor), else the format's default).
// options.units_per_metre is set from it.
struct MotionConversion {
  MocapOptions options;
  std::string unit;
  std::string animation;             // see ClipRequest
  std::optional<double> tip_length;  // see ClipRequest: in the input's unit (`unit`)
  std::string rig;                   // .rig file that .mot/.sto joint angles drive (formats/rig.md)
  std::string format;  // the input's format, as motion_format takes it; empty: its extension's
};
VecFile read_motion_as_vectors(const std::string& path, MotionConversion conversion);

}  // namespace sinew
