// mocap-to-vectors: skeletal motion in, the per-frame vector chains of thesis §5.4.3 and
// appendix C out.

#include <iostream>
#include <string>
#include <vector>

#include "app/convert.h"
#include "formats/joint_map.h"
#include "formats/mot.h"
#include "formats/text_file.h"
#include "formats/vec.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  std::string input;
  std::vector<std::string> chains;
  std::string output;
  long long first_frame = 0;
  long long last_frame = 0;
  double fps = 0;
  std::string mirror;
  std::string unit;
  std::string output_unit = "m";
  std::string map;
  std::string animation;
  std::string rig;
  std::string format;
  std::string ik;
  std::string ik_errors;
};

void Configure(CLI::App& app, Args& args) {
  app.add_option("input", args.input,
                 "motion: .bvh, .gltf/.glb, .fbx, .vec/.trn (thesis motion format), or .mot/.sto joint angles (with --rig); "
                 "'-': standard input (with --format)")
      ->required();
  app.add_option("--format", args.format,
                 "the input's format, as its extension would say it (default: the extension's; standard input: "
                 "bvh, vec, trn, mot or sto)")
      ->check(CLI::IsMember({"bvh", "gltf", "glb", "fbx", "vec", "trn", "mot", "sto"}));
  app.add_option("--chain", args.chains,
                 "joints of one chain, root first, comma-separated (repeat for more chains); the last "
                 "vector ends at the last joint's End Site where it has one");
  app.add_option("-o,--output", args.output, "vector file to write ('-': standard output)")->required();
  app.add_option("--first-frame", args.first_frame, "first input frame to keep, from 1 (0: the first)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--last-frame", args.last_frame, "last input frame to keep (0: the last)")->check(CLI::NonNegativeNumber);
  app.add_option("--fps", args.fps,
                 "resample to this frame rate, slerping rotations (0: keep the input's; glTF and FBX "
                 "curves are sampled at 30)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--mirror", args.mirror, "reflect the motion in the plane normal to this axis (a capture of the other hand)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  app.add_option("--unit", args.unit, "length unit of the input (default: what the file declares (.vec, FBX), else BVH, FBX, .vec cm; glTF m)")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  app.add_option("--output-unit", args.output_unit, "length unit to write")->check(CLI::IsMember({"m", "cm", "mm"}));
  app.add_option("--map", args.map, "joint-name map file: chain names to the input's joint names");
  app.add_option("--animation", args.animation, "glTF or FBX animation to read: its name or index (default: the first)");
  app.add_option("--rig", args.rig,
                 "rig (.rig): .mot/.sto joint angles drive it; any other motion is fitted onto it frame by frame "
                 "(inverse kinematics), and the chains written are the rig's; --chain then names the rig's joints, "
                 "found in a skeleton through --map");
  CLI::Option* ik = app.add_option("--ik", args.ik,
                 "with --rig and motion that is not joint angles: also write the fitted joint coordinates (.mot, "
                 "degrees), which mocap-to-vectors --rig reads back");
  CLI::Option* ik_errors = app.add_option("--ik-errors", args.ik_errors,
                 "with --rig and motion that is not joint angles: also write each frame's fit residual (.sto: "
                 "direction_rms_deg, direction_max_deg, points_rms_mm)");
  ik->needs("--rig");
  ik_errors->needs("--rig");
}

int Run(const Args& args) {
  sinew::MotionConversion conversion;
  for (const std::string& chain : args.chains) {
    conversion.options.chains.push_back(sinew::parse_joint_list(chain, "--chain"));
  }
  if (!args.map.empty()) conversion.options.joint_map = sinew::read_joint_map_file(args.map);
  if (args.first_frame > 0) conversion.options.first_frame = args.first_frame;
  if (args.last_frame > 0) conversion.options.last_frame = args.last_frame;
  if (args.fps > 0) conversion.options.frame_rate = args.fps;
  if (!args.mirror.empty()) conversion.options.mirror_axis = args.mirror[0] - 'x';
  conversion.unit = args.unit;
  conversion.animation = args.animation;
  conversion.rig = args.rig;
  conversion.format = args.format;
  if ((!args.ik.empty() || !args.ik_errors.empty()) && sinew::motion_format(args.input, args.format) == sinew::MotionFormat::Mot) {
    throw sinew::Error({args.input, 0}, "joint angles already: --ik and --ik-errors are for motion fitted onto the rig");
  }
  const sinew::ConvertResult result = sinew::convert_motion({args.input, conversion});
  for (const std::string& warning : result.warnings) std::cerr << "mocap-to-vectors: " << warning << "\n";
  std::vector<std::pair<std::string, std::string>> outputs{{args.output, sinew::format_vec(result.motion, args.output_unit)}};
  if (!args.ik.empty()) outputs.emplace_back(args.ik, sinew::format_mot(*result.coordinates, "inverse_kinematics"));
  if (!args.ik_errors.empty()) outputs.emplace_back(args.ik_errors, sinew::format_mot(*result.residuals, "ik_errors"));
  for (const auto& [path, contents] : outputs) sinew::write_file_atomically(path, contents);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "mocap-to-vectors",
                               "Per-frame vector chains (thesis appendix C) from skeletal motion.", Configure, Run);
}
