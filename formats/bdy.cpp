#include "formats/bdy.h"

#include <set>

#include "formats/tagged_text.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

BdyObject parse_object(TaggedReader& reader) {
  const TaggedLine& open = reader.expect_tag("OBJECT");
  BdyObject object;
  object.source = reader.where(open);
  object.name = reader.expect_field("NAME");
  if (object.name.empty()) reader.fail(open, "object without a NAME");
  const TaggedLine& count_line = reader.peek();
  long long count = reader.expect_integer_field("NUMVERTS");
  if (count < 0) reader.fail(count_line, "NUMVERTS: negative count");
  while (!reader.peek_is_end_tag("OBJECT")) {
    if (reader.at_end()) {
      reader.fail_here("unexpected end of file: '" + object.name + "' has " +
                       std::to_string(object.vertices.size()) +
                       " of NUMVERTS=" + std::to_string(count) + " vertices and no </OBJECT>");
    }
    if (reader.peek().kind != TaggedLine::Kind::Text) {
      reader.fail_here("expected a vertex or </OBJECT> of '" + object.name + "', found " +
                       reader.found());
    }
    if (static_cast<long long>(object.vertices.size()) == count) {
      reader.fail_here("'" + object.name +
                       "' has more vertices than NUMVERTS=" + std::to_string(count));
    }
    std::vector<double> v = reader.expect_numbers(3);
    object.vertices.emplace_back(v[0], v[1], v[2]);
  }
  if (static_cast<long long>(object.vertices.size()) != count) {
    reader.fail_here("'" + object.name + "' has " + std::to_string(object.vertices.size()) +
                     " vertices but NUMVERTS=" + std::to_string(count));
  }
  reader.next();
  return object;
}

}  // namespace

std::vector<BdyObject> parse_bdy(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error(reader.where_end(), "empty file");
  std::vector<BdyObject> objects;
  std::set<std::string> names;
  while (!reader.at_end()) {
    const TaggedLine& start = reader.peek();
    BdyObject object = parse_object(reader);
    if (!names.insert(object.name).second)
      reader.fail(start, "a second object named '" + object.name + "'");
    objects.push_back(std::move(object));
  }
  return objects;
}

std::vector<BdyObject> read_bdy_file(const std::string& path) {
  return parse_bdy(path, read_text_file(path));
}

std::string format_bdy(const std::vector<BdyObject>& objects) {
  TaggedWriter out;
  for (const BdyObject& object : objects) {
    out.tag("OBJECT");
    out.field("NAME", object.name);
    out.field("NUMVERTS", std::to_string(object.vertices.size()));
    for (const Eigen::Vector3d& v : object.vertices) out.numbers(v.data(), 3);
    out.end_tag("OBJECT");
  }
  return out.text();
}

}  // namespace sinew
