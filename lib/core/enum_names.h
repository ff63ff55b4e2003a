#pragma once
// The names of an enumeration's values, as options and files spell them: one table per
// enumeration, read both ways.

#include <string>
#include <utility>
#include <vector>

namespace sinew {

template <class Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// The name of `value` in `names` (empty if the table lacks it).
template <class Enum, std::size_t N>
std::string enum_name(const EnumName<Enum> (&names)[N], Enum value) {
  for (const EnumName<Enum>& entry : names) {
    if (entry.value == value) return entry.name;
  }
  return {};
}

// The value named `text` in `names` into `value`; false (and `value` untouched) for a name
// the table lacks.
template <class Enum, std::size_t N>
bool parse_enum_name(const EnumName<Enum> (&names)[N], const std::string& text, Enum& value) {
  for (const EnumName<Enum>& entry : names) {
    if (text == entry.name) {
      value = entry.value;
      return true;
    }
  }
  return false;
}

// Every name of `names`, in the table's order (an option's choices).
template <class Enum, std::size_t N>
std::vector<std::string> enum_names(const EnumName<Enum> (&names)[N]) {
  std::vector<std::string> all;
  for (const EnumName<Enum>& entry : names) all.push_back(entry.name);
  return all;
}

}  // namespace sinew
