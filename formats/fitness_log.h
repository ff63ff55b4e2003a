#pragma once
// train-controller's record of a run, generation by generation: the fitness log (CSV) and
// the fitness plot (SVG, fig. 6.11). See formats/fitness-log.md.

#include <string>
#include <vector>

#include "lib/evolution/individual.h"

namespace sinew {

// The CSV text: a header `generation,best,mean,worst,` then the term names, and one row per
// generation with the best individual's terms.
std::string format_fitness_csv(const std::vector<GenerationRecord>& history,
                               const std::vector<std::string>& term_names);

// The SVG text of the best, mean and worst fitness over the generations, one panel each.
std::string format_fitness_plot(const std::vector<GenerationRecord>& history,
                                const std::string& title);

}  // namespace sinew
