#include "tools/common/rig_import_command.h"

#include <filesystem>

#include "formats/jnt.h"
#include "formats/length_unit.h"
#include "formats/option_text.h"
#include "tools/common/usage_error.h"

namespace sinew::rig_import_command {
namespace {

constexpr const char* kHullsHelp =
    "hulls file (hull-gen's output): the bodies, each named as its hull (thesis: as in the .bdy; "
    "skeleton: hull-gen on the skinned file, a hull per joint named after it)";
constexpr const char* kMusclesHelp =
    "muscle locator file (.mus, appendix C), in the unit of the joints (skeleton: optional)";

// Returns the --force option (the thesis way in keeps an old spelling of it).
CLI::Option* add_rig_settings(CLI::App& app, RigSettings& s, FileRoles& files) {
  files.output(app.add_option("-o,--output", s.output, "rig file to write ('-': standard output)"))
      ->required();
  app.add_option("--name", s.name,
                 "the rig's name (default: the output file's name without extension)");
  app.add_option(
      "--root", s.root,
      "root body (default: thesis, of the .end's linkID joint the body farther from its "
      "endlink; skeleton, likewise of --end-effector's chain, else the one body no joint above "
      "joins; MJCF, the hand's base: where the fingers meet, up to the first body with "
      "joints)");
  app.add_option("--kinematic", s.kinematic,
                 "kinematic bodies, moved only by their animation: NAME,NAME... or 'none' "
                 "(default: the root and every "
                 "body welded to it)")
      ->delimiter(',');
  app.add_option("--limit", s.joint_limits,
                 "JOINT.AXIS=LO:HI (degrees; metres for translations) or JOINT.AXIS=free: "
                 "overrides the default limits "
                 "(eq. 4.1-4.4, or the MJCF's ranges) (repeatable; wins over --limits)");
  files.input(app.add_option("--limits", s.limits,
                             "limits file (formats/limits.md) of per-joint limits, stiffness, "
                             "damping"));
  app.add_option("--stiffness", s.stiffness,
                 "joint spring stiffness of every rotation axis, N·m/rad (default: thesis 0.02; "
                 "MJCF by the joint's "
                 "place along its finger, 0.1, 0.05, 0.02)")
      ->check(non_negative());
  app.add_option("--damping", s.damping, "joint damping of every rotation axis, N·m·s/rad")
      ->check(non_negative());
  app.add_option("--joint-stiffness", s.joint_stiffness,
                 "JOINT=K: one joint's stiffness, N·m/rad (repeatable)");
  app.add_option("--joint-damping", s.joint_damping,
                 "JOINT=C: one joint's damping, N·m·s/rad (repeatable)");
  CLI::Option* force = add_force_options(app, s.forces);
  app.add_option(
         "--locator-tolerance", s.locator_tolerance,
         "how far outside its hull a locator's foot may lie, as a fraction of the hull's size")
      ->check(non_negative());
  return force;
}

const char* const kMjcfOutHelp =
    "also the rig as a MuJoCo model of its own (checked by loading it in MuJoCo): its muscles as "
    "actuators (sinew's, one per strand, ctrl: the activation, the joint wraps as wrapping "
    "cylinders; an MJCF import's own <muscle>s over the model's tendons, sites and wrapping geoms, "
    "ctrl: the excitation), the armature, damping, springs and near-hard limits simulate uses, a "
    "time step of 1 / (frame rate x substeps) (formats/rig.md, \"MJCF export\")";

// The MuJoCo export and the muscle placement the thesis and skeleton ways in share.
void add_build_options(CLI::App& app, Args& args, std::string& mjcf_out, RigBuildOptions& options) {
  args.files.output(app.add_option("--mjcf-out", mjcf_out, kMjcfOutHelp));
  app.add_option("--mjcf-tendons", args.mjcf_tendons,
                 "with --mjcf-out: 'wrapped' (the via-point model's joint wraps) or 'straight' "
                 "(simulate --model straight's tendons, which MuJoCo then reproduces exactly)")
      ->check(CLI::IsMember({"wrapped", "straight"}));
  app.add_flag("--couple-dip-pip", options.couple_dip_pip,
               "hold each DIP flexion at 2/3 of its PIP's (eq. 4.7)");
  app.add_option("--height", options.default_height,
                 "height of locators without a height= line, metres: the tendon runs this far "
                 "off the bone")
      ->check(non_negative());
}

// --end-effector of the skeleton and MJCF ways in: one name, one meaning.
CLI::Option* add_end_effectors(CLI::App& app, std::vector<std::string>& ends) {
  return app
      .add_option("--end-effector", ends,
                  "NAME[:SITE],...: where the end effectors go, one chain each in the order given "
                  "(repeatable). mjcf: on body NAME, at SITE (on it or a body welded to it), else "
                  "at its one site that no tendon uses (a fingertip site), else at its hull "
                  "vertex farthest from its joint; skeleton (one, no SITE): at the rest place of "
                  "joint or End Site NAME, on the body of the nearest joint from it to the root "
                  "that names a hull, its chain starting at the first joint below the root body")
      ->delimiter(',')
      ->check([](const std::string& end) {
        const std::size_t colon = end.find(':');
        return end.empty() || colon == 0 || colon + 1 == end.size()
                   ? "'" + end + "' is not NAME or NAME:SITE"
                   : "";
      });
}

// x, y, z, -x, -y, -z as skeleton_joints.h numbers them.
int axis_number(const std::string& axis) {
  const int number = axis.back() - 'x' + 1;
  return axis.front() == '-' ? -number : number;
}

}  // namespace

void Configure(CLI::App& app, Args& args) {
  FileRoles& files = args.files;
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print the help of every subcommand and exit");
  app.footer(
      "Three ways in: 'rig-import thesis' from the thesis's files, 'rig-import skeleton' from a "
      "skeleton file and the hulls of its skin, 'rig-import mjcf' from a MuJoCo model "
      "(formats/rig.md). 'rig-import SUBCOMMAND --help' lists each one's options.");
  CLI::App* thesis = app.add_subcommand(
      "thesis", "a rig from hull-gen's hulls and the thesis's .jnt, .mus and .end files");
  args.thesis_command = thesis;
  add_old_spelling(*thesis, "--default-force",
                   add_rig_settings(*thesis, args.thesis_settings, files));
  files.input(thesis->add_option("--hulls", args.thesis.hulls, kHullsHelp))->required();
  files.input(thesis->add_option("--joints", args.thesis.joints, "joint file (.jnt, appendix C)"))
      ->required();
  files.input(thesis->add_option("--muscles", args.thesis.muscles, kMusclesHelp))->required();
  files.input(thesis->add_option("--end", args.thesis.end,
                                 "end-effector file (.end, appendix C); also tells the root body"));
  add_input_unit(*thesis, args.input_unit);
  add_gone_spelling(*thesis, "--unit", why_unit_is_gone("--input-unit"));
  add_build_options(*thesis, args, args.thesis.mjcf_out, args.thesis.options);

  CLI::App* skeleton = app.add_subcommand(
      "skeleton", "a rig from a skeleton's rest pose (BVH, glTF, FBX) and the hulls of its skin");
  args.skeleton_command = skeleton;
  add_rig_settings(*skeleton, args.skeleton_settings, files);
  files
      .input(skeleton->add_option("skeleton", args.skeleton.skeleton,
                                  "the skeleton file (.bvh, .gltf, .glb, .fbx): its rest pose"))
      ->required();
  files.input(skeleton->add_option("--hulls", args.skeleton.hulls, kHullsHelp))->required();
  files.input(skeleton->add_option("--muscles", args.skeleton.muscles, kMusclesHelp));
  add_old_spelling(*skeleton, "--tip", add_end_effectors(*skeleton, args.skeleton_end_effectors));
  skeleton
      ->add_option("--joint-type", args.joint_type,
                   "the type of every joint (formats/jnt.md): revjnt, sphjnt, fixjnt or d6jnt")
      ->check(CLI::IsMember({"revjnt", "sphjnt", "fixjnt", "d6jnt"}));
  const auto axes = CLI::IsMember({"x", "y", "z", "-x", "-y", "-z"});
  skeleton
      ->add_option("--flexion-axis", args.flexion_axis,
                   "the skeleton joints' axis (x, y, z, -x, -y, -z) that flexes: sinew's flexion "
                   "axis, the joint frame's z (positive flexion curls the finger palmar)")
      ->check(axes);
  skeleton
      ->add_option("--abduction-axis", args.abduction_axis,
                   "the skeleton joints' axis that abducts: the joint frame's y")
      ->check(axes);
  add_input_unit(*skeleton, args.input_unit);
  add_build_options(*skeleton, args, args.skeleton.mjcf_out, args.skeleton.options);

  CLI::App* mjcf = app.add_subcommand(
      "mjcf", "a rig from a MuJoCo model (MJCF): its bodies, joints and muscles");
  add_rig_settings(*mjcf, args.mjcf_settings, files);
  files.input(mjcf->add_option("model", args.mjcf.model, "the MuJoCo model (.xml)"))->required();
  add_hull_options(*mjcf, args.mjcf.options.hull.density, args.max_vertices);
  mjcf->add_option(
          "--inertia", args.inertia,
          "mass properties from the meshes' hulls at --density, or the model's own inertials")
      ->check(CLI::IsMember({"mesh", "model"}));
  mjcf->add_option("--wrap-pose", args.wrap_pose,
                   "pose at which a tendon's contact points with wrapping geoms become via points: "
                   "rest (qpos0) or mid "
                   "(every limited joint at mid-range)")
      ->check(CLI::IsMember({"rest", "mid"}));
  mjcf->add_option("--fingers", args.mjcf.options.fingers,
                   "BODY,BODY...: keep only the fingers holding these bodies (and the base); the "
                   "muscles over the others "
                   "are left out (default: every finger)")
      ->delimiter(',');
  add_end_effectors(*mjcf, args.end_effectors);
  mjcf->add_flag("--contacts", args.mjcf.options.contacts,
                 "keep the model's contact geoms (contype or conaffinity set: MyoHand's skin, a "
                 "table), for simulate's contacts");
  mjcf->add_option("--object", args.mjcf.options.object,
                   "BODY: the free body a grasp holds (a scene with the hand and an object, as "
                   "MyoSuite's myohand_object.xml), with its contact geoms; implies --contacts");
  files.output(add_report(*mjcf, args.mjcf.report));
  files.output(mjcf->add_option("--mjcf-out", args.mjcf.mjcf_out, kMjcfOutHelp));
  mjcf->add_option("--joint-dynamics", args.joint_dynamics,
                   "the joints' damping and springs: sinew (--damping, --stiffness and the "
                   "finger defaults) or model (each joint's own damping and stiffness in the MJCF: "
                   "MyoHand as shipped, with simulate --armature of its armature)")
      ->check(CLI::IsMember({"sinew", "model"}))
      ->default_str("sinew");
  add_frame_rate(*mjcf, args.mjcf.mjcf_physics.frame_rate);
  add_substeps(*mjcf, args.mjcf.mjcf_physics.substeps);
  files
      .input(mjcf->add_option(
          "--tendon-check", args.mjcf.tendon_check,
          "a joint-angle table (.mot, MuJoCo joint names, radians) over which --report "
          "compares each muscle's "
          "length with MuJoCo's own tendon's"))
      ->needs("--report");
}

namespace {

std::string rig_name(const RigSettings& s) {
  const std::string stem = std::filesystem::path(s.output).stem().string();
  return !s.name.empty() ? s.name : s.output != "-" && !stem.empty() ? stem : "rig";
}

std::optional<std::vector<std::string>> kinematic_bodies(const RigSettings& s) {
  if (s.kinematic.empty()) return std::nullopt;
  return s.kinematic == std::vector<std::string>{"none"} ? std::vector<std::string>{} : s.kinematic;
}

// The options' joint settings, in order (after the limits file's, which the import reads).
std::vector<JointSetting> joint_settings(const RigSettings& s) {
  std::vector<JointSetting> settings;
  using Kind = JointSetting::Kind;
  for (const std::string& text : s.joint_stiffness)
    settings.push_back(parse_joint_spring(Kind::Stiffness, text, {"--joint-stiffness", 0}));
  for (const std::string& text : s.joint_damping)
    settings.push_back(parse_joint_spring(Kind::Damping, text, {"--joint-damping", 0}));
  for (const std::string& text : s.joint_limits)
    settings.push_back(parse_joint_limit(text, {"--limit", 0}));
  return settings;
}

// The settings both ways in share, into their options (RigBuildOptions, MjcfRigOptions).
template <class Options>
void set_rig_settings(const RigSettings& s, Options& o) {
  o.name = rig_name(s);
  o.root = s.root;
  o.kinematic = kinematic_bodies(s);
  o.damping = s.damping;
  o.joint_settings = joint_settings(s);
  for (const auto& [name, newtons] : each_muscle(s.forces.forces))
    o.forces.push_back({name, newtons, {"--force", 0}});
  o.force_scale = every_muscle(s.forces.force_scales).value_or(1);
  o.force_scales = each_muscle(s.forces.force_scales);
  o.force_scales_source = {"--force-scale", 0};
  o.locator_tolerance = s.locator_tolerance;
}

// The same for the thesis and skeleton ways in (RigBuildOptions), with the every-joint
// stiffness and the every-muscle force where given.
void set_build_settings(const RigSettings& s, RigBuildOptions& o) {
  set_rig_settings(s, o);
  if (s.stiffness) o.stiffness = *s.stiffness;
  o.default_force = every_muscle(s.forces.forces).value_or(o.default_force);
}

}  // namespace

ThesisImportRequest thesis_request(const Args& args) {
  const RigSettings& s = args.thesis_settings;
  ThesisImportRequest r = args.thesis;
  r.output = s.output;
  r.limits = s.limits;
  r.mjcf_joint_wraps = args.mjcf_tendons == "wrapped";
  set_build_settings(s, r.options);
  r.options.metres_per_unit = *metres_per_unit(args.input_unit.value_or("cm"));
  return r;
}

SkeletonImportRequest skeleton_request(const Args& args) {
  const RigSettings& s = args.skeleton_settings;
  SkeletonImportRequest r = args.skeleton;
  r.output = s.output;
  r.limits = s.limits;
  r.unit = args.input_unit.value_or("");
  r.mjcf_joint_wraps = args.mjcf_tendons == "wrapped";
  const std::vector<std::string>& ends = args.skeleton_end_effectors;
  if (ends.size() > 1 || (ends.size() == 1 && ends[0].find(':') != std::string::npos))
    throw UsageError(
        "--end-effector: rig-import skeleton places one end effector, at a joint "
        "(no :SITE)");
  if (!ends.empty()) r.joints.tip = ends[0];
  r.joints.type = *joint_type_from_name(args.joint_type);
  r.joints.flexion_axis = axis_number(args.flexion_axis);
  r.joints.abduction_axis = axis_number(args.abduction_axis);
  set_build_settings(s, r.options);
  return r;
}

MjcfImportRequest mjcf_request(const Args& args) {
  const RigSettings& s = args.mjcf_settings;
  MjcfImportRequest r = args.mjcf;
  r.output = s.output;
  r.limits = s.limits;
  r.wrap_reference = args.wrap_pose == "rest" ? WrapReference::Rest : WrapReference::MidRange;
  MjcfRigOptions& o = r.options;
  set_rig_settings(s, o);
  o.inertia =
      args.inertia == "model" ? MjcfRigOptions::Inertia::Model : MjcfRigOptions::Inertia::Mesh;
  o.hull.max_vertices = args.max_vertices.value_or(0);
  o.model_joint_dynamics = args.joint_dynamics == "model";
  o.stiffness = s.stiffness;
  o.force = every_muscle(s.forces.forces);
  for (const std::string& end : args.end_effectors) {
    const std::size_t colon = end.find(':');
    o.end_effectors.push_back(
        {end.substr(0, colon), colon == std::string::npos ? "" : end.substr(colon + 1)});
  }
  return r;
}

}  // namespace sinew::rig_import_command
