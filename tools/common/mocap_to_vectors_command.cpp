#include "tools/common/mocap_to_vectors_command.h"

#include "formats/joint_map.h"
#include "formats/vec.h"
#include "tools/common/options.h"

namespace sinew::mocap_to_vectors_command {

void Configure(CLI::App& app, Args& args) {
  ConvertRequest& r = args.request;
  FileRoles& files = args.files;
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
  add_chains(app, r.conversion.options.chains);
  app.add_option("--first-frame", args.first_frame,
                 "first input frame to keep, from 1 (default: the first)")
      ->check(whole_within(1));
  app.add_option("--last-frame", args.last_frame,
                 "last input frame to keep, from 1 (default: the last)")
      ->check(whole_within(1));
  app.add_option(
         "--mirror", args.mirror,
         "reflect the motion in the plane normal to this axis (a capture of the other hand)")
      ->check(CLI::IsMember({"x", "y", "z"}));
  add_old_spelling(app, "--fps", add_frame_rate(app, args.frame_rate));
  add_input_unit(app, args.input_unit);
  add_gone_spelling(app, "--unit", why_unit_is_gone("--input-unit"));
  add_output_unit(app, r.output_unit);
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
      ->check(positive());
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

void complete_request(Args& args) {
  ConvertRequest& request = args.request;
  MocapOptions& options = request.conversion.options;
  if (!args.map.empty()) options.joint_map = read_joint_map_file(args.map);
  options.first_frame = args.first_frame;
  options.last_frame = args.last_frame;
  options.frame_rate = args.frame_rate;
  if (!args.mirror.empty()) options.mirror_axis = args.mirror[0] - 'x';
  request.conversion.unit = args.input_unit.value_or("");
}

}  // namespace sinew::mocap_to_vectors_command
