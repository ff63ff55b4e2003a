#pragma once
// The chromosome file (.gas, appendix C): one chromosome (train-controller's best) with the
// header of the population it came from. See formats/gas.md.

#include <string>

#include "lib/evolution/individual.h"

namespace sinew {

struct GasFile {
  int population_size = 0;  // of the population it came from
  int id = 0;               // its place there
  Individual chromosome;
};

// Parses .gas text; `file_name` is used in messages. Malformed input, and appendix C's
// abridged sample, are a sinew::Error with file and line.
GasFile parse_gas(const std::string& file_name, const std::string& text);
GasFile read_gas_file(const std::string& path);

std::string format_gas(const GasFile& file);

}  // namespace sinew
