#include "lib/control/controller.h"

#include <algorithm>
#include <map>

#include "lib/core/error.h"

namespace sinew {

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

ControllerPart make_part(std::vector<int> chains, std::vector<std::string> muscles,
                         const std::vector<int>& vectors, const ControllerDesign& design) {
  std::vector<int> part_vectors;
  for (int c : chains) part_vectors.push_back(vectors[c]);
  std::vector<int> sizes = {
      input_count(design.input, part_vectors, static_cast<int>(muscles.size()))};
  sizes.insert(sizes.end(), design.hidden.begin(), design.hidden.end());
  sizes.push_back(static_cast<int>(muscles.size()));
  return {std::move(chains), std::move(muscles), design.input, Network(sizes)};
}

}  // namespace

Controller design_controller(const Rig& rig, const std::vector<int>& vectors,
                             const ControllerDesign& design) {
  check_input_model(design.input);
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
          make_part({static_cast<int>(c)}, std::move(muscles), vectors, design));
    }
  } else {
    std::vector<int> all_chains;
    for (std::size_t c = 0; c < chains.size(); ++c) all_chains.push_back(static_cast<int>(c));
    std::vector<std::string> muscles;
    for (const Muscle& muscle : rig.muscles) muscles.push_back(muscle.name);
    if (muscles.empty()) throw Error("rig " + rig.name + " has no muscles");
    controller.parts.push_back(make_part(all_chains, std::move(muscles), vectors, design));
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

void part_features(const ControllerPart& part, const std::vector<VectorChain>& chains,
                   double* out) {
  for (int c : part.chains) {
    chain_features(chains[c], part.input.kind, part.input.space, out);
    out += chain_feature_count(part.input.kind, static_cast<int>(chains[c].vectors.size()));
  }
}

}  // namespace

ControllerFeatures controller_features(const Controller& controller, const Motion& motion) {
  if (motion.frames.empty()) throw Error("the motion has no frames");
  ControllerFeatures features;
  features.frames = static_cast<int>(motion.frames.size());
  for (const ControllerPart& part : controller.parts) {
    const std::vector<int> vectors = part_chain_vectors(part, motion.frames.front());
    int per_frame = 0;
    for (int n : vectors) per_frame += chain_feature_count(part.input.kind, n);
    const int expected = input_count(part.input, vectors, part.network.output_size());
    if (expected != part.network.input_size()) {
      throw Error("the network takes " + std::to_string(part.network.input_size()) +
                  " inputs, its input model gives " + std::to_string(expected) +
                  " for this motion's chains");
    }
    std::vector<Eigen::VectorXd> frames;
    for (const MotionFrame& frame : motion.frames) {
      Eigen::VectorXd values(per_frame);
      part_features(part, frame.chains, values.data());
      frames.push_back(std::move(values));
    }
    features.captured.push_back(std::move(frames));
  }
  return features;
}

ControllerActivations::ControllerActivations(const Controller& controller,
                                             const ControllerFeatures& features, const Rig& rig)
    : controller_(controller), features_(features) {
  for (std::size_t p = 0; p < controller.parts.size(); ++p) {
    const ControllerPart& part = controller.parts[p];
    std::vector<int> muscles;
    for (const std::string& name : part.muscles) muscles.push_back(muscle_index(rig, name));
    muscles_.push_back(std::move(muscles));
    inputs_.emplace_back(Eigen::VectorXd::Zero(part.network.input_size()));
    outputs_.emplace_back(Eigen::VectorXd::Zero(part.network.output_size()));
    if (reads_simulated_pose(part.input) && chains_.empty()) chains_ = rig_chains(rig);
    const Eigen::Index per_frame = features.captured[p].front().size();
    simulated_.emplace_back(Eigen::VectorXd::Zero(per_frame));
    simulated_before_.emplace_back(Eigen::VectorXd::Zero(per_frame));
  }
  work_.resize(controller.parts.size());
}

void ControllerActivations::activations(int frame, double,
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
      if (simulated.empty()) {
        for (std::size_t c = 0; c < chains_.size(); ++c) {
          simulated.push_back(rig_vector_chain(chains_[c], X_WB, static_cast<int>(c)));
        }
      }
      now.swap(before);
      part_features(part, simulated, now.data());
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
    for (std::size_t i = 0; i < muscles_[p].size(); ++i) a[muscles_[p][i]] = outputs_[p][i];
  }
}

ControllerSource::ControllerSource(Controller controller, const Motion& motion, const Rig& rig)
    : controller_(std::move(controller)),
      features_(controller_features(controller_, motion)),
      source_(controller_, features_, rig) {}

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
