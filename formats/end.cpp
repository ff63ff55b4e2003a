#include "formats/end.h"

#include "formats/tagged_fields.h"
#include "formats/text_file.h"

namespace sinew {

EndEffectorRecord parse_end(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  TaggedRecord record =
      read_tagged_record(reader, "endeffectorpoint", {"linkID", "name", "endlink"}, true);
  EndEffectorRecord end;
  end.source = reader.where(*record.open);
  end.name = required_name(reader, record, "name");
  end.link_joint = required_name(reader, record, "linkID");
  end.end_body = required_name(reader, record, "endlink");
  end.link_source = reader.where(*record.find("linkID"));
  end.end_source = reader.where(*record.find("endlink"));
  end.matrix = required_matrix(reader, record);
  if (!reader.at_end())
    reader.fail_here("text after </endeffectorpoint>: a rig has one end effector");
  return end;
}

EndEffectorRecord read_end_file(const std::string& path) {
  return parse_end(path, read_text_file(path));
}

std::string format_end(const EndEffectorRecord& end) {
  TaggedWriter out;
  out.tag("endeffectorpoint");
  out.field("linkID", end.link_joint);
  out.field("name", end.name);
  out.field("endlink", end.end_body);
  out.matrix(end.matrix);
  out.end_tag("endeffectorpoint");
  return out.text();
}

}  // namespace sinew
