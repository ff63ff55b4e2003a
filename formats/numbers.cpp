#include "formats/numbers.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace sinew {

std::optional<double> parse_double(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return std::nullopt;
  double value = 0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::string format_double(double value) {
  if (value == 0) return "0";  // also turns -0 into 0, so that outputs diff cleanly
  char buffer[32];
  auto [stop, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;  // 32 characters always hold the shortest form of a double
  return std::string(buffer, stop);
}

}  // namespace sinew
