#include "formats/net.h"

#include <cmath>
#include <set>

#include "formats/numbers.h"
#include "formats/tagged_fields.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"
#include "formats/text_words.h"

namespace sinew {
namespace {

const char* layer_role(std::size_t layer, std::size_t layers) {
  return layer == 0 ? "input" : layer + 1 == layers ? "output" : "hidden";
}

// <name=VALUE> at the current line; its value.
const TaggedLine& valued_tag(TaggedReader& reader, std::string_view name) {
  const TaggedLine& line = reader.expect_tag(name);
  if (line.value.empty())
    reader.fail(line, "expected <" + std::string(name) + "=...>, found " + line.text);
  return line;
}

long long counted_tag(TaggedReader& reader, std::string_view name, long long least) {
  const TaggedLine& line = valued_tag(reader, name);
  long long value = reader.integer(line, line.value, name);
  if (value < least)
    reader.fail(line, std::string(name) + " must be at least " + std::to_string(least));
  return value;
}

// `<tag id=N>` with N as expected.
void expect_numbered(TaggedReader& reader, std::string_view tag, long long expected) {
  const TaggedLine& line = reader.expect_tag(tag);
  if (line.attributes.size() != 1 || !same_name(line.attributes[0].first, "id")) {
    reader.fail(line, "expected <" + std::string(tag) + " id=" + std::to_string(expected) +
                          ">, found " + line.text);
  }
  long long id = reader.integer(line, line.attributes[0].second, "id");
  if (id != expected)
    reader.fail(line, std::string(tag) + " id=" + std::to_string(id) + " out of order: expected " +
                          std::to_string(expected));
}

bool parse_flag(const TaggedReader& reader, const TaggedLine& line) {
  if (line.value == "true") return true;
  if (line.value == "false") return false;
  reader.fail(line, line.name + ": '" + line.value + "' is neither true nor false");
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  for (std::string_view word : split_words(text)) out.emplace_back(word);
  return out;
}

void parse_input_model(TaggedReader& reader, ControllerPart& part) {
  TaggedRecord record = read_tagged_record(
      reader, "inputmodel",
      {"kind", "window", "spacing", "lead", "statefeedback", "velocityfeedback", "relativewindow",
       "recurrent", "space", "chains", "muscles", "output", "coordinates", "accelerationrange"},
      false);
  const TaggedLine& kind = required_field(reader, record, "kind");
  if (!parse_input_kind(kind.value, part.input.kind))
    reader.fail(kind, "kind: '" + kind.value + "' is not pose, end-effector or coordinates");
  for (auto [key, target] :
       {std::pair{"window", &part.input.window}, std::pair{"spacing", &part.input.spacing}}) {
    const TaggedLine& line = required_field(reader, record, key);
    long long value = reader.integer(line, line.value, key);
    if (value < 1 || value > 1000000)
      reader.fail(line, std::string(key) + " must be a positive number of frames");
    *target = static_cast<int>(value);
  }
  if (const TaggedLine* lead = record.find("lead")) {
    const long long value = reader.integer(*lead, lead->value, "lead");
    if (value < 0 || value > 1000000)
      reader.fail(*lead, "lead must be a number of frames, 0 or more");
    part.input.lead = static_cast<int>(value);
  }
  part.input.state_feedback = parse_flag(reader, required_field(reader, record, "statefeedback"));
  // Optional, false where absent: the files of networks before them read as they were.
  for (auto [key, target] : {std::pair{"velocityfeedback", &part.input.velocity_feedback},
                             std::pair{"relativewindow", &part.input.relative_window}}) {
    if (const TaggedLine* line = record.find(key)) *target = parse_flag(reader, *line);
  }
  part.input.recurrent = parse_flag(reader, required_field(reader, record, "recurrent"));
  const TaggedLine& space = required_field(reader, record, "space");
  if (!parse_pose_space(space.value, part.input.space)) {
    reader.fail(space, "space: '" + space.value + "' is not global, root-vector or root-frame");
  }
  const TaggedLine& chains = required_field(reader, record, "chains");
  for (const std::string& word : words(chains.value)) {
    long long c = reader.integer(chains, word, "chains");
    if (c < 0) reader.fail(chains, "chains: negative index");
    part.chains.push_back(static_cast<int>(c));
  }
  if (part.chains.empty()) reader.fail(chains, "chains: none given");
  part.muscles = words(required_field(reader, record, "muscles").value);
  // Optional, activations where absent (the files of networks before them).
  if (const TaggedLine* output = record.find("output")) {
    if (!parse_controller_output(output->value, part.output))
      reader.fail(*output, "output: '" + output->value + "' is not activations or accelerations");
  }
  const bool accelerations = part.output == ControllerOutput::Accelerations;
  if (accelerations || part.input.kind == InputKind::JointCoordinates) {
    part.coordinates = words(required_field(reader, record, "coordinates").value);
  } else if (const TaggedLine* line = record.find("coordinates")) {
    reader.fail(*line, "coordinates is for networks of kind coordinates or output accelerations");
  }
  if (!accelerations) {
    if (const TaggedLine* line = record.find("accelerationrange"))
      reader.fail(*line, "accelerationrange is for networks of output accelerations");
    return;
  }
  const TaggedLine& range = required_field(reader, record, "accelerationrange");
  part.acceleration_range = reader.number(range, range.value, "accelerationrange");
  if (!(part.acceleration_range > 0) || !std::isfinite(part.acceleration_range))
    reader.fail(range, "accelerationrange must be a positive number of rad/s²");
}

ControllerPart parse_network(TaggedReader& reader, bool& wired) {
  const TaggedLine& open = reader.expect_tag("network");
  const long long layer_count = counted_tag(reader, "layers", 2);
  ControllerPart part;
  wired = reader.peek_is_tag("inputmodel");
  if (wired) parse_input_model(reader, part);
  std::vector<int> sizes;
  std::vector<std::vector<std::pair<double, std::vector<double>>>>
      layers;  // [layer][neuron] (threshold, weights)
  for (long long l = 0; l < layer_count; ++l) {
    expect_numbered(reader, "layer", l);
    const TaggedLine& role = valued_tag(reader, "layer");
    const char* expected_role = layer_role(l, layer_count);
    if (!same_name(role.value, expected_role)) {
      reader.fail(role, "layer " + std::to_string(l) + " of " + std::to_string(layer_count) +
                            " is the " + expected_role + " layer, not " + role.value);
    }
    const long long fan_in = l == 0 ? 1 : sizes.back();
    std::vector<std::pair<double, std::vector<double>>> neurons;
    while (!reader.peek_is_end_tag("layer")) {
      expect_numbered(reader, "neuron", static_cast<long long>(neurons.size()));
      const TaggedLine& inputs = valued_tag(reader, "inputs");
      if (reader.integer(inputs, inputs.value, "inputs") != fan_in) {
        reader.fail(inputs, "a neuron of layer " + std::to_string(l) + " has " +
                                std::to_string(fan_in) + " input(s) (" +
                                (l == 0 ? std::string("its own") : "the previous layer's neurons") +
                                "), not " + inputs.value);
      }
      const TaggedLine& threshold = valued_tag(reader, "threshold");
      std::pair<double, std::vector<double>> neuron{
          reader.number(threshold, threshold.value, "threshold"), {}};
      for (long long j = 0; j < fan_in; ++j) {
        const TaggedLine& weight = valued_tag(reader, "weight");
        neuron.second.push_back(reader.number(weight, weight.value, "weight"));
      }
      reader.expect_end_tag("neuron");
      neurons.push_back(std::move(neuron));
    }
    if (neurons.empty()) reader.fail_here("layer " + std::to_string(l) + " has no neurons");
    reader.expect_end_tag("layer");
    sizes.push_back(static_cast<int>(neurons.size()));
    layers.push_back(std::move(neurons));
  }
  reader.expect_end_tag("network");
  part.network = Network(sizes);
  for (std::size_t j = 0; j < layers[0].size(); ++j) {
    part.network.input_thresholds()[j] = layers[0][j].first;
    part.network.input_weights()[j] = layers[0][j].second[0];
  }
  for (std::size_t l = 1; l < layers.size(); ++l) {
    NetworkLayer& layer = part.network.layers()[l - 1];
    for (std::size_t i = 0; i < layers[l].size(); ++i) {
      layer.thresholds[i] = layers[l][i].first;
      for (std::size_t j = 0; j < layers[l][i].second.size(); ++j)
        layer.weights(i, j) = layers[l][i].second[j];
    }
  }
  const bool accelerations = part.output == ControllerOutput::Accelerations;
  const std::size_t outputs = accelerations ? part.coordinates.size() : part.muscles.size();
  if (wired && static_cast<int>(outputs) != part.network.output_size()) {
    reader.fail(open, "the network has " + std::to_string(part.network.output_size()) +
                          " outputs, its <inputmodel> " + std::to_string(outputs) +
                          (accelerations ? " coordinates" : " muscles"));
  }
  return part;
}

void write_neuron(TaggedWriter& out, std::size_t id, double threshold, const double* weights,
                  Eigen::Index count) {
  out.tag("neuron", {{"id", std::to_string(id)}});
  out.tag("inputs", std::to_string(count));
  out.tag("threshold", format_double(threshold));
  for (Eigen::Index j = 0; j < count; ++j) out.tag("weight", format_double(weights[j]));
  out.end_tag("neuron");
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : " ") + item;
  return text;
}

}  // namespace

NetFile parse_net(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  NetFile file;
  int with = 0, without = 0;
  const TaggedLine* first = &reader.peek();
  while (!reader.at_end()) {
    bool wired = false;
    file.controller.parts.push_back(parse_network(reader, wired));
    (wired ? with : without) += 1;
  }
  if (with > 0 && without > 0) {
    reader.fail(*first,
                "some <network>s have an <inputmodel> and some not: every one needs it, or none");
  }
  file.wired = with > 0;
  return file;
}

NetFile read_net_file(const std::string& path) { return parse_net(path, read_text_file(path)); }

std::string format_net(const Controller& controller, bool wired) {
  TaggedWriter out;
  for (const ControllerPart& part : controller.parts) {
    const Network& network = part.network;
    const std::size_t layers = network.sizes().size();
    out.tag("network");
    out.tag("layers", std::to_string(layers));
    if (wired) {
      const InputModel& input = part.input;
      out.tag("inputmodel");
      out.field("kind", input_kind_name(input.kind));
      out.field("window", std::to_string(input.window));
      out.field("spacing", std::to_string(input.spacing));
      out.field("lead", std::to_string(input.lead));
      out.field("statefeedback", input.state_feedback ? "true" : "false");
      // Written only where they are on, so that networks without them write as before.
      if (input.velocity_feedback) out.field("velocityfeedback", "true");
      if (input.relative_window) out.field("relativewindow", "true");
      out.field("recurrent", input.recurrent ? "true" : "false");
      out.field("space", pose_space_name(input.space));
      std::vector<std::string> chains;
      for (int c : part.chains) chains.push_back(std::to_string(c));
      out.field("chains", join(chains));
      out.field("muscles", join(part.muscles));
      if (part.output == ControllerOutput::Accelerations)
        out.field("output", controller_output_name(part.output));
      if (!part.coordinates.empty()) out.field("coordinates", join(part.coordinates));
      if (part.output == ControllerOutput::Accelerations)
        out.field("accelerationrange", format_double(part.acceleration_range));
      out.end_tag("inputmodel");
    }
    for (std::size_t l = 0; l < layers; ++l) {
      out.tag("layer", {{"id", std::to_string(l)}});
      out.tag("layer", layer_role(l, layers));
      if (l == 0) {
        for (int j = 0; j < network.input_size(); ++j) {
          write_neuron(out, j, network.input_thresholds()[j], &network.input_weights()[j], 1);
        }
      } else {
        const NetworkLayer& layer = network.layers()[l - 1];
        for (Eigen::Index i = 0; i < layer.weights.rows(); ++i) {
          const Eigen::VectorXd weights =
              layer.weights.row(i).transpose();  // neuron i's incoming weights
          write_neuron(out, i, layer.thresholds[i], weights.data(), weights.size());
        }
      }
      out.end_tag("layer");
    }
    out.end_tag("network");
  }
  return out.text();
}

}  // namespace sinew
