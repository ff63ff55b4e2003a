#include "formats/length_unit.h"

namespace sinew {

std::optional<double> units_per_metre(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 100.0;
  if (unit == "mm") return 1000.0;
  return std::nullopt;
}

}  // namespace sinew
