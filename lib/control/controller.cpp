#include "lib/control/controller.h"

#include <algorithm>
#include <map>

#include "lib/control/inverse_kinematics.h"
#include "lib/control/muscle_tracker.h"
#include "lib/core/enum_names.h"
#include "lib/core/error.h"
#include "lib/core/frame_rate.h"
#include "lib/physics/physics_world.h"

namespace sinew {

namespace {

const EnumName<ControllerOutput> kControllerOutputs[] = {
    {ControllerOutput::Activations, "activations"},
    {ControllerOutput::Accelerations, "accelerations"}};

}  // namespace

std::string controller_output_name(ControllerOutput output) {
  return enum_name(kControllerOutputs, output);
}

bool parse_controller_output(const std::string& text, ControllerOutput& output) {
  return parse_enum_name(kControllerOutputs, text, output);
}

int Controller::gene_count() const {
  int count = 0;
  for (const ControllerPart& part : parts) count += part.network.gene_count(threshold_genes);
  return count;
}

void Controller::set_genes(const std::vector<double>& genes) {
  if (static_cast<int>(genes.size()) != gene_count()) {
    throw Error("the controller has " + std::to_string(gene_count()) + " genes, the chromosome " +
                std::to_string(genes.size()));
  }
  const double* next = genes.data();
  for (ControllerPart& part : parts) {
    part.network.set_genes(next, threshold_genes);
    next += part.network.gene_count(threshold_genes);
  }
}

std::vector<double> Controller::genes() const {
  std::vector<double> out;
  for (const ControllerPart& part : parts) {
    std::vector<double> genes = part.network.genes(threshold_genes);
    out.insert(out.end(), genes.begin(), genes.end());
  }
  return out;
}

namespace {

ControllerPart make_part(const Rig& rig, const std::vector<RigChain>& rig_chains,
                         std::vector<int> chains, std::vector<std::string> muscles,
                         const std::vector<int>& vectors, const ControllerDesign& design) {
  std::vector<std::string> coordinates;
  if (design.output == ControllerOutput::Accelerations ||
      design.input.kind == InputKind::JointCoordinates) {
    std::vector<RigChain> read;
    for (int c : chains) read.push_back(rig_chains[c]);
    const std::vector<JointCoordinate> all = joint_coordinates(rig);
    const std::vector<bool> moving = coordinates_moving(rig, all, read);
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (moving[i]) coordinates.push_back(coordinate_name(rig, all[i]));
    }
    if (coordinates.empty())
      throw Error("no joint of rig " + rig.name + " moves chain " + std::to_string(chains[0]));
  }
  const int outputs = static_cast<int>(
      design.output == ControllerOutput::Accelerations ? coordinates.size() : muscles.size());
  std::vector<int> part_vectors;
  for (int c : chains) part_vectors.push_back(vectors[c]);
  std::vector<int> sizes = {
      design.input.kind == InputKind::JointCoordinates
          ? input_count_per_frame(design.input, static_cast<int>(coordinates.size()), outputs)
          : input_count(design.input, part_vectors, outputs)};
  sizes.insert(sizes.end(), design.hidden.begin(), design.hidden.end());
  sizes.push_back(outputs);
  ControllerPart part;
  part.chains = std::move(chains);
  part.muscles = std::move(muscles);
  part.input = design.input;
  part.network = Network(sizes);
  part.output = design.output;
  part.coordinates = std::move(coordinates);
  if (design.output == ControllerOutput::Accelerations)
    part.acceleration_range = design.acceleration_range;
  return part;
}

}  // namespace

Controller design_controller(const Rig& rig, const std::vector<int>& vectors,
                             const ControllerDesign& design) {
  check_input_model(design.input);
  if (design.output == ControllerOutput::Accelerations && !(design.acceleration_range > 0))
    throw Error("--acceleration-range must be positive");
  const std::vector<RigChain> chains = rig_chains(rig);
  if (vectors.size() != chains.size()) {
    throw Error("the motion has " + std::to_string(vectors.size()) + " chain(s), rig " + rig.name +
                " " + std::to_string(chains.size()));
  }
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const int rig_vectors = static_cast<int>(chains[c].points.size()) - 1;
    if (vectors[c] != rig_vectors) {
      throw Error("chain " + std::to_string(c) + " of the motion has " +
                  std::to_string(vectors[c]) + " vectors, the rig's " +
                  std::to_string(rig_vectors) + " (" + chains[c].points.front().name + " to " +
                  chains[c].points.back().name + ")");
    }
  }
  Controller controller;
  controller.threshold_genes = design.threshold_genes;
  if (design.per_finger) {
    for (std::size_t c = 0; c < chains.size(); ++c) {
      std::vector<std::string> muscles;
      for (int m : chain_muscles(rig, chains[c])) muscles.push_back(rig.muscles[m].name);
      if (muscles.empty())
        throw Error("no muscle of rig " + rig.name + " moves chain " + std::to_string(c));
      controller.parts.push_back(
          make_part(rig, chains, {static_cast<int>(c)}, std::move(muscles), vectors, design));
    }
  } else {
    std::vector<int> all_chains;
    for (std::size_t c = 0; c < chains.size(); ++c) all_chains.push_back(static_cast<int>(c));
    std::vector<std::string> muscles;
    for (const Muscle& muscle : rig.muscles) muscles.push_back(muscle.name);
    if (muscles.empty()) throw Error("rig " + rig.name + " has no muscles");
    controller.parts.push_back(
        make_part(rig, chains, all_chains, std::move(muscles), vectors, design));
  }
  return controller;
}

namespace {

// The vector count of each chain the part reads, in `frame`.
std::vector<int> part_chain_vectors(const ControllerPart& part, const MotionFrame& frame) {
  std::vector<int> vectors;
  for (int c : part.chains) {
    if (c < 0 || c >= static_cast<int>(frame.chains.size())) {
      throw Error("the controller reads chain " + std::to_string(c) + ", the motion has " +
                  std::to_string(frame.chains.size()));
    }
    vectors.push_back(static_cast<int>(frame.chains[c].vectors.size()));
  }
  return vectors;
}

// The joint_positions() index of each coordinate named (coordinate_name), or an Error.
std::vector<int> coordinate_indices(const Rig& rig, const std::vector<std::string>& names) {
  std::vector<std::string> known;
  for (const JointCoordinate& c : joint_coordinates(rig)) known.push_back(coordinate_name(rig, c));
  std::vector<int> indices;
  for (const std::string& name : names) {
    const auto at = std::find(known.begin(), known.end(), name);
    if (at == known.end()) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw Error("the controller reads or gives joint coordinate " + name + ", which rig " +
                  rig.name + " lacks (its coordinates: " + (list.empty() ? "none" : list) + ")");
    }
    indices.push_back(static_cast<int>(at - known.begin()));
  }
  return indices;
}

void part_features(const ControllerPart& part, const std::vector<VectorChain>& chains,
                   double* out) {
  for (int c : part.chains) {
    chain_features(chains[c], part.input.kind, part.input.space, out);
    out += chain_feature_count(part.input.kind, static_cast<int>(chains[c].vectors.size()));
  }
}

}  // namespace

ControllerFeatures controller_features(const Controller& controller, const Motion& motion,
                                       const Rig& rig,
                                       const std::vector<Eigen::Isometry3d>& root_poses) {
  if (motion.frames.empty()) throw Error("the motion has no frames");
  ControllerFeatures features;
  features.frames = static_cast<int>(motion.frames.size());
  // Where a part reads joint coordinates: the capture's on the rig, smoothed as the tracker's.
  std::vector<SmoothingSpline> curves;
  const double frame_time = frame_time_or_default(motion.frame_time);
  for (const ControllerPart& part : controller.parts) {
    const std::vector<int> vectors = part_chain_vectors(part, motion.frames.front());
    const bool coordinates = part.input.kind == InputKind::JointCoordinates;
    int per_frame = static_cast<int>(part.coordinates.size());
    if (!coordinates) {
      per_frame = 0;
      for (int n : vectors) per_frame += chain_feature_count(part.input.kind, n);
    }
    const int expected = input_count_per_frame(part.input, per_frame, part.network.output_size());
    if (expected != part.network.input_size()) {
      throw Error("the network takes " + std::to_string(part.network.input_size()) +
                  " inputs, its input model gives " + std::to_string(expected) +
                  " for this motion's chains");
    }
    if (coordinates && curves.empty()) {
      features.fit =
          fit_rig_to_capture(rig, motion, end_effector_chains(rig), "the motion", root_poses);
      curves =
          captured_coordinate_curves(rig, features.fit, frame_time, TrackerSettings().cutoff_hz);
    }
    const std::vector<int> indices = coordinate_indices(rig, part.coordinates);
    std::vector<Eigen::VectorXd> frames;
    for (std::size_t f = 0; f < motion.frames.size(); ++f) {
      Eigen::VectorXd values(per_frame);
      if (coordinates) {
        for (std::size_t i = 0; i < indices.size(); ++i) {
          values[static_cast<Eigen::Index>(i)] = curves[static_cast<std::size_t>(indices[i])].value(
              static_cast<double>(f) * frame_time);
        }
      } else {
        part_features(part, motion.frames[f].chains, values.data());
      }
      frames.push_back(std::move(values));
    }
    features.captured.push_back(std::move(frames));
  }
  return features;
}

ControllerActivations::ControllerActivations(const Controller& controller,
                                             const ControllerFeatures& features, const Rig& rig,
                                             MuscleModel model)
    : controller_(controller),
      features_(features),
      coordinate_count_(joint_coordinates(rig).size()),
      pulls_(rig.muscles.size(), false) {
  for (std::size_t p = 0; p < controller.parts.size(); ++p) {
    const ControllerPart& part = controller.parts[p];
    const bool accelerations = part.output == ControllerOutput::Accelerations;
    if (p == 0) accelerations_ = accelerations;
    if (accelerations != accelerations_) {
      throw Error(
          "the controller's networks give activations and accelerations both: every one must "
          "give the same");
    }
    std::vector<int> muscles;
    for (const std::string& name : part.muscles) muscles.push_back(muscle_index(rig, name));
    for (int m : muscles) pulls_[static_cast<std::size_t>(m)] = true;
    muscles_.push_back(std::move(muscles));
    coordinates_.push_back(coordinate_indices(rig, part.coordinates));
    inputs_.emplace_back(Eigen::VectorXd::Zero(part.network.input_size()));
    outputs_.emplace_back(Eigen::VectorXd::Zero(part.network.output_size()));
    if (reads_simulated_pose(part.input) && chains_.empty()) chains_ = rig_chains(rig);
    const Eigen::Index per_frame = features.captured[p].front().size();
    simulated_.emplace_back(Eigen::VectorXd::Zero(per_frame));
    simulated_before_.emplace_back(Eigen::VectorXd::Zero(per_frame));
  }
  work_.resize(controller.parts.size());
  if (accelerations_) muscle_solver_.emplace(rig, model, default_torque_weight);
}

void ControllerActivations::start(PhysicsWorld& world, const MuscleDrive& drive) {
  world_ = &world;
  if (muscle_solver_) muscle_solver_->start(world, drive);
}

void ControllerActivations::activations(int frame, double time,
                                        const std::vector<Eigen::Isometry3d>& X_WB,
                                        Eigen::VectorXd& a) {
  std::vector<VectorChain> simulated;
  for (std::size_t p = 0; p < controller_.parts.size(); ++p) {
    const ControllerPart& part = controller_.parts[p];
    const std::vector<Eigen::VectorXd>& captured = features_.captured[p];
    const Eigen::Index per_frame = captured.front().size();
    Eigen::VectorXd& x = inputs_[p];
    const int t = std::min(frame, features_.frames - 1);
    Eigen::VectorXd &now = simulated_[p], &before = simulated_before_[p];
    if (reads_simulated_pose(part.input)) {
      if (simulated.empty() && part.input.kind != InputKind::JointCoordinates) {
        for (std::size_t c = 0; c < chains_.size(); ++c) {
          simulated.push_back(rig_vector_chain(chains_[c], X_WB, static_cast<int>(c)));
        }
      }
      now.swap(before);
      if (part.input.kind == InputKind::JointCoordinates) {
        if (!world_)
          throw Error("a network reading the simulated joint coordinates needs the replay's world");
        const Eigen::VectorXd q = world_->joint_positions();
        for (std::size_t i = 0; i < coordinates_[p].size(); ++i)
          now[static_cast<Eigen::Index>(i)] = q[coordinates_[p][i]];
      } else {
        part_features(part, simulated, now.data());
      }
      if (frame == 0) before = now;
    }
    Eigen::Index at = 0;
    for (int k = 0; k < part.input.window; ++k, at += per_frame) {
      x.segment(at, per_frame) = captured[window_frame(part.input, t, k, features_.frames)];
      if (part.input.relative_window) x.segment(at, per_frame) -= now;
    }
    if (part.input.state_feedback) {
      x.segment(at, per_frame) = now;
      at += per_frame;
    }
    if (part.input.velocity_feedback) {
      x.segment(at, per_frame) = now - before;
      at += per_frame;
    }
    if (part.input.recurrent) {
      x.segment(at, outputs_[p].size()) =
          frame == 0 ? Eigen::VectorXd::Zero(outputs_[p].size()) : outputs_[p];
    }
    part.network.evaluate(x, outputs_[p], work_[p]);
    if (!accelerations_) {
      for (std::size_t i = 0; i < muscles_[p].size(); ++i) a[muscles_[p][i]] = outputs_[p][i];
    }
  }
  if (accelerations_) solve_accelerations(time, X_WB, a);
}

void ControllerActivations::solve_accelerations(double time,
                                                const std::vector<Eigen::Isometry3d>& X_WB,
                                                Eigen::VectorXd& a) {
  if (!muscle_solver_->started())
    throw Error("a controller of acceleration outputs needs the replay's world (start)");
  const auto n = static_cast<Eigen::Index>(coordinate_count_);
  Eigen::VectorXd qacc = Eigen::VectorXd::Zero(n), givers = Eigen::VectorXd::Zero(n);
  for (std::size_t p = 0; p < controller_.parts.size(); ++p) {
    const double range = controller_.parts[p].acceleration_range;
    for (std::size_t i = 0; i < coordinates_[p].size(); ++i) {
      qacc[coordinates_[p][i]] += range * (2 * outputs_[p][static_cast<Eigen::Index>(i)] - 1);
      givers[coordinates_[p][i]] += 1;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (givers[i] > 1) qacc[i] /= givers[i];
  }
  muscle_solver_->solve(qacc, time, X_WB, pulls_, a);
}

ControllerSource::ControllerSource(Controller controller, const Motion& motion, const Rig& rig,
                                   MuscleModel model,
                                   const std::vector<Eigen::Isometry3d>& root_poses)
    : controller_(std::move(controller)),
      features_(controller_features(controller_, motion, rig, root_poses)),
      source_(controller_, features_, rig, model) {}

void wire_controller(Controller& controller, const Rig& rig) {
  const std::vector<RigChain> chains = rig_chains(rig);
  for (std::size_t p = 0; p < controller.parts.size(); ++p) {
    ControllerPart& part = controller.parts[p];
    part.chains = {static_cast<int>(p)};
    part.input = InputModel();
    part.muscles.clear();
    if (controller.parts.size() == 1) {
      for (const Muscle& muscle : rig.muscles) part.muscles.push_back(muscle.name);
    } else if (p < chains.size()) {
      for (int m : chain_muscles(rig, chains[p])) part.muscles.push_back(rig.muscles[m].name);
    }
    if (static_cast<int>(part.muscles.size()) != part.network.output_size()) {
      throw Error("network " + std::to_string(p + 1) + " has " +
                  std::to_string(part.network.output_size()) +
                  " outputs, and the file does not say which muscles they drive (no <inputmodel>); "
                  "the rig offers " +
                  std::to_string(part.muscles.size()));
    }
  }
}

Controller merge_controllers(const std::vector<Controller>& controllers,
                             const std::vector<SourceLocation>& sources) {
  if (controllers.empty() || sources.size() != controllers.size())
    throw Error("merging controllers needs one source each");
  Controller merged;
  merged.threshold_genes = controllers.front().threshold_genes;
  std::map<std::string, std::size_t> driven_by;  // muscle -> controller
  int offset = 0;
  for (std::size_t k = 0; k < controllers.size(); ++k) {
    int chains_read = 0;
    for (ControllerPart part : controllers[k].parts) {
      for (int& c : part.chains) {
        chains_read = std::max(chains_read, c + 1);
        c += offset;
      }
      for (const std::string& muscle : part.muscles) {
        const auto [at, first] = driven_by.emplace(muscle, k);
        if (!first && at->second != k) {
          throw Error(sources[k], "muscle " + muscle + " is driven by " + sources[at->second].file +
                                      " too: each muscle may be driven by one network file only");
        }
      }
      merged.parts.push_back(std::move(part));
    }
    offset += chains_read;
  }
  return merged;
}

}  // namespace sinew
