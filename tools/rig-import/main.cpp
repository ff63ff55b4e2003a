// rig-import: hulls, joints, muscle locators and an end effector in, one rig file out.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "formats/end.h"
#include "formats/hulls_file.h"
#include "formats/jnt.h"
#include "formats/limits_file.h"
#include "formats/mus.h"
#include "formats/option_text.h"
#include "formats/rig_file.h"
#include "formats/text_file.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_model_check.h"
#include "lib/rig/rig_builder.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  std::string hulls, joints, muscles, end, output, mjcf;
  std::string unit = "cm";
  std::string name;
  std::string root;
  std::vector<std::string> kinematic;
  std::vector<std::string> limits;
  std::string limits_file;
  double stiffness = sinew::RigBuildOptions().stiffness;
  double damping = sinew::RigBuildOptions().damping;
  std::vector<std::string> joint_stiffness, joint_damping;
  bool couple_dip_pip = false;
  double height = sinew::RigBuildOptions().default_height;
  std::vector<std::string> forces;
  double default_force = sinew::RigBuildOptions().default_force;
  double locator_tolerance = sinew::RigBuildOptions().locator_tolerance;
};

void Configure(CLI::App& app, Args& args) {
  app.add_option("--hulls", args.hulls, "hulls file (hull-gen's output): the bodies, named as in the .bdy")->required();
  app.add_option("--joints", args.joints, "joint file (.jnt, appendix C)")->required();
  app.add_option("--muscles", args.muscles, "muscle locator file (.mus, appendix C)")->required();
  app.add_option("--end", args.end, "end-effector file (.end, appendix C); also tells the root body");
  app.add_option("-o,--output", args.output, "rig file to write ('-': standard output)")->required();
  app.add_option("--mjcf", args.mjcf, "also write the rig as MuJoCo XML (checked by loading it in MuJoCo)");
  app.add_option("--unit", args.unit, "length unit of the .jnt, .mus and .end files")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  app.add_option("--name", args.name, "the rig's name (default: the output file's name without extension)");
  app.add_option("--root", args.root,
                 "root body (default: of the .end's linkID joint, the body farther from its endlink)");
  app.add_option("--kinematic", args.kinematic,
                 "kinematic bodies, moved only by their animation: NAME,NAME... or 'none' "
                 "(default: the root and every body welded to it by fixjnt)")
      ->delimiter(',');
  app.add_option("--limit", args.limits,
                 "JOINT.AXIS=LO:HI (degrees; metres for d6jnt's x, y, z) or JOINT.AXIS=free: overrides the "
                 "anatomical default limits of eq. 4.1-4.4 (repeatable; wins over --limits)");
  app.add_option("--limits", args.limits_file, "limits file (formats/limits.md) of per-joint limits, stiffness, damping");
  app.add_option("--stiffness", args.stiffness, "joint spring stiffness of every rotation axis, N·m/rad")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--damping", args.damping, "joint damping of every rotation axis, N·m·s/rad")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--joint-stiffness", args.joint_stiffness, "JOINT=K: one joint's stiffness, N·m/rad (repeatable)");
  app.add_option("--joint-damping", args.joint_damping, "JOINT=C: one joint's damping, N·m·s/rad (repeatable)");
  app.add_flag("--couple-dip-pip", args.couple_dip_pip, "hold each DIP flexion at 2/3 of its PIP's (eq. 4.7)");
  app.add_option("--height", args.height,
                 "height of locators without a height= line, metres: the tendon runs this far off the bone")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--force", args.forces, "GROUP=N: force magnitude F of one muscle group, newtons (repeatable)");
  app.add_option("--default-force", args.default_force, "force magnitude F of the other muscle groups, newtons")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--locator-tolerance", args.locator_tolerance,
                 "how far outside its hull a locator's foot may lie, as a fraction of the hull's size")
      ->check(CLI::NonNegativeNumber);
}

double metres_per(const std::string& unit) { return unit == "m" ? 1 : unit == "cm" ? 0.01 : 0.001; }

sinew::RigBuildOptions build_options(const Args& args) {
  sinew::RigBuildOptions options;
  std::string stem = std::filesystem::path(args.output).stem().string();
  options.name = !args.name.empty() ? args.name : args.output != "-" && !stem.empty() ? stem : "rig";
  options.metres_per_unit = metres_per(args.unit);
  options.root = args.root;
  if (!args.kinematic.empty()) {
    options.kinematic = args.kinematic == std::vector<std::string>{"none"} ? std::vector<std::string>{} : args.kinematic;
  }
  options.stiffness = args.stiffness;
  options.damping = args.damping;
  // Defaults, then the limits file, then the command line: the last setting wins.
  if (!args.limits_file.empty()) options.joint_settings = sinew::read_limits_file(args.limits_file);
  using Kind = sinew::JointSetting::Kind;
  for (const std::string& text : args.joint_stiffness) {
    options.joint_settings.push_back(sinew::parse_joint_spring(Kind::Stiffness, text, {"--joint-stiffness", 0}));
  }
  for (const std::string& text : args.joint_damping) {
    options.joint_settings.push_back(sinew::parse_joint_spring(Kind::Damping, text, {"--joint-damping", 0}));
  }
  for (const std::string& text : args.limits) {
    options.joint_settings.push_back(sinew::parse_joint_limit(text, {"--limit", 0}));
  }
  options.couple_dip_pip = args.couple_dip_pip;
  options.default_height = args.height;
  options.default_force = args.default_force;
  for (const std::string& text : args.forces) {
    sinew::NamedNumber force = sinew::parse_named_number(text, {"--force", 0});
    options.forces.push_back({force.name, force.value, {"--force", 0}});
  }
  options.locator_tolerance = args.locator_tolerance;
  return options;
}

int Run(const Args& args) {
  sinew::RigBuildOptions options = build_options(args);
  std::vector<sinew::BoneHull> hulls = sinew::read_hulls_file(args.hulls);
  std::vector<sinew::JointRecord> joints = sinew::read_jnt_file(args.joints);
  std::vector<sinew::MuscleGroupRecord> muscles = sinew::read_mus_file(args.muscles);
  std::optional<sinew::EndEffectorRecord> end;
  if (!args.end.empty()) end = sinew::read_end_file(args.end);
  sinew::Rig rig = sinew::build_rig(hulls, joints, muscles, end, options);
  std::string mjcf;
  if (!args.mjcf.empty()) {
    mjcf = sinew::rig_to_mjcf(rig);
    sinew::inspect_mjcf(mjcf);  // MuJoCo must accept it before anything is written
  }
  sinew::write_file_atomically(args.output, sinew::format_rig(rig));
  if (!args.mjcf.empty()) sinew::write_file_atomically(args.mjcf, mjcf);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "rig-import",
                               "Assemble one rig from hulls, joints, muscle locators and an end effector.", Configure,
                               Run);
}
