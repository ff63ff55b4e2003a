#include "app/train.h"

#include "app/source_errors.h"
#include "formats/controller_summary.h"
#include "formats/file_lock.h"
#include "formats/fitness_log.h"
#include "formats/gao.h"
#include "formats/gas.h"
#include "formats/mot.h"
#include "formats/muscle_table.h"
#include "formats/net.h"
#include "formats/numbers.h"
#include "formats/rig_file.h"
#include "formats/vec.h"
#include "lib/control/capture_check.h"
#include "lib/control/input_scaling.h"
#include "lib/evolution/parallel_evaluation.h"
#include "lib/muscle/muscle_actuation.h"
#include "lib/simulation/base_motion.h"
#include "lib/training/constant_baseline.h"

namespace sinew {

Training prepare_training(const Rig& rig, std::vector<Motion> clips, const TrainingSpec& spec,
                          int threads) {
  ControllerDesign design = spec.design;
  design.input.space = spec.pose_space ? *spec.pose_space : supported_pose_space(clips);
  Training training{design_controller(rig, chain_vector_counts(clips), design), nullptr};
  // Each clip's features once (and its fit onto the rig, where they read joint coordinates),
  // shared by the standardisation, the problem and the teacher.
  std::vector<ControllerFeatures> features;
  for (const Motion& clip : clips) {
    features.push_back(controller_features(training.controller, clip, rig,
                                           replay_base_poses(rig, clip, spec.options.base)));
  }
  if (spec.standardize_inputs) standardize_inputs(training.controller, features);
  TrainingOptions options = spec.options;
  options.objective.space = design.input.space;
  training.problem = std::make_unique<TrainingProblem>(rig, training.controller, std::move(clips),
                                                       options, threads, std::move(features));
  return training;
}

namespace {

Evaluator problem_evaluator(TrainingProblem& problem) {
  return [&problem](const std::vector<double>& genes, int worker) {
    return problem.evaluate(genes, worker);
  };
}

}  // namespace

ExitReason run_training(
    Training& training, Evolution& evolution, const ExitCriteria& exit, int threads,
    const std::function<void(const EvolutionState&, const GenerationReport&)>& after_generation,
    const GenerationEvaluator& evaluate_all) {
  const Evaluator evaluate = problem_evaluator(*training.problem);
  return evolution.run(
      exit,
      [&](std::vector<Individual>& population) {
        return evaluate_all ? evaluate_all(population, evaluate, threads)
                            : evaluate_population(population, evaluate, threads);
      },
      after_generation ? after_generation : [](const EvolutionState&, const GenerationReport&) {});
}

namespace {

// A saved chromosome (or population) of `genes` genes for a controller of `gene_count`.
void check_gene_count(const std::string& path, std::size_t genes, int gene_count) {
  if (genes == static_cast<std::size_t>(gene_count)) return;
  throw Error({path, 0}, "its chromosomes have " + std::to_string(genes) +
                             " genes, the controller " + std::to_string(gene_count) +
                             ": give the rig, motions and network options it was trained with");
}

// Fresh settings, or the saved run to continue.
Evolution start_evolution(const TrainRequest& request, int gene_count,
                          const std::vector<double>& taught,
                          const std::vector<std::string>& term_names) {
  if (request.resume.empty()) {
    EvolutionSettings settings = request.evolution;
    settings.initial_genes = taught;
    return Evolution(settings, gene_count);
  }
  GaoFile saved = read_gao_file(request.resume);
  check_gene_count(request.resume, static_cast<std::size_t>(saved.state.gene_count), gene_count);
  if (!saved.term_names.empty() && saved.term_names != term_names) {
    throw Error({request.resume, 0}, "its TERM NAMES are not this objective's");
  }
  saved.state.settings.initial_genes = taught;
  return Evolution(std::move(saved.state));
}

// The best constant activations on the clips, as a two-row activation table over the first clip.
std::string baseline_table(const Rig& rig, const TrainingProblem& problem,
                           const ConstantBaseline& baseline) {
  const Motion& clip = problem.clip(0);
  const double frame_time = 1 / problem.options().physics.rate();
  const std::vector<double> times = {
      0, frame_time * static_cast<double>(std::max<std::size_t>(clip.frames.size(), 2) - 1)};
  return format_mot(muscle_table(rig, times, {baseline.activations, baseline.activations},
                                 MuscleTableKind::Activation),
                    rig.name + "_constant_activations");
}

// The evaluations of a run whose simulation blew up on a clip: every one is an Error (the
// network written would be no better than any other), most of them a warning.
class BlowUps {
 public:
  // The individuals the generation just evaluated made (not the elites it kept).
  void count(const EvolutionState& state) {
    for (const Individual& individual : state.population) {
      if (individual.generation != state.epoch) continue;
      ++evaluations_;
      const Evaluation& evaluation = individual.evaluation;
      if (evaluation.failed_part < 0) continue;
      if (blown_up_++ == 0) first_ = evaluation;
    }
  }
  std::optional<std::string> check(const std::vector<std::string>& clips) const {
    if (blown_up_ == 0) return std::nullopt;
    const std::string& clip = clips.at(static_cast<std::size_t>(first_.failed_part));
    const std::string counted =
        std::to_string(blown_up_) + " of " + std::to_string(evaluations_) + " evaluations blew up";
    if (blown_up_ == evaluations_)
      throw Error({clip, 0},
                  "every evaluation's simulation blew up (" + counted +
                      "), so no network is better than another; the first: " + first_.failure);
    if (2 * blown_up_ <= evaluations_) return std::nullopt;
    return clip + ": warning: " + counted + " (" + std::to_string(100 * blown_up_ / evaluations_) +
           "%); the first: " + first_.failure;
  }

 private:
  long long evaluations_ = 0, blown_up_ = 0;
  Evaluation first_;
};

std::string summary_of(const EvolutionState& state, ExitReason reason,
                       const std::vector<std::string>& term_names,
                       const std::optional<ConstantBaseline>& baseline) {
  const std::vector<double>& terms = state.best->evaluation.terms;
  std::string text = "generation " + std::to_string(state.epoch) + ": best fitness " +
                     format_double(state.best->fitness()) + " (";
  for (std::size_t t = 0; t < terms.size(); ++t)
    text += (t ? ", " : "") + term_names[t] + " " + format_double(terms[t]);
  text += "); stopped because " + exit_reason_text(reason) + "\n";
  if (baseline)
    text += "the best constant activations have fitness " +
            format_double(baseline->evaluation.fitness) + "\n";
  return text;
}

}  // namespace

TrainResult train_controller(const TrainRequest& request) {
  std::optional<FileLock> population_lock;
  if (!request.population_file.empty() && !request.print_architecture && !request.serve)
    population_lock.emplace(
        request.population_file);  // the writer's: a serving process writes none
  const Rig rig = read_rig_file(request.rig);
  if (request.spec.options.drive.model == MuscleModel::Native) {
    with_source(request.rig, [&] { check_model_muscles(rig); });
    check_native_drive(request.spec.options.drive, false);
  }
  TrainResult result;
  std::vector<Motion> clips;
  for (const std::string& path : request.motions) {
    VecFile file = read_vec_file(path);
    result.warnings.insert(result.warnings.end(), file.warnings.begin(), file.warnings.end());
    for (const std::string& warning : with_source(path, [&] {
           return check_capture_on_rig(rig, file.motion, request.spec.options.start, path,
                                       kFitHint);
         })) {
      result.warnings.push_back(warning);
    }
    clips.push_back(std::move(file.motion));
  }
  const int threads = thread_count(request.threads);
  if (request.print_architecture) {
    // Laid out as the training would lay it out, without building its worlds.
    ControllerDesign design = request.spec.design;
    design.input.space =
        request.spec.pose_space ? *request.spec.pose_space : supported_pose_space(clips);
    result.architecture =
        format_architecture(design_controller(rig, chain_vector_counts(clips), design));
    return result;
  }
  // The rig must make a world: MuJoCo's refusal names the rig, not the clips (prepare_training's
  // errors are the clips').
  with_source(request.rig, [&] {
    make_physics_world(
        rig, physics_for_model(request.spec.options.physics, request.spec.options.drive.model));
  });
  Training training = with_source(
      request.motions.front(), [&] { return prepare_training(rig, clips, request.spec, threads); });
  TrainingProblem& problem = *training.problem;
  if (request.serve) {  // a process that only evaluates (mpirun): the same problem, no outputs
    request.serve(problem_evaluator(problem), threads);
    return result;
  }
  if (!request.from_best.empty()) {
    const GasFile saved = read_gas_file(request.from_best);
    check_gene_count(request.from_best, saved.chromosome.genes.size(), problem.gene_count());
    Controller best = training.controller;
    best.set_genes(saved.chromosome.genes);
    result.files.push_back({request.output, format_net(best)});
    result.summary = "the network of " + request.from_best + "'s chromosome (fitness " +
                     format_double(saved.chromosome.fitness()) + "), nothing trained\n";
    return result;
  }
  const std::vector<std::string> term_names = objective_term_names();
  std::optional<Teaching> teaching;
  if (request.teacher) {
    TeacherSettings teacher = *request.teacher;
    teacher.seed = request.evolution.seed;
    teaching =
        with_source(request.motions.front(), [&] { return teach_controller(problem, teacher); });
  }
  Evolution evolution =
      start_evolution(request, problem.gene_count(),
                      teaching ? teaching->genes : std::vector<double>{}, term_names);
  BlowUps blow_ups;
  const ExitReason reason = run_training(
      training, evolution, request.exit, threads,
      [&](const EvolutionState& state, const GenerationReport& report) {
        blow_ups.count(state);
        if (!request.population_file.empty())
          write_file_atomically(request.population_file, format_gao(state, term_names));
        if (!request.log.empty())
          write_file_atomically(request.log, format_fitness_csv(state.history, term_names));
        if (request.on_generation) request.on_generation(state, report);
      },
      request.evaluate_generation);

  const EvolutionState& state = evolution.state();
  if (const std::optional<std::string> warning = blow_ups.check(request.motions))
    result.warnings.push_back(*warning);
  Controller best = training.controller;
  best.set_genes(state.best->genes);
  std::optional<ConstantBaseline> baseline;
  if (!request.baseline.empty()) {
    baseline = best_constant_activations(problem, request.baseline_generations, 16, threads);
  }
  result.files.push_back({request.output, format_net(best)});
  if (!request.plot.empty())
    result.files.push_back(
        {request.plot, format_fitness_plot(state.history, "fitness of " + rig.name)});
  if (!request.best_out.empty()) {
    result.files.push_back(
        {request.best_out, format_gas({state.settings.population, state.best->slot, *state.best})});
  }
  if (baseline) result.files.push_back({request.baseline, baseline_table(rig, problem, *baseline)});
  result.summary = summary_of(state, reason, term_names, baseline);
  if (teaching) {
    for (std::size_t r = 0; r < teaching->rounds.size(); ++r) {
      const TeachingRound& round = teaching->rounds[r];
      result.summary +=
          (r == 0 ? std::string("taught by the tracker: ")
                  : std::string("DAgger round ") + std::to_string(r) + ": ") +
          std::to_string(round.samples) + " samples, fit loss " + format_double(round.loss) +
          (round.blown_up ? ", " + std::to_string(round.blown_up) + " clips blew up" : "") + "\n";
    }
  }
  return result;
}

}  // namespace sinew
