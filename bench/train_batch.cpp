// bench-train_batch: training past one finger, on the real hand. The MyoHand batch's networks
// (samples/myohand: a network per finger on its three training clips, by the batch's
// TRAIN_OPTIONS: taught by the tracker, 6 DAgger rounds of 8 rollouts, then 32 generations of
// evolution from σ0 0.05; joint coordinates in, accelerations out; one finger after the other,
// each on one thread as the batch trains them side by side) and the whole hand's (the hand
// rig's five fingers, a network each, taught and tuned together on each finger's first training
// clip as whole-hand chains), each timed against the same number of bare physics steps of its
// rigs in the same run: the evolution's evaluations and the teacher's replays (the tracker's,
// one per clip, and the student's rollouts). Reads the batch's rigs and chains (`make -C
// samples/myohand training-inputs`, which scripts/bench runs where `make realdata` has fetched
// the hand); without them it says so and stops.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/train.h"
#include "bench/ratio.h"
#include "bench/training_timing.h"
#include "formats/motion_input.h"
#include "formats/rig_file.h"

using namespace sinew;
using namespace sinew::bench;

namespace {

struct Finger {
  const char* name;
  std::vector<const char*> clips;  // samples/myohand/Makefile's train_<finger>
};

const std::vector<Finger> kFingers = {
    {"index", {"cylindersmall_inspect1", "cylindersmall_lift", "alarmclock_see1"}},
    {"middle", {"spheresmall_pass1", "spheresmall_inspect1", "mug_drink3"}},
    {"ring", {"pyramidmedium_pass1", "cubelarge_pass1", "watch_pass1"}},
    {"little", {"watch_pass1", "spheresmall_lift", "airplane_lift"}},
    {"thumb", {"train_play1", "stapler_staple1", "stapler_staple2"}},
};

// The batch's TRAIN_OPTIONS (samples/myohand/Makefile) and its BASE.
TrainingSpec batch_spec() {
  TrainingSpec spec;
  spec.design.input.kind = InputKind::JointCoordinates;
  spec.design.input.relative_window = true;
  spec.design.input.velocity_feedback = true;
  spec.design.input.spacing = 1;
  spec.design.input.lead = 1;
  spec.design.hidden = {};
  spec.design.output = ControllerOutput::Accelerations;
  spec.design.threshold_genes = true;
  spec.standardize_inputs = false;  // --input-scaling none
  spec.options.base = BaseReference::RigRest;
  return spec;
}

Motion read_chains(const std::string& path) {
  return read_motion_as_vectors(path, MotionConversion()).motion;
}

// A training timed beside its bare physics steps.
struct Timed {
  double seconds = 0, teaching = 0, bare = 0;
  long long evaluations = 0, steps = 0;
};

Timed timed_training(const Rig& rig, const std::vector<Motion>& clips, int generations,
                     int threads) {
  Training training = prepare_training(rig, clips, batch_spec(), threads);
  const TeacherSettings teacher = batch_teacher();
  Timed timed;
  const Trained run = teach_and_tune(training, 1, generations, threads, timed.seconds, teacher);
  timed.teaching = timed.seconds - run.seconds;
  timed.evaluations = run.evaluations;
  // Each evaluation replays every clip, as does the tracker once and each student rollout.
  const long long replays = run.evaluations + 1 + teacher.rounds * teacher.rollouts;
  timed.steps = replays * training.problem->steps_per_evaluation();
  timed.bare = bare_steps_seconds(rig, training.problem->options().physics, timed.steps, threads);
  return timed;
}

// Its row, and its ratio line (`target`: issue 29's).
void print_row(const std::string& name, const Timed& t, const char* target) {
  std::printf("  %-28s %9.1f s %9.1f s %9lld %12lld %9.1f s %8.2f\n", name.c_str(), t.seconds,
              t.teaching, t.evaluations, t.steps, t.bare, t.seconds / t.bare);
  print_ratio("training / bare physics, MyoHand " + name, t.seconds / t.bare, "×",
              "the same number of bare physics steps of its rig", target);
}

}  // namespace

int main() {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const char* data = std::getenv("SINEW_DATA");
  const char* home = std::getenv("HOME");
  const std::filesystem::path batch =
      std::filesystem::path(
          data ? data : std::string(home ? home : ".") + "/.cache/sinew/myosuite-2.12.2") /
      "batch";
  const std::filesystem::path hand_rig = batch / "rigs" / "hand.rig";
  if (!std::filesystem::exists(hand_rig)) {
    std::printf(
        "skipped: no MyoHand batch inputs in %s (make realdata, then make -C samples/myohand "
        "training-inputs)\n",
        batch.c_str());
    return 0;
  }
  const int threads = 1, generations = 32;
  std::printf(
      "the MyoHand batch's training (samples/myohand TRAIN_OPTIONS: taught by the tracker, then "
      "%d generations; %d thread, as the batch trains each network), against the same number of "
      "bare physics steps of each rig\n",
      generations, threads);
  std::printf("  %-28s %11s %11s %9s %12s %11s %8s\n", "training", "wall", "teaching", "evals",
              "steps", "bare", "ratio");
  Timed all;
  for (const Finger& finger : kFingers) {
    const Rig rig = read_rig_file((batch / "rigs" / (std::string(finger.name) + ".rig")).string());
    std::vector<Motion> clips;
    for (const char* clip : finger.clips)
      clips.push_back(read_chains((batch / finger.name / (std::string(clip) + ".vec")).string()));
    const Timed t = timed_training(rig, clips, generations, threads);
    print_row(std::string(finger.name) + ", 3 clips, " + std::to_string(generations) + " gen.", t,
              "<= 1.3");
    all.seconds += t.seconds;
    all.teaching += t.teaching;
    all.bare += t.bare;
    all.evaluations += t.evaluations;
    all.steps += t.steps;
  }
  print_row("the batch's five networks", all, "");

  const Rig hand = read_rig_file(hand_rig.string());
  std::vector<Motion> hand_clips;
  for (const Finger& finger : kFingers)
    hand_clips.push_back(
        read_chains((batch / "hand" / (std::string(finger.clips[0]) + ".vec")).string()));
  print_row("whole hand, 5 clips, " + std::to_string(generations) + " gen.",
            timed_training(hand, hand_clips, generations, threads), "<= 1.6");
  return 0;
}
