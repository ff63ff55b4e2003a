#include "formats/controller_summary.h"

#include "formats/numbers.h"

namespace sinew {

std::string format_architecture(const Controller& controller) {
  std::string text;
  for (std::size_t p = 0; p < controller.parts.size(); ++p) {
    const ControllerPart& part = controller.parts[p];
    const InputModel& input = part.input;
    text += "network " + std::to_string(p + 1) + " of " + std::to_string(controller.parts.size()) +
            ": chain";
    for (int c : part.chains) text += " " + std::to_string(c);
    text += "\n  inputs: " + input_kind_name(input.kind) + ", window " +
            std::to_string(input.window) + ", spacing " + std::to_string(input.spacing) +
            ", lead " + std::to_string(input.lead) + ", " + pose_space_name(input.space) +
            (input.state_feedback ? ", state feedback" : "") +
            (input.velocity_feedback ? ", velocity feedback" : "") +
            (input.relative_window ? ", window relative to the simulated pose" : "") +
            (input.recurrent ? ", recurrent" : "") + "\n";
    text += "  muscles:";
    for (const std::string& muscle : part.muscles) text += " " + muscle;
    if (!part.coordinates.empty()) {
      text += "\n  coordinates:";
      for (const std::string& coordinate : part.coordinates) text += " " + coordinate;
    }
    if (part.output == ControllerOutput::Accelerations) {
      text += "\n  outputs: the coordinates' accelerations within ±" +
              format_double(part.acceleration_range) + " rad/s²";
    }
    text += "\n  layers:";
    for (int size : part.network.sizes()) text += " " + std::to_string(size);
    text +=
        "\n  genes: " + std::to_string(part.network.gene_count(controller.threshold_genes)) + "\n";
  }
  text += "chromosome size: " + std::to_string(controller.gene_count()) + " (connection weights" +
          (controller.threshold_genes ? " and thresholds" : "; thresholds are not genes") + ")\n";
  return text;
}

}  // namespace sinew
