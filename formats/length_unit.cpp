#include "formats/length_unit.h"

namespace sinew {

std::optional<double> metres_per_unit(std::string_view name) {
  if (name == "m") return 1.0;
  if (name == "cm") return 0.01;
  if (name == "mm") return 0.001;
  return std::nullopt;
}

}  // namespace sinew
