#include "formats/hulls_file.h"

#include <cmath>
#include <set>

#include "formats/hull_block.h"
#include "formats/length_unit.h"
#include "formats/numbers.h"
#include "formats/tagged_fields.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"

namespace sinew {
namespace {

// Metres per unit of the `unit=` field.
double unit_scale(const TaggedReader& reader, const TaggedLine& line) {
  std::optional<double> scale = metres_per_unit(line.value);
  if (!scale)
    reader.fail(line, "unit: '" + line.value + "' is not one of " + std::string(kLengthUnitNames));
  return *scale;
}

Eigen::Vector3d vector_field(TaggedReader& reader, std::string_view key) {
  std::vector<double> v = expect_numbers_field(reader, key, 3);
  return {v[0], v[1], v[2]};
}

double positive_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  double value = reader.expect_number_field(key);
  if (value <= 0) reader.fail(line, std::string(key) + " must be positive");
  return value;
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
  read_inertia_and_hull(reader, scale, bone.mass.inertia, bone.hull);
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
    if (!names.insert(bone.name).second)
      reader.fail(start, "a second hull named '" + bone.name + "'");
    hulls.push_back(std::move(bone));
  }
  reader.next();
  if (!reader.at_end()) reader.fail_here("text after </hulls>");
  return hulls;
}

std::vector<BoneHull> read_hulls_file(const std::string& path) {
  return parse_hulls(path, read_text_file(path));
}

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
    out.field("centerofmass",
              format_double(c.x()) + " " + format_double(c.y()) + " " + format_double(c.z()));
    write_inertia_and_hull(out, bone.mass.inertia, bone.hull);
    out.end_tag("hull");
  }
  out.end_tag("hulls");
  return out.text();
}

}  // namespace sinew
