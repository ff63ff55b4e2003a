#pragma once
// The genetic population file (.gao, appendix C): the header, then every chromosome of the
// last generation with its fitness, genes and variance vector; then sinew's <SINEW> block,
// everything else a run needs to continue exactly (settings, the history of every
// generation, CMA-ES's record, the best chromosome so far). See formats/gao.md.

#include <string>
#include <vector>

#include "lib/evolution/evolution.h"

namespace sinew {

struct GaoFile {
  EvolutionState state;
  std::vector<std::string> term_names;  // what each chromosome's TERMS are
};

// Parses .gao text; `file_name` is used in messages. Malformed input, and appendix C's
// abridged sample, are a sinew::Error with file and line. A file without a <SINEW> block
// (the thesis's own) reads with sinew's default settings and no history.
GaoFile parse_gao(const std::string& file_name, const std::string& text);
GaoFile read_gao_file(const std::string& path);

// The text of `state` (after at least one generation).
std::string format_gao(const EvolutionState& state, const std::vector<std::string>& term_names);

}  // namespace sinew
