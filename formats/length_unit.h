#pragma once
// The length units files may be written in: m, cm (Maya's default), mm.

#include <optional>
#include <string_view>

namespace sinew {

// Metres per one `name` ("m" → 1, "cm" → 0.01, "mm" → 0.001); nullopt for any other name.
std::optional<double> metres_per_unit(std::string_view name);

// The names metres_per_unit() knows, for messages: "m, cm, mm".
inline constexpr std::string_view kLengthUnitNames = "m, cm, mm";

}  // namespace sinew
