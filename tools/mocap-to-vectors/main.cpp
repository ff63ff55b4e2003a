// mocap-to-vectors: skeletal motion in, the per-frame vector chains of thesis §5.4.3 and
// appendix C out.

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/convert.h"
#include "formats/joint_map.h"
#include "formats/text_file.h"
#include "formats/vec.h"
#include "tools/common/file_roles.h"
#include "tools/common/options.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  sinew::ConvertRequest request;
  std::optional<long long> first_frame, last_frame;
  std::optional<double> frame_rate;
  std::optional<std::string> input_unit;
  std::string mirror;
  std::string map;
  sinew::FileRoles files;
};

void Configure(CLI::App& app, Args& args) {
  sinew::ConvertRequest& r = args.request;
  sinew::FileRoles& files = args.files;
  files
      .input(app.add_option(
          "input", r.input,
          "motion: .bvh, .gltf/.glb, .fbx, .vec/.trn (thesis motion format), or .mot/.sto "
          "joint angles (with --rig); "
          "'-': standard input (with --format)"))
      ->required();
  app.add_option("--format", r.conversion.format,
                 "the input's format, as its extension would say it (default: the extension's; "
                 "standard input: "
                 "bvh, vec, trn, mot or sto)")
      ->check(CLI::IsMember({"bvh", "gltf", "glb", "fbx", "vec", "trn", "mot", "sto"}));
  files
      .output(
          app.add_option("-o,--output", r.output, "vector file to write ('-': standard output)"))
      ->required();
  sinew::add_chains(app, r.conversion.options.chains);
  app.add_option("--first-frame", args.first_frame,
                 "first input frame to keep, from 1 (default: the first)")
      ->check(sinew::whole_within(1));
  app.add_option("--last-frame", args.last_frame, "last input frame to keep (default: the last)")
      ->check(sinew::whole_within(1));
  app.add_option(
         "--mirror", args.mirror,
         "reflect the motion in the plane normal to this axis (a capture of the other hand)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  sinew::add_old_spelling(app, "--fps", sinew::add_frame_rate(app, args.frame_rate));
  sinew::add_old_spelling(app, "--unit", sinew::add_input_unit(app, args.input_unit));
  sinew::add_output_unit(app, r.output_unit);
  files.input(app.add_option("--map", args.map,
                             "joint-name map file: chain names to the input's joint names"));
  app.add_option("--animation", r.conversion.animation,
                 "glTF or FBX animation to read: its name or index (default: the first; a file "
                 "without animations gives its rest pose as one frame)");
  app.add_option(
         "--tip-length", r.conversion.tip_length,
         "glTF, FBX: length of an end bone (a leaf joint whose bone goes on past it), in the "
         "input's length unit (default: as far as the vertices it weighs most reach, for "
         "a skin's joint)")
      ->check(sinew::positive());
  files.input(app.add_option(
      "--rig", r.conversion.rig,
      "rig (.rig): .mot/.sto joint angles drive it; any other motion is fitted onto it "
      "frame by frame "
      "(inverse kinematics), and the chains written are the rig's; --chain then names "
      "the rig's joints, "
      "found in a skeleton through --map"));
  CLI::Option* ik =
      files.output(app.add_option("--ik", r.ik,
                                  "with --rig and motion that is not joint angles: also write the "
                                  "fitted joint coordinates (.mot, "
                                  "degrees), which mocap-to-vectors --rig reads back"));
  CLI::Option* ik_errors = files.output(app.add_option(
      "--ik-errors", r.ik_errors,
      "with --rig and motion that is not joint angles: also write each frame's fit residual (.sto: "
      "direction_rms_deg, direction_max_deg, points_rms_mm)"));
  ik->needs("--rig");
  ik_errors->needs("--rig");
}

int Run(Args& args) {
  args.files.check();
  sinew::ConvertRequest& request = args.request;
  sinew::MocapOptions& options = request.conversion.options;
  if (!args.map.empty()) options.joint_map = sinew::read_joint_map_file(args.map);
  options.first_frame = args.first_frame;
  options.last_frame = args.last_frame;
  options.frame_rate = args.frame_rate;
  if (!args.mirror.empty()) options.mirror_axis = args.mirror[0] - 'x';
  request.conversion.unit = args.input_unit.value_or("");
  const sinew::ConvertResult result = sinew::convert_motion(request);
  sinew::print_warnings("mocap-to-vectors", result.warnings);
  sinew::write_files_atomically(result.files);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "mocap-to-vectors",
                               "Per-frame vector chains (thesis appendix C) from skeletal motion.",
                               Configure, Run);
}
