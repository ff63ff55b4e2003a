#include "formats/fitness_log.h"

#include <algorithm>

#include "formats/numbers.h"
#include "formats/svg_plot.h"

namespace sinew {

std::string format_fitness_csv(const std::vector<GenerationRecord>& history,
                               const std::vector<std::string>& term_names) {
  std::string text = "generation,best,mean,worst";
  for (const std::string& name : term_names) text += "," + name;
  text += "\n";
  for (const GenerationRecord& record : history) {
    text += std::to_string(record.generation) + "," + format_double(record.best) + "," +
            format_double(record.mean) + "," + format_double(record.worst);
    for (double term : record.best_terms) text += "," + format_double(term);
    text += "\n";
  }
  return text;
}

std::string format_fitness_plot(const std::vector<GenerationRecord>& history,
                                const std::string& title) {
  TimePlot plot;
  plot.title = title;
  plot.x_label = "generation";
  plot.y_label = "fitness";
  plot.series = {{"best", {}, {}, {}}, {"mean", {}, {}, {}}, {"worst", {}, {}, {}}};
  double lowest = 0, highest = 0;
  for (const GenerationRecord& record : history) {
    plot.times.push_back(record.generation);
    plot.series[0].values.push_back(record.best);
    plot.series[1].values.push_back(record.mean);
    plot.series[2].values.push_back(record.worst);
    lowest = std::min(lowest, record.worst);
    highest = std::max(highest, record.best);
  }
  plot.y_min = lowest;
  plot.y_max = highest > lowest ? highest : lowest + 1;
  return format_svg_plot(plot);
}

}  // namespace sinew
