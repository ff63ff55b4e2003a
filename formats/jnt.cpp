#include "formats/jnt.h"

#include <set>

#include "formats/tagged_fields.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

struct TypeName {
  JointType type;
  const char* name;
};
constexpr TypeName kTypeNames[] = {{JointType::Revolute, "revjnt"},
                                   {JointType::Spherical, "sphjnt"},
                                   {JointType::Fixed, "fixjnt"},
                                   {JointType::SixDof, "d6jnt"}};

JointRecord parse_joint(TaggedReader& reader) {
  TaggedRecord record =
      read_tagged_record(reader, "jnt", {"name", "type", "actor1", "actor2"}, true);
  JointRecord joint;
  joint.source = reader.where(*record.open);
  joint.name = required_name(reader, record, "name");
  const TaggedLine& type_line = required_field(reader, record, "type");
  std::optional<JointType> type = joint_type_from_name(type_line.value);
  if (!type) {
    reader.fail(type_line, "unknown joint type '" + type_line.value +
                               "' (known: revjnt, sphjnt, fixjnt, d6jnt)");
  }
  joint.type = *type;
  joint.actor1 = required_name(reader, record, "actor1");
  joint.actor2 = required_name(reader, record, "actor2");
  joint.actor1_source = reader.where(*record.find("actor1"));
  joint.actor2_source = reader.where(*record.find("actor2"));
  if (joint.actor1 == joint.actor2) {
    reader.fail(*record.find("actor2"),
                "joint '" + joint.name + "' joins '" + joint.actor1 + "' to itself");
  }
  joint.matrix = required_matrix(reader, record);
  return joint;
}

}  // namespace

std::string joint_type_name(JointType type) {
  for (const TypeName& entry : kTypeNames) {
    if (entry.type == type) return entry.name;
  }
  return "?";
}

std::optional<JointType> joint_type_from_name(const std::string& name) {
  for (const TypeName& entry : kTypeNames) {
    if (same_name(entry.name, name)) return entry.type;
  }
  return std::nullopt;
}

std::vector<JointRecord> parse_jnt(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  std::vector<JointRecord> joints;
  std::set<std::string> names;
  while (!reader.at_end()) {
    const TaggedLine& start = reader.peek();
    JointRecord joint = parse_joint(reader);
    if (!names.insert(joint.name).second)
      reader.fail(start, "a second joint named '" + joint.name + "'");
    joints.push_back(std::move(joint));
  }
  return joints;
}

std::vector<JointRecord> read_jnt_file(const std::string& path) {
  return parse_jnt(path, read_text_file(path));
}

std::string format_jnt(const std::vector<JointRecord>& joints) {
  TaggedWriter out;
  for (const JointRecord& joint : joints) {
    out.tag("jnt");
    out.field("name", joint.name);
    out.field("type", joint_type_name(joint.type));
    out.field("actor1", joint.actor1);
    out.field("actor2", joint.actor2);
    out.matrix(joint.matrix);
    out.end_tag("jnt");
  }
  return out.text();
}

}  // namespace sinew
