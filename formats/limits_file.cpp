#include "formats/limits_file.h"

#include "formats/option_text.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"

namespace sinew {

std::vector<JointSetting> parse_limits(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  reader.expect_tag("limits");
  std::vector<JointSetting> settings;
  while (!reader.peek_is_end_tag("limits")) {
    if (reader.at_end() || reader.peek().kind != TaggedLine::Kind::Field) {
      reader.fail_here(
          "expected JOINT.AXIS=LO:HI, JOINT.stiffness=K, JOINT.damping=C or </limits>, found " +
          reader.found());
    }
    const TaggedLine& line = reader.next();
    settings.push_back(parse_joint_setting(line.name, line.value, reader.where(line)));
  }
  reader.next();
  if (!reader.at_end()) reader.fail_here("text after </limits>");
  return settings;
}

std::vector<JointSetting> read_limits_file(const std::string& path) {
  return parse_limits(path, read_text_file(path));
}

std::string format_limits(const std::vector<JointSetting>& settings) {
  TaggedWriter out;
  out.tag("limits");
  for (const JointSetting& setting : settings) out.line(format_joint_setting(setting));
  out.end_tag("limits");
  return out.text();
}

}  // namespace sinew
