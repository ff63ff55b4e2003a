#include "formats/motion_input.h"

#include <algorithm>
#include <cctype>

#include "formats/bvh.h"
#include "formats/fbx_animation.h"
#include "formats/gltf_animation.h"
#include "formats/length_unit.h"
#include "formats/mot.h"
#include "formats/rig_file.h"
#include "lib/core/error.h"

namespace sinew {

MotionFormat motion_format(const std::string& path) {
  std::size_t dot = path.find_last_of('.');
  std::string extension = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "bvh") return MotionFormat::Bvh;
  if (extension == "gltf" || extension == "glb") return MotionFormat::Gltf;
  if (extension == "fbx") return MotionFormat::Fbx;
  if (extension == "vec" || extension == "trn") return MotionFormat::Vectors;
  if (extension == "mot" || extension == "sto") return MotionFormat::Mot;
  throw Error({path, 0}, "unknown motion format '." + extension +
                             "' (sinew reads .bvh, .gltf, .glb, .fbx, .vec, .trn, .mot and .sto)");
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

SkeletonClip read_skeleton_clip(const std::string& path, const ClipRequest& request) {
  switch (motion_format(path)) {
    case MotionFormat::Bvh:
      return read_bvh_file(path);
    case MotionFormat::Gltf:
      return read_gltf_animation(path, request.animation, request.sample_rate);
    case MotionFormat::Fbx:
      return read_fbx_animation(path, request.animation, request.sample_rate);
    case MotionFormat::Vectors:
    case MotionFormat::Mot:
      break;
  }
  throw Error({path, 0}, "not skeletal motion");
}

namespace {

VecFile read_rig_motion(const std::string& path, const MotionConversion& conversion) {
  if (conversion.rig.empty()) throw Error({path, 0}, "joint angles need a rig to drive (--rig RIG)");
  if (!conversion.unit.empty() || !conversion.options.joint_map.empty()) {
    throw Error({path, 0}, "joint angles drive the rig in its own units and names: no --unit or --map");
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
    result.warnings.push_back(Error({path, 0}, "warning: columns that drive no coordinate of rig '" + rig.name +
                                                   "' (ignored): " + names).describe());
  }
  return result;
}

}  // namespace

VecFile read_motion_as_vectors(const std::string& path, MotionConversion conversion) {
  MotionFormat format = motion_format(path);
  std::string unit = conversion.unit.empty() ? default_length_unit(format) : conversion.unit;
  std::optional<double> metres = metres_per_unit(unit);
  if (!metres) throw Error("unknown length unit '" + unit + "' (" + std::string(kLengthUnitNames) + ")");
  conversion.options.units_per_metre = 1 / *metres;
  if (format == MotionFormat::Vectors) {
    VecFile file = read_vec_file(path, 1 / *metres);
    file.motion = rework_vectors(file.motion, conversion.options, path);
    return file;
  }
  if (format == MotionFormat::Mot) return read_rig_motion(path, conversion);
  if (!conversion.rig.empty()) throw Error({path, 0}, "a rig (--rig) drives only joint-angle tables (.mot, .sto)");
  ClipRequest request;
  request.animation = conversion.animation;
  if (format != MotionFormat::Bvh && conversion.options.frame_rate) {
    // Key-framed curves are sampled at the rate asked for, not resampled afterwards.
    request.sample_rate = *conversion.options.frame_rate;
    conversion.options.frame_rate.reset();
  }
  SkeletonClip clip = read_skeleton_clip(path, request);
  if (conversion.unit.empty() && clip.units_per_metre) conversion.options.units_per_metre = *clip.units_per_metre;
  VecFile result;
  result.motion = mocap_to_vectors(clip, conversion.options);
  return result;
}

}  // namespace sinew
