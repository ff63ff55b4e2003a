#include "formats/hulls_file.h"

#include <cmath>
#include <set>

#include "formats/length_unit.h"
#include "formats/numbers.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

// Metres per unit of the `unit=` field.
double unit_scale(const TaggedReader& reader, const TaggedLine& line) {
  std::optional<double> scale = metres_per_unit(line.value);
  if (!scale) reader.fail(line, "unit: '" + line.value + "' is not one of " + std::string(kLengthUnitNames));
  return *scale;
}

std::vector<double> numbers_in(const TaggedReader& reader, const TaggedLine& line, std::size_t count) {
  std::vector<double> values;
  std::size_t start = 0;
  const std::string& text = line.value;
  while (start < text.size()) {
    std::size_t end = text.find_first_of(" \t", start);
    if (end == std::string::npos) end = text.size();
    if (end > start) {
      values.push_back(reader.number(line, std::string_view(text).substr(start, end - start), line.name));
    }
    start = end + 1;
  }
  if (values.size() != count) {
    reader.fail(line, line.name + ": expected " + std::to_string(count) + " numbers, found " +
                          std::to_string(values.size()));
  }
  return values;
}

Eigen::Vector3d vector_field(TaggedReader& reader, std::string_view key) {
  if (!reader.peek_is_field(key)) reader.expect_field(key);
  const TaggedLine& line = reader.next();
  std::vector<double> v = numbers_in(reader, line, 3);
  return {v[0], v[1], v[2]};
}

double positive_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  double value = reader.expect_number_field(key);
  if (value <= 0) reader.fail(line, std::string(key) + " must be positive");
  return value;
}

struct Row {
  SourceLocation where;
  std::vector<double> values;
};

// <name=N>, then N text lines of `columns` numbers each, then </name>.
std::vector<Row> counted_block(TaggedReader& reader, std::string_view name, std::size_t columns) {
  const TaggedLine& open = reader.expect_tag(name);
  long long count = reader.integer(open, open.value, name);
  if (count < 0) reader.fail(open, std::string(name) + ": negative count");
  std::vector<Row> rows;
  for (long long i = 0; i < count; ++i) {
    if (reader.peek_is_end_tag(name)) {
      reader.fail_here(std::string(name) + ": the header says " + std::to_string(count) + ", found " +
                       std::to_string(i));
    }
    SourceLocation where = reader.at_end() ? reader.where_end() : reader.where(reader.peek());
    rows.push_back({where, reader.expect_numbers(columns)});
  }
  if (!reader.peek_is_end_tag(name)) {
    reader.fail_here(std::string(name) + ": more than the " + std::to_string(count) + " the header says");
  }
  reader.next();
  return rows;
}

BoneHull parse_hull(TaggedReader& reader, double scale) {
  const TaggedLine& open = reader.expect_tag("hull");
  BoneHull bone;
  bone.source = reader.where(open);
  bone.name = reader.expect_field("name");
  if (bone.name.empty()) reader.fail(open, "hull without a name");
  bone.density = positive_field(reader, "density");  // kg/m³ whatever the length unit
  bone.mass.volume = positive_field(reader, "volume") * scale * scale * scale;
  const TaggedLine& mass_line = reader.peek();
  bone.mass.mass = positive_field(reader, "mass");
  if (std::abs(bone.mass.mass - bone.density * bone.mass.volume) > 1e-9 * bone.mass.mass) {
    reader.fail(mass_line, "mass: " + format_double(bone.mass.mass) + " is not density·volume = " +
                               format_double(bone.density * bone.mass.volume));
  }
  bone.mass.center_of_mass = vector_field(reader, "centerofmass") * scale;
  reader.expect_tag("inertia");
  for (int row = 0; row < 3; ++row) {
    std::vector<double> values = reader.expect_numbers(3);
    for (int k = 0; k < 3; ++k) bone.mass.inertia(row, k) = values[k] * scale * scale;
  }
  reader.expect_end_tag("inertia");
  for (const Row& row : counted_block(reader, "vertices", 3)) {
    bone.hull.vertices.push_back(Eigen::Vector3d(row.values.data()) * scale);
  }
  for (const Row& row : counted_block(reader, "triangles", 3)) {
    const std::vector<double>& index = row.values;
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k) {
      // Compare before converting: a double out of int's range must not reach the cast.
      if (!(index[k] >= 0 && index[k] < static_cast<double>(bone.hull.vertices.size()) &&
            index[k] == std::floor(index[k]))) {
        throw Error(row.where, "triangles: " + format_double(index[k]) + " is not a vertex index");
      }
      triangle[k] = static_cast<int>(index[k]);
    }
    if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2]) {
      throw Error(row.where, "triangles: a triangle names one vertex twice");
    }
    bone.hull.triangles.push_back(triangle);
  }
  if (bone.hull.vertices.size() < 4 || bone.hull.triangles.size() < 4) {
    reader.fail(open, "hull '" + bone.name + "' has fewer than 4 vertices or triangles");
  }
  reader.expect_end_tag("hull");
  return bone;
}

}  // namespace

std::vector<BoneHull> parse_hulls(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error(reader.where_end(), "empty file");
  reader.expect_tag("hulls");
  const TaggedLine& unit_line = reader.peek();
  reader.expect_field("unit");
  double scale = unit_scale(reader, unit_line);
  std::vector<BoneHull> hulls;
  std::set<std::string> names;
  while (!reader.peek_is_end_tag("hulls")) {
    const TaggedLine& start = reader.peek();
    BoneHull bone = parse_hull(reader, scale);
    if (!names.insert(bone.name).second) reader.fail(start, "a second hull named '" + bone.name + "'");
    hulls.push_back(std::move(bone));
  }
  reader.next();
  if (!reader.at_end()) reader.fail_here("text after </hulls>");
  return hulls;
}

std::vector<BoneHull> read_hulls_file(const std::string& path) { return parse_hulls(path, read_text_file(path)); }

std::string format_hulls(const std::vector<BoneHull>& hulls) {
  TaggedWriter out;
  out.tag("hulls");
  out.field("unit", "m");
  for (const BoneHull& bone : hulls) {
    out.tag("hull");
    out.field("name", bone.name);
    out.field("density", bone.density);
    out.field("volume", bone.mass.volume);
    out.field("mass", bone.mass.mass);
    const Eigen::Vector3d& c = bone.mass.center_of_mass;
    out.field("centerofmass", format_double(c.x()) + " " + format_double(c.y()) + " " + format_double(c.z()));
    out.tag("inertia");
    for (int row = 0; row < 3; ++row) {
      double values[3] = {bone.mass.inertia(row, 0), bone.mass.inertia(row, 1), bone.mass.inertia(row, 2)};
      out.numbers(values, 3);
    }
    out.end_tag("inertia");
    out.tag("vertices", std::to_string(bone.hull.vertices.size()));
    for (const Eigen::Vector3d& v : bone.hull.vertices) out.numbers(v.data(), 3);
    out.end_tag("vertices");
    out.tag("triangles", std::to_string(bone.hull.triangles.size()));
    for (const std::array<int, 3>& t : bone.hull.triangles) {
      out.line(std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]));
    }
    out.end_tag("triangles");
    out.end_tag("hull");
  }
  out.end_tag("hulls");
  return out.text();
}

}  // namespace sinew
