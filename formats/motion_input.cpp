#include "formats/motion_input.h"

#include <algorithm>
#include <cctype>
#include <optional>

#include "formats/bvh.h"
#include "formats/fbx_animation.h"
#include "formats/gltf_animation.h"
#include "formats/length_unit.h"
#include "formats/mot.h"
#include "formats/rig_file.h"
#include "lib/core/error.h"

namespace sinew {

namespace {

std::optional<MotionFormat> format_named(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (name == "bvh") return MotionFormat::Bvh;
  if (name == "gltf" || name == "glb") return MotionFormat::Gltf;
  if (name == "fbx") return MotionFormat::Fbx;
  if (name == "vec" || name == "trn") return MotionFormat::Vectors;
  if (name == "mot" || name == "sto") return MotionFormat::Mot;
  return std::nullopt;
}

const char* const kFormatList = "sinew reads .bvh, .gltf, .glb, .fbx, .vec, .trn, .mot and .sto";

}  // namespace

MotionFormat motion_format(const std::string& path, const std::string& declared) {
  if (!declared.empty()) {
    const std::optional<MotionFormat> format = format_named(declared);
    if (!format)
      throw Error({"--format", 0},
                  "unknown motion format '" + declared + "' (" + kFormatList + ")");
    if (path == "-" && (*format == MotionFormat::Gltf || *format == MotionFormat::Fbx)) {
      throw Error({path, 0}, "glTF and FBX are read from a file, not from standard input");
    }
    return *format;
  }
  if (path == "-")
    throw Error({path, 0}, "standard input has no extension to tell its format: give --format");
  const std::size_t dot = path.find_last_of('.');
  const std::string extension = dot == std::string::npos ? "" : path.substr(dot + 1);
  const std::optional<MotionFormat> format = format_named(extension);
  if (!format)
    throw Error({path, 0}, "unknown motion format '." + extension + "' (" + kFormatList + ")");
  return *format;
}

std::string default_length_unit(MotionFormat format) {
  switch (format) {
    case MotionFormat::Gltf:
    case MotionFormat::Mot:
      return "m";
    case MotionFormat::Bvh:
    case MotionFormat::Fbx:
    case MotionFormat::Vectors:
      break;
  }
  return "cm";
}

SkeletonClip read_skeleton_clip(const std::string& path, const ClipRequest& request,
                                MotionFormat format) {
  switch (format) {
    case MotionFormat::Bvh:
      return read_bvh_file(path);
    case MotionFormat::Gltf:
      return read_gltf_animation(path, request.animation, request.sample_rate, request.tip_length);
    case MotionFormat::Fbx:
      return read_fbx_animation(path, request.animation, request.sample_rate, request.tip_length);
    case MotionFormat::Vectors:
    case MotionFormat::Mot:
      break;
  }
  throw Error({path, 0}, "not skeletal motion");
}

namespace {

VecFile read_rig_motion(const std::string& path, const MotionConversion& conversion) {
  if (conversion.rig.empty())
    throw Error({path, 0}, "joint angles need a rig to drive (--rig RIG)");
  if (!conversion.unit.empty() || !conversion.options.joint_map.empty()) {
    throw Error({path, 0},
                "joint angles drive the rig in its own units and names: no --unit or --map");
  }
  MotFile table = read_mot_file(path);
  Rig rig = read_rig_file(conversion.rig);
  VecFile result;
  result.warnings = table.warnings;
  std::vector<std::string> unused;
  result.motion = rig_motion_to_vectors(rig, table.table, conversion.options, &unused);
  if (!unused.empty()) {
    std::string names;
    for (const std::string& name : unused) names += (names.empty() ? "" : ", ") + name;
    result.warnings.push_back(
        Error({path, 0}, "warning: columns that drive no coordinate of rig '" + rig.name +
                             "' (ignored): " + names)
            .describe());
  }
  return result;
}

}  // namespace

double metres_per_unit_or_default(const std::string& unit, MotionFormat format) {
  const std::string name = unit.empty() ? default_length_unit(format) : unit;
  const std::optional<double> metres = metres_per_unit(name);
  if (!metres)
    throw Error("unknown length unit '" + name + "' (" + std::string(kLengthUnitNames) + ")");
  return *metres;
}

VecFile read_motion_as_vectors(const std::string& path, MotionConversion conversion) {
  MotionFormat format = motion_format(path, conversion.format);
  if (conversion.tip_length && format != MotionFormat::Gltf && format != MotionFormat::Fbx)
    throw Error({path, 0}, "--tip-length is for glTF's and FBX's end bones (BVH has End Sites)");
  const double metres = metres_per_unit_or_default(conversion.unit, format);
  conversion.options.units_per_metre = 1 / metres;
  if (format == MotionFormat::Vectors) {
    VecFile file = read_vec_file(path, 1 / metres);
    file.motion = rework_vectors(file.motion, conversion.options, path);
    return file;
  }
  if (format == MotionFormat::Mot) return read_rig_motion(path, conversion);
  if (!conversion.rig.empty())
    throw Error({path, 0}, "a rig (--rig) drives only joint-angle tables (.mot, .sto)");
  ClipRequest request;
  request.animation = conversion.animation;
  request.tip_length = conversion.tip_length;
  if (format != MotionFormat::Bvh && conversion.options.frame_rate) {
    // Key-framed curves are sampled at the rate asked for, not resampled afterwards.
    request.sample_rate = *conversion.options.frame_rate;
    conversion.options.frame_rate.reset();
  }
  SkeletonClip clip = read_skeleton_clip(path, request, format);
  if (conversion.unit.empty() && clip.units_per_metre)
    conversion.options.units_per_metre = *clip.units_per_metre;
  VecFile result;
  result.warnings = clip.warnings;
  result.motion = mocap_to_vectors(clip, conversion.options, &result.warnings);
  return result;
}

}  // namespace sinew
