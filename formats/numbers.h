#pragma once
// Locale-independent number text: the fast parser every reader uses, and the writer's
// shortest form that reads back to the same double.

#include <optional>
#include <string>
#include <string_view>

namespace sinew {

// The finite double that `text` spells in full (leading '+' allowed, surrounding spaces
// not), or nullopt for anything else: empty text, trailing junk, nan, inf, out of range.
std::optional<double> parse_double(std::string_view text);

// The integer that `text` spells in full, or nullopt.
std::optional<long long> parse_integer(std::string_view text);

// The shortest decimal text that parses back to exactly `value` ("0.1", "1e-05", "-3").
std::string format_double(double value);

}  // namespace sinew
