#include "lib/training/teacher.h"

#include <algorithm>

#include "lib/control/inverse_kinematics.h"
#include "lib/core/error.h"
#include "lib/core/random.h"
#include "lib/motion/rig_motion.h"

namespace sinew {
namespace {

// Per network, its samples: what it read and what the tracker gave its muscles.
struct Samples {
  std::vector<std::vector<Eigen::VectorXd>> inputs, targets;  // [part][sample]
};

// Drives the muscles with `student` (or with the tracker where there is none) and records,
// every frame, each network's inputs beside the tracker's activations for that state.
class LabellingSource final : public ActivationSource {
 public:
  LabellingSource(const Controller& controller, MuscleTracker& tracker,
                  ControllerActivations& reader, bool student_drives, Samples& samples,
                  double noise = 0, std::uint64_t seed = 1)
      : controller_(controller),
        tracker_(tracker),
        reader_(reader),
        student_drives_(student_drives),
        samples_(samples),
        noise_(noise),
        random_(seed) {}
  void start(PhysicsWorld& world, const MuscleDrive& drive) override {
    tracker_.start(world, drive);
    reader_.start(world, drive);
  }
  void activations(int frame, double time, const std::vector<Eigen::Isometry3d>& X_WB,
                   Eigen::VectorXd& a) override {
    Eigen::VectorXd label = Eigen::VectorXd::Zero(a.size()), student = label;
    tracker_.activations(frame, time, X_WB, label);
    reader_.activations(frame, time, X_WB, student);
    for (std::size_t p = 0; p < reader_.inputs().size(); ++p) {
      samples_.inputs[p].push_back(reader_.inputs()[p]);
      samples_.targets[p].push_back(target(p, label));
    }
    a = student_drives_ ? student : label;
    if (noise_ > 0) {
      for (Eigen::Index m = 0; m < a.size(); ++m)
        a[m] = std::clamp(a[m] + noise_ * random_.normal(), 0.0, 1.0);
    }
  }

 private:
  // What part p's outputs should have been: the tracker's activations of its muscles, or its
  // accelerations of the part's coordinates as outputs in (0, 1) (controller.h), those past
  // the range held at its ends.
  Eigen::VectorXd target(std::size_t p, const Eigen::VectorXd& label) const {
    const ControllerPart& part = controller_.parts[p];
    const bool accelerations = part.output == ControllerOutput::Accelerations;
    const std::vector<int>& from =
        accelerations ? reader_.part_coordinates()[p] : reader_.part_muscles()[p];
    Eigen::VectorXd target(static_cast<Eigen::Index>(from.size()));
    for (std::size_t i = 0; i < from.size(); ++i) {
      target[static_cast<Eigen::Index>(i)] =
          accelerations ? std::clamp(0.5 + tracker_.desired_accelerations()[from[i]] /
                                               (2 * part.acceleration_range),
                                     0.0, 1.0)
                        : label[from[i]];
    }
    return target;
  }

  const Controller& controller_;
  MuscleTracker& tracker_;
  ControllerActivations& reader_;
  bool student_drives_;
  Samples& samples_;
  double noise_;
  Random random_;
};

}  // namespace

Teaching teach_controller(TrainingProblem& problem, const TeacherSettings& settings) {
  Controller controller = problem.controller();
  for (const ControllerPart& part : controller.parts) {
    if (part.input.recurrent)
      throw Error(
          "the teacher fits feed-forward networks: a recurrent one learns by evolution only");
  }
  const Rig& rig = problem.rig();
  // Small random genes, so that the hidden neurons start apart.
  Random random(settings.seed);
  std::vector<double> genes(static_cast<std::size_t>(controller.gene_count()));
  for (double& gene : genes) gene = settings.init_range * (2 * random.uniform() - 1);
  controller.set_genes(genes);

  // The tracker of each clip: its captured coordinates, fitted onto the rig.
  std::vector<std::vector<SmoothingSpline>> curves;
  std::vector<double> frame_times;
  for (int c = 0; c < problem.clip_count(); ++c) {
    const Motion& clip = problem.clip(c);
    const double frame_time = 1 / problem.options().physics.rate();
    const std::vector<IkFrame>& shared = problem.features(c).fit;
    const std::vector<IkFrame> fit =
        !shared.empty() ? shared
                        : fit_rig_to_capture(rig, clip, end_effector_chains(rig),
                                             "the training clip", problem.base_poses(c));
    curves.push_back(captured_coordinate_curves(rig, fit, frame_time, settings.tracker.cutoff_hz));
    frame_times.push_back(frame_time);
  }
  Samples samples;
  samples.inputs.resize(controller.parts.size());
  samples.targets.resize(controller.parts.size());
  Teaching teaching;
  for (int round = 0; round <= settings.rounds; ++round) {
    TeachingRound record;
    for (int c = 0; c < problem.clip_count(); ++c) {
      for (int rollout = 0; rollout < (round > 0 ? settings.rollouts : 1); ++rollout) {
        ControllerActivations reader(controller, problem.features(c), rig,
                                     problem.options().drive.model);
        MuscleTracker tracker(rig, curves[c], frame_times[c], problem.options().drive.model,
                              settings.tracker);
        const std::uint64_t seed =
            settings.seed +
            7919 * static_cast<std::uint64_t>(
                       (round * problem.clip_count() + c) * settings.rollouts + rollout);
        LabellingSource source(controller, tracker, reader, round > 0, samples,
                               rollout > 0 ? settings.noise : 0.0, seed);
        record.blown_up += problem.run(source, c, 0).blew_up;
      }
    }
    double loss = 0;
    for (std::size_t p = 0; p < controller.parts.size(); ++p) {
      loss += fit_network(controller.parts[p].network, samples.inputs[p], samples.targets[p],
                          controller.threshold_genes, settings.fit)
                  .final_loss;
    }
    record.samples = static_cast<int>(samples.inputs.front().size());
    record.loss = loss / static_cast<double>(controller.parts.size());
    teaching.rounds.push_back(record);
  }
  teaching.genes = controller.genes();
  return teaching;
}

}  // namespace sinew
