// rig-import: hulls, joints, muscle locators and an end effector in, one rig file out; or a
// MuJoCo model (MJCF) in, one rig file out.

#include <filesystem>
#include <limits>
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
#include "formats/mjcf_import_report.h"
#include "formats/mot.h"
#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_import.h"
#include "lib/physics/mujoco_model_check.h"
#include "lib/rig/mjcf_rig.h"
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
  bool stiffness_given = false;
  double damping = sinew::RigBuildOptions().damping;
  std::vector<std::string> joint_stiffness, joint_damping;
  bool couple_dip_pip = false;
  double height = sinew::RigBuildOptions().default_height;
  std::vector<std::string> forces;
  double default_force = sinew::RigBuildOptions().default_force;
  double locator_tolerance = sinew::RigBuildOptions().locator_tolerance;
  // MJCF import only
  double force_scale = 1;
  double density = sinew::HullOptions().density;
  int max_vertices = 0;
  std::string inertia = "mesh";
  std::string wrap_pose = "mid";
  std::vector<std::string> end_effectors;
  std::vector<std::string> fingers;
  std::string report;
  std::string tendon_check;
};

bool importing(const Args& args) { return args.hulls.empty() && args.joints.empty() && args.muscles.empty(); }

void Configure(CLI::App& app, Args& args) {
  app.footer(
      "Two ways in. From the thesis's files: --hulls, --joints and --muscles (all three), with --mjcf OUT.xml "
      "naming an optional MuJoCo export. From a MuJoCo model: none of those three, and --mjcf IN.xml names the "
      "model to import (formats/rig.md, 'MJCF import').");
  CLI::Option* hulls = app.add_option("--hulls", args.hulls, "hulls file (hull-gen's output): the bodies, named as in the .bdy");
  CLI::Option* joints = app.add_option("--joints", args.joints, "joint file (.jnt, appendix C)");
  CLI::Option* muscles = app.add_option("--muscles", args.muscles, "muscle locator file (.mus, appendix C)");
  CLI::Option* end = app.add_option("--end", args.end, "end-effector file (.end, appendix C); also tells the root body");
  app.add_option("-o,--output", args.output, "rig file to write ('-': standard output)")->required();
  CLI::Option* mjcf = app.add_option(
      "--mjcf", args.mjcf,
      "with --hulls/--joints/--muscles: also write the rig as MuJoCo XML (checked by loading it in MuJoCo); "
      "without them: the MuJoCo model (MJCF file) to import");
  CLI::Option* unit = app.add_option("--unit", args.unit, "length unit of the .jnt, .mus and .end files")
                          ->check(CLI::IsMember({"m", "cm", "mm"}));
  app.add_option("--name", args.name, "the rig's name (default: the output file's name without extension)");
  app.add_option("--root", args.root,
                 "root body (default: of the .end's linkID joint, the body farther from its endlink; for an MJCF, "
                 "the hand's base: where the fingers meet, up to the first body with joints)");
  app.add_option("--kinematic", args.kinematic,
                 "kinematic bodies, moved only by their animation: NAME,NAME... or 'none' "
                 "(default: the root and every body welded to it)")
      ->delimiter(',');
  app.add_option("--limit", args.limits,
                 "JOINT.AXIS=LO:HI (degrees; metres for translations) or JOINT.AXIS=free: overrides the "
                 "default limits (eq. 4.1-4.4, or the MJCF's ranges) (repeatable; wins over --limits)");
  app.add_option("--limits", args.limits_file, "limits file (formats/limits.md) of per-joint limits, stiffness, damping");
  CLI::Option* stiffness =
      app.add_option("--stiffness", args.stiffness,
                     "joint spring stiffness of every rotation axis, N·m/rad (an MJCF import: by default by the "
                     "joint's place along its finger, 0.1, 0.05, 0.02)")
          ->check(CLI::NonNegativeNumber);
  app.add_option("--damping", args.damping, "joint damping of every rotation axis, N·m·s/rad")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--joint-stiffness", args.joint_stiffness, "JOINT=K: one joint's stiffness, N·m/rad (repeatable)");
  app.add_option("--joint-damping", args.joint_damping, "JOINT=C: one joint's damping, N·m·s/rad (repeatable)");
  CLI::Option* couple = app.add_flag("--couple-dip-pip", args.couple_dip_pip, "hold each DIP flexion at 2/3 of its PIP's (eq. 4.7)");
  CLI::Option* height = app.add_option("--height", args.height,
                                       "height of locators without a height= line, metres: the tendon runs this far off the bone")
                            ->check(CLI::NonNegativeNumber);
  app.add_option("--force", args.forces,
                 "GROUP=N: force magnitude F of one muscle group (an MJCF's: one actuator), newtons (repeatable)");
  CLI::Option* default_force = app.add_option("--default-force", args.default_force,
                                              "force magnitude F of the other muscle groups, newtons")
                                   ->check(CLI::NonNegativeNumber);
  app.add_option("--locator-tolerance", args.locator_tolerance,
                 "how far outside its hull a locator's foot may lie, as a fraction of the hull's size")
      ->check(CLI::NonNegativeNumber);
  std::vector<CLI::Option*> thesis_only = {end, unit, couple, height, default_force};
  std::vector<CLI::Option*> mjcf_only = {
      app.add_option("--force-scale", args.force_scale, "MJCF: factor on every actuator's force (a muscle's peak force)")
          ->check(CLI::NonNegativeNumber),
      app.add_option("--density", args.density, "MJCF: density of the bones' hulls, kg/m³ (with --inertia mesh)")
          ->check(CLI::PositiveNumber),
      app.add_option("--max-vertices", args.max_vertices,
                     "MJCF: hulls of at most N vertices that still enclose every mesh vertex; mass properties "
                     "stay those of the exact hull [0: no limit]")
          ->check(CLI::Range(4, std::numeric_limits<int>::max()).description("N >= 4")),
      app.add_option("--inertia", args.inertia,
                     "MJCF: mass properties from the meshes' hulls at --density, or the model's own inertials")
          ->check(CLI::IsMember({"mesh", "model"})),
      app.add_option("--wrap-pose", args.wrap_pose,
                     "MJCF: pose at which a tendon's contact points with wrapping geoms become via points: rest "
                     "(qpos0) or mid (every limited joint at mid-range)")
          ->check(CLI::IsMember({"rest", "mid"})),
      app.add_option("--fingers", args.fingers,
                     "MJCF: BODY,BODY...: keep only the fingers holding these bodies (and the base); the muscles "
                     "over the others are left out (default: every finger)")
          ->delimiter(','),
      app.add_option("--end-effector", args.end_effectors,
                     "MJCF: BODY[:SITE],...: bodies carrying an end effector each, one chain each in the order given "
                     "(repeatable), at SITE (on BODY or a body welded to it), else at BODY's one site that no tendon "
                     "uses (a fingertip site), else at its hull vertex farthest from its joint")
          ->delimiter(','),
      app.add_option("--report", args.report,
                     "MJCF: also write what the import kept, left out and moved (a text file)"),
      app.add_option("--tendon-check", args.tendon_check,
                     "MJCF: a joint-angle table (.mot, MuJoCo joint names) over which --report compares each "
                     "muscle's length with MuJoCo's own tendon's")};
  app.callback([&args, hulls, joints, muscles, mjcf, stiffness, thesis_only, mjcf_only]() {
    auto given = [](const CLI::Option* option) { return option->count() > 0; };
    args.stiffness_given = given(stiffness);
    if (!importing(args)) {
      for (const CLI::Option* needed : {hulls, joints, muscles}) {
        if (!given(needed)) throw CLI::RequiredError(needed->get_name());
      }
      for (const CLI::Option* option : mjcf_only) {
        if (given(option)) throw CLI::ValidationError(option->get_name(), "only for an MJCF import (--mjcf IN.xml alone)");
      }
      return;
    }
    if (!given(mjcf)) throw CLI::RequiredError("--mjcf IN.xml (or --hulls, --joints and --muscles)");
    if (!args.tendon_check.empty() && args.report.empty()) throw CLI::RequiredError("--report (for --tendon-check)");
    for (const std::string& end : args.end_effectors) {
      const std::size_t colon = end.find(':');
      if (end.empty() || colon == 0 || colon + 1 == end.size()) {
        throw CLI::ValidationError("--end-effector", "'" + end + "' is not BODY or BODY:SITE");
      }
    }
    for (const CLI::Option* option : thesis_only) {
      if (given(option)) throw CLI::ValidationError(option->get_name(), "not for an MJCF import");
    }
  });
}

double metres_per(const std::string& unit) { return unit == "m" ? 1 : unit == "cm" ? 0.01 : 0.001; }

std::string rig_name(const Args& args) {
  std::string stem = std::filesystem::path(args.output).stem().string();
  return !args.name.empty() ? args.name : args.output != "-" && !stem.empty() ? stem : "rig";
}

std::optional<std::vector<std::string>> kinematic_bodies(const Args& args) {
  if (args.kinematic.empty()) return std::nullopt;
  return args.kinematic == std::vector<std::string>{"none"} ? std::vector<std::string>{} : args.kinematic;
}

// Defaults, then the limits file, then the command line: the last setting wins.
std::vector<sinew::JointSetting> joint_settings(const Args& args) {
  std::vector<sinew::JointSetting> settings;
  if (!args.limits_file.empty()) settings = sinew::read_limits_file(args.limits_file);
  using Kind = sinew::JointSetting::Kind;
  for (const std::string& text : args.joint_stiffness) {
    settings.push_back(sinew::parse_joint_spring(Kind::Stiffness, text, {"--joint-stiffness", 0}));
  }
  for (const std::string& text : args.joint_damping) {
    settings.push_back(sinew::parse_joint_spring(Kind::Damping, text, {"--joint-damping", 0}));
  }
  for (const std::string& text : args.limits) settings.push_back(sinew::parse_joint_limit(text, {"--limit", 0}));
  return settings;
}

std::vector<sinew::MuscleForce> muscle_forces(const Args& args) {
  std::vector<sinew::MuscleForce> forces;
  for (const std::string& text : args.forces) {
    sinew::NamedNumber force = sinew::parse_named_number(text, {"--force", 0});
    forces.push_back({force.name, force.value, {"--force", 0}});
  }
  return forces;
}

sinew::RigBuildOptions build_options(const Args& args) {
  sinew::RigBuildOptions options;
  options.name = rig_name(args);
  options.metres_per_unit = metres_per(args.unit);
  options.root = args.root;
  options.kinematic = kinematic_bodies(args);
  options.stiffness = args.stiffness;
  options.damping = args.damping;
  options.joint_settings = joint_settings(args);
  options.couple_dip_pip = args.couple_dip_pip;
  options.default_height = args.height;
  options.default_force = args.default_force;
  options.forces = muscle_forces(args);
  options.locator_tolerance = args.locator_tolerance;
  return options;
}

sinew::MjcfRigOptions import_options(const Args& args) {
  sinew::MjcfRigOptions options;
  options.name = rig_name(args);
  options.root = args.root;
  options.kinematic = kinematic_bodies(args);
  options.inertia = args.inertia == "model" ? sinew::MjcfRigOptions::Inertia::Model : sinew::MjcfRigOptions::Inertia::Mesh;
  options.hull.density = args.density;
  options.hull.max_vertices = args.max_vertices;
  if (args.stiffness_given) options.stiffness = args.stiffness;
  options.damping = args.damping;
  options.joint_settings = joint_settings(args);
  options.force_scale = args.force_scale;
  options.forces = muscle_forces(args);
  for (const std::string& end : args.end_effectors) {
    const std::size_t colon = end.find(':');
    options.end_effectors.push_back({end.substr(0, colon), colon == std::string::npos ? "" : end.substr(colon + 1)});
  }
  options.fingers = args.fingers;
  options.locator_tolerance = args.locator_tolerance;
  return options;
}

int Import(const Args& args) {
  sinew::MjcfRigOptions options = import_options(args);
  sinew::MjcfLoadOptions load;
  load.wrap_reference = args.wrap_pose == "rest" ? sinew::WrapReference::Rest : sinew::WrapReference::MidRange;
  sinew::MjcfModel model = sinew::load_mjcf_model(args.mjcf, load);
  sinew::MjcfRigReport report;
  sinew::Rig rig = sinew::rig_from_mjcf(model, options, &report);
  sinew::inspect_mjcf(sinew::rig_to_mjcf(rig));  // the rig must make a model MuJoCo accepts
  std::string text = sinew::format_mjcf_import_report(model, rig, report);
  if (!args.tendon_check.empty()) {
    sinew::CoordinateTable clip = sinew::read_mot_file(args.tendon_check).table;
    if (clip.in_degrees) {
      throw sinew::Error({args.tendon_check, 0}, "--tendon-check: give the angles in radians (inDegrees=no), as MuJoCo's qpos");
    }
    for (bool hold : {true, false}) {
      text += sinew::format_tendon_length_errors(
          std::string("tendon lengths over ") + args.tendon_check + " (" + std::to_string(clip.rows.size()) +
              " frames), rig against MuJoCo, " +
              (hold ? "the root's joints held at rest (the wrapping approximation alone)"
                    : "the root's joints moved by the table in MuJoCo (the rig's root cannot follow)"),
          sinew::compare_tendon_lengths(args.mjcf, model, rig, report, clip.columns, clip.rows, hold));
    }
  }
  sinew::write_file_atomically(args.output, sinew::format_rig(rig));
  if (!args.report.empty()) sinew::write_file_atomically(args.report, text);
  return 0;
}

int Run(const Args& args) {
  if (importing(args)) return Import(args);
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
                               "Assemble one rig from hulls, joints, muscle locators and an end effector, or from a MuJoCo model.", Configure,
                               Run);
}
