#pragma once
// Length units that inputs may be written in ("m", "cm", "mm"), and how many make a metre.
// Conversions divide by (into metres) or multiply by (out of metres) that exact whole
// number, so that 1.23 cm reads as 0.0123 m; multiplying by 0.01 would give
// 0.012300000000000002.

#include <optional>
#include <string>

namespace sinew {

// How many `unit` make a metre (1, 100, 1000), or nullopt for a unit sinew does not know.
std::optional<double> units_per_metre(const std::string& unit);

}  // namespace sinew
