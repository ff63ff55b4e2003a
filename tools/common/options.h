#pragma once
// The option vocabulary every sinew tool shares, declared once: a name means one thing in every
// tool, with one help text, its choices from the library's own name tables, and "not given"
// as an empty std::optional rather than a magic 0. A test (tests/options_vocabulary.py)
// runs every tool's --help and fails where one name has two help texts.
//
// Outputs are named for what they write (--report, --bvh, --gltf, --plot, --log, --tip-path,
// --tracking-plot), with -out where that name is also what a tool reads (--activations and
// --activations-out, --object-motion and --object-out, --from-best and --best-out, MJCF
// --mjcf-out, meshes --mesh-out, joint-coordinate tables --coordinates-out). Frames count from
// 1. A motion's frame of reference is --pose-space; an end effector is --end-effector.
//
// Old spellings stay for one release as hidden aliases that warn (add_old_spelling); one that
// meant two things (--unit) is gone, with a message saying what to give (add_gone_spelling).

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "lib/control/input_model.h"
#include "lib/control/muscle_tracker.h"
#include "lib/control/start_pose.h"
#include "lib/muscle/muscle_drive.h"
#include "lib/muscle/muscle_forces.h"
#include "lib/simulation/base_motion.h"

namespace sinew {

// A muscle force or force scale as the options give it: every muscle's (name empty), or one's.
struct MuscleValue {
  std::string muscle;  // empty: every muscle
  double value = 0;
};

// Checks of numeric options, in place of CLI11's (which let "nan" through and print DBL_MAX in
// their messages): a finite number ≥ 0, > 0 or within [low, high]; a whole number within
// [low, high] (to the int's largest where `high` is not given). The messages say the bounds as
// a person writes them: "'0' is not a whole number from 1 to 1000".
CLI::Validator finite();
CLI::Validator non_negative();
CLI::Validator positive();
CLI::Validator within(double low, double high);
CLI::Validator whole_within(long long low, long long high = std::numeric_limits<int>::max());

// --input-unit m|cm|mm: the length unit of the inputs' numbers (empty: each format's own).
CLI::Option* add_input_unit(CLI::App& app, std::optional<std::string>& unit);
// Why --unit is gone, for add_gone_spelling, naming what to give instead: --input-unit in the
// tools reading lengths (hull-gen, rig-import, mocap-to-vectors), --output-unit in the one
// writing them (simulate).
std::string why_unit_is_gone(const std::string& instead);
// --output-unit m|cm|mm of the vector chains written.
CLI::Option* add_output_unit(CLI::App& app, std::string& unit);
// --frame-rate: frames per second of the motion made (empty: the input's).
CLI::Option* add_frame_rate(CLI::App& app, std::optional<double>& rate);
// --muscle-model via-point|straight|wrapped|thesis.
CLI::Option* add_muscle_model(CLI::App& app, MuscleModel& model);
// --force F or NAME=F (repeatable): the muscles' force magnitude, newtons; --force-scale K or
// NAME=K (repeatable): factors on the muscles' forces.
struct ForceOptions {
  std::vector<MuscleValue> forces, force_scales;
};
// Declares both; returns --force (an old spelling may name it).
CLI::Option* add_force_options(CLI::App& app, ForceOptions& options);
// Into a replay's drive: the every-muscle values and the per-muscle ones, each naming its option.
void set_drive_forces(const ForceOptions& options, MuscleDriveSettings& drive);
// --base first-frame|rig-rest and --start captured|rest: how a replay of a motion moves the
// kinematic base and where it starts.
void add_base_and_start(CLI::App& app, BaseReference& base, StartPose& start);
// --substeps: physics steps per frame.
CLI::Option* add_substeps(CLI::App& app, int& substeps);
CLI::Option* add_constraints(CLI::App& app, Constraints& constraints);
// --pose-space root-frame|root-vector|global|auto: the frame poses are measured in (the inputs
// and objective of a training, a comparison); empty: auto.
CLI::Option* add_pose_space(CLI::App& app, std::optional<PoseSpace>& space);
// --seed: the random seed.
CLI::Option* add_seed(CLI::App& app, std::uint64_t& seed);
// -q,--quiet: no progress line, no summary.
CLI::Option* add_quiet(CLI::App& app, bool& quiet);
// --chain J1,J2,... (repeatable): the joints of one chain, root first.
CLI::Option* add_chains(CLI::App& app, std::vector<std::vector<std::string>>& chains);
// --density kg/m³ and --max-vertices N of the bones' hulls (empty: no limit).
void add_hull_options(CLI::App& app, double& density, std::optional<int>& max_vertices);
// --report FILE and --plot FILE: the run's text report and its SVG plot.
CLI::Option* add_report(CLI::App& app, std::string& path);
CLI::Option* add_plot(CLI::App& app, std::string& path);

// --track-kp, --track-kd, --track-weight, --track-cutoff: the tracker's settings (simulate
// --track, train-controller --teacher).
void add_tracker_options(CLI::App& app, TrackerSettings& tracker);
// The tracker's terms for a grasp's object (simulate --object-motion): --contact-term and
// --grip-squeeze.
void add_grip_options(CLI::App& app, TrackerSettings& tracker);

// `old` (e.g. "--fps") as a hidden alias of the tool's option `current`, for one release:
// it sets the same value, and warns on standard error that it is going.
void add_old_spelling(CLI::App& app, const std::string& old, CLI::Option* current);
// `old`, a spelling that is gone, as a hidden option whose use is a usage error saying why and
// what to give instead (--unit: --input-unit or --output-unit).
void add_gone_spelling(CLI::App& app, const std::string& old, const std::string& why);
// The same of a flag `old` that meant `current` given `value` (--local: --pose-space auto).
void add_old_flag(CLI::App& app, const std::string& old, CLI::Option* current,
                  const std::string& value);

// The value given for every muscle (the last such, empty where none), and those given per muscle.
std::optional<double> every_muscle(const std::vector<MuscleValue>& values);
std::vector<std::pair<std::string, double>> each_muscle(const std::vector<MuscleValue>& values);

}  // namespace sinew
