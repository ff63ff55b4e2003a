#include "formats/option_text.h"

#include "formats/numbers.h"

namespace sinew {
namespace {

double number_in(std::string_view text, std::string_view what, const SourceLocation& where) {
  std::optional<double> value = parse_double(text);
  if (!value)
    throw Error(where, std::string(what) + ": '" + std::string(text) + "' is not a finite number");
  return *value;
}

// Splits "KEY=VALUE" at the first '='.
std::pair<std::string_view, std::string_view> split_assignment(std::string_view text,
                                                               std::string_view form,
                                                               const SourceLocation& where) {
  std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw Error(where, "'" + std::string(text) + "' is not of the form " + std::string(form));
  }
  return {text.substr(0, equals), text.substr(equals + 1)};
}

}  // namespace

NamedNumber parse_named_number(std::string_view text, const SourceLocation& where) {
  auto [name, value] = split_assignment(text, "NAME=NUMBER", where);
  return {std::string(name), number_in(value, name, where)};
}

JointSetting parse_joint_setting(std::string_view key, std::string_view value,
                                 const SourceLocation& where) {
  std::size_t dot = key.rfind('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == key.size()) {
    throw Error(where, "'" + std::string(key) +
                           "' is not of the form JOINT.AXIS, JOINT.stiffness or JOINT.damping");
  }
  JointSetting setting;
  setting.source = where;
  setting.joint = std::string(key.substr(0, dot));
  std::string_view name = key.substr(dot + 1);
  if (name == "stiffness" || name == "damping") {
    setting.kind =
        name == "stiffness" ? JointSetting::Kind::Stiffness : JointSetting::Kind::Damping;
    setting.value = number_in(value, key, where);
    if (setting.value < 0) throw Error(where, std::string(key) + ": must not be negative");
    return setting;
  }
  setting.axis = std::string(name);
  if (value == "free") {
    setting.kind = JointSetting::Kind::Free;
    return setting;
  }
  std::size_t colon = value.find(':');
  if (colon == std::string_view::npos) {
    throw Error(where, std::string(key) + ": '" + std::string(value) + "' is not LO:HI or free");
  }
  setting.kind = JointSetting::Kind::Range;
  setting.lower = number_in(value.substr(0, colon), key, where);
  setting.upper = number_in(value.substr(colon + 1), key, where);
  if (setting.lower > setting.upper) {
    throw Error(where, std::string(key) + ": the lower limit " + format_double(setting.lower) +
                           " is above the upper " + format_double(setting.upper));
  }
  return setting;
}

JointSetting parse_joint_spring(JointSetting::Kind kind, std::string_view text,
                                const SourceLocation& where) {
  NamedNumber named = parse_named_number(text, where);
  if (named.value < 0) throw Error(where, named.name + ": must not be negative");
  JointSetting setting;
  setting.kind = kind;
  setting.joint = named.name;
  setting.value = named.value;
  setting.source = where;
  return setting;
}

JointSetting parse_joint_limit(std::string_view text, const SourceLocation& where) {
  auto [key, value] = split_assignment(text, "JOINT.AXIS=LO:HI", where);
  JointSetting setting = parse_joint_setting(key, value, where);
  if (setting.kind != JointSetting::Kind::Range && setting.kind != JointSetting::Kind::Free) {
    throw Error(where, "'" + std::string(text) +
                           "' is not a limit: use --joint-stiffness or --joint-damping");
  }
  return setting;
}

std::string format_joint_setting(const JointSetting& setting) {
  switch (setting.kind) {
    case JointSetting::Kind::Range:
      return setting.joint + "." + setting.axis + "=" + format_double(setting.lower) + ":" +
             format_double(setting.upper);
    case JointSetting::Kind::Free:
      return setting.joint + "." + setting.axis + "=free";
    case JointSetting::Kind::Stiffness:
      return setting.joint + ".stiffness=" + format_double(setting.value);
    case JointSetting::Kind::Damping:
      break;
  }
  return setting.joint + ".damping=" + format_double(setting.value);
}

}  // namespace sinew
