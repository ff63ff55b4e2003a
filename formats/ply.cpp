#include "formats/ply.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "formats/byte_reader.h"
#include "formats/word_reader.h"

namespace sinew {
namespace {

enum class Scalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Scalar> scalar_named(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::Int8;
  if (name == "uchar" || name == "uint8") return Scalar::UInt8;
  if (name == "short" || name == "int16") return Scalar::Int16;
  if (name == "ushort" || name == "uint16") return Scalar::UInt16;
  if (name == "int" || name == "int32") return Scalar::Int32;
  if (name == "uint" || name == "uint32") return Scalar::UInt32;
  if (name == "float" || name == "float32") return Scalar::Float32;
  if (name == "double" || name == "float64") return Scalar::Float64;
  return std::nullopt;
}

bool is_integer(Scalar type) { return type != Scalar::Float32 && type != Scalar::Float64; }

struct Property {
  std::string name;
  Scalar type = Scalar::Float32;     // of the value, or of a list's items
  std::optional<Scalar> list_count;  // set for `property list <count> <item> <name>`
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
  int line = 0;  // of its `element` line
};

enum class Encoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct Header {
  Encoding encoding = Encoding::Ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;  // first byte after "end_header\n"
  int body_first_line = 0;      // line number of that byte, for ASCII bodies
};

// A header line that is no keyword PLY knows is skipped, as other readers skip it (assimp's
// Wuson.ply: "Created ..."), with a warning in `warnings` where given.
Header parse_header(const std::string& file_name, std::string_view bytes,
                    std::vector<std::string>* warnings) {
  if (bytes.substr(0, 3) != "ply" || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r')) {
    throw Error({file_name, 1}, "not a PLY file (it must start with a line 'ply')");
  }
  std::size_t end = bytes.find("end_header");
  while (end != std::string_view::npos && end > 0 && bytes[end - 1] != '\n')
    end = bytes.find("end_header", end + 1);
  std::size_t line_end = end == std::string_view::npos ? end : bytes.find('\n', end);
  if (line_end == std::string_view::npos) {
    WordReader whole(file_name, bytes.substr(0, end == std::string_view::npos ? bytes.size() : end),
                     '\0');
    whole.fail_at_end("truncated: the PLY header has no end_header line");
  }
  Header header;
  header.body_offset = line_end + 1;
  WordReader reader(file_name, bytes.substr(0, end), '\0');
  reader.next("ply");
  bool have_format = false;
  while (!reader.at_end()) {
    const WordLine& line = reader.next("a header line");
    std::string_view keyword = line.words.front();
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (line.words.size() != 3 || line.words[2] != "1.0")
        reader.fail(line, "expected 'format <encoding> 1.0'");
      if (line.words[1] == "ascii")
        header.encoding = Encoding::Ascii;
      else if (line.words[1] == "binary_little_endian")
        header.encoding = Encoding::BinaryLittleEndian;
      else if (line.words[1] == "binary_big_endian")
        header.encoding = Encoding::BinaryBigEndian;
      else
        reader.fail(line, "unknown PLY encoding '" + std::string(line.words[1]) + "'");
      have_format = true;
    } else if (keyword == "element") {
      if (line.words.size() != 3) reader.fail(line, "expected 'element <name> <count>'");
      long long count = reader.integer(line, line.words[2], "element count");
      if (count < 0) reader.fail(line, "element count: negative");
      header.elements.push_back({std::string(line.words[1]), count, {}, line.line});
    } else if (keyword == "property") {
      if (header.elements.empty()) reader.fail(line, "a property before any element");
      Property property;
      bool list = line.words.size() == 5 && line.words[1] == "list";
      if (!list && line.words.size() != 3) {
        reader.fail(
            line,
            "expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      std::string_view type = line.words[list ? 3 : 1];
      std::optional<Scalar> scalar = scalar_named(type);
      if (!scalar) reader.fail(line, "unknown property type '" + std::string(type) + "'");
      property.type = *scalar;
      if (list) {
        property.list_count = scalar_named(line.words[2]);
        if (!property.list_count || !is_integer(*property.list_count)) {
          reader.fail(line, "a list's count type must be an integer type, not '" +
                                std::string(line.words[2]) + "'");
        }
      }
      property.name = std::string(line.words.back());
      header.elements.back().properties.push_back(std::move(property));
    } else if (warnings) {
      warnings->push_back(file_name + ":" + std::to_string(line.line) +
                          ": warning: a header line that is no PLY keyword, skipped: '" +
                          std::string(keyword) + " ...'");
    }
  }
  if (!have_format) throw Error({file_name, 1}, "the PLY header has no format line");
  header.body_first_line =
      1 + static_cast<int>(std::count(bytes.begin(), bytes.begin() + line_end + 1, '\n'));
  return header;
}

// Where the vertex element keeps x, y and z.
struct VertexLayout {
  std::size_t element = 0;
  std::size_t coordinate[3] = {};  // property indices of x, y, z
};

VertexLayout vertex_layout(const std::string& file_name, const Header& header) {
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (element.name != "vertex") continue;
    VertexLayout layout{e, {}};
    const char* names[3] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
      bool found = false;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        if (element.properties[p].name == names[axis] && !element.properties[p].list_count) {
          layout.coordinate[axis] = p;
          found = true;
        }
      }
      if (!found) {
        throw Error({file_name, element.line},
                    std::string("the vertex element has no scalar property ") + names[axis]);
      }
    }
    return layout;
  }
  throw Error({file_name, 1}, "the PLY header declares no vertex element");
}

double read_binary(ByteReader& reader, Scalar type, const std::string& what) {
  switch (type) {
    case Scalar::Int8:
      return reader.read<std::int8_t>(what);
    case Scalar::UInt8:
      return reader.read<std::uint8_t>(what);
    case Scalar::Int16:
      return reader.read<std::int16_t>(what);
    case Scalar::UInt16:
      return reader.read<std::uint16_t>(what);
    case Scalar::Int32:
      return reader.read<std::int32_t>(what);
    case Scalar::UInt32:
      return reader.read<std::uint32_t>(what);
    case Scalar::Float32:
      return reader.read<float>(what);
    case Scalar::Float64:
      return reader.read<double>(what);
  }
  return 0;
}

// A face's vertex list (`vertex_indices`, or `vertex_index` as some writers name it): its items
// must name vertices the file has.
bool is_vertex_list(const Element& element, const Property& property) {
  return element.name == "face" &&
         (property.name == "vertex_indices" || property.name == "vertex_index");
}

// Why `index` names no vertex of the `vertices` the file has; empty when it names one.
std::string bad_vertex_index(double index, long long vertices) {
  if (index >= 0 && index < static_cast<double>(vertices) && index == std::floor(index)) return "";
  std::ostringstream text;
  text << "vertex index " << index << " is not one of the file's " << vertices << " vertices";
  return text.str();
}

std::string instance_name(const Element& element, long long i) {
  return "element '" + element.name + "' " + std::to_string(i + 1) + " of " +
         std::to_string(element.count);
}

std::vector<Eigen::Vector3d> read_binary_body(const std::string& file_name, std::string_view bytes,
                                              const Header& header, const VertexLayout& layout) {
  ByteReader reader(file_name, bytes, header.body_offset,
                    header.encoding == Encoding::BinaryBigEndian);
  const long long vertices = header.elements[layout.element].count;
  std::vector<Eigen::Vector3d> points;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    for (long long i = 0; i < element.count; ++i) {
      std::string what = instance_name(element, i);
      Eigen::Vector3d point;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (property.list_count) {
          double items = read_binary(reader, *property.list_count, what);
          if (items < 0) reader.fail(what + ": negative list length");
          for (double k = 0; k < items; ++k) {
            const double item = read_binary(reader, property.type, what);
            const std::string bad =
                is_vertex_list(element, property) ? bad_vertex_index(item, vertices) : "";
            if (!bad.empty()) reader.fail(what + ": " + bad);
          }
          continue;
        }
        double value = read_binary(reader, property.type, what);
        for (int axis = 0; axis < 3; ++axis) {
          if (e == layout.element && p == layout.coordinate[axis]) {
            if (!std::isfinite(value))
              reader.fail(what + ": " + property.name + " is not a finite number");
            point[axis] = value;
          }
        }
      }
      if (e == layout.element) points.push_back(point);
    }
  }
  if (reader.remaining() > 0) {
    reader.fail(std::to_string(reader.remaining()) +
                " bytes after the last element the header declares");
  }
  return points;
}

std::vector<Eigen::Vector3d> read_ascii_body(const std::string& file_name, std::string_view bytes,
                                             const Header& header, const VertexLayout& layout) {
  WordReader reader(file_name, bytes.substr(header.body_offset), '\0', header.body_first_line);
  const long long vertices = header.elements[layout.element].count;
  std::vector<Eigen::Vector3d> points;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    for (long long i = 0; i < element.count; ++i) {
      if (reader.at_end())
        reader.fail_at_end("truncated: the file ends before " + instance_name(element, i));
      const WordLine& line = reader.next("an element");
      std::size_t word = 0;
      auto value = [&](const std::string& what) {
        if (word >= line.words.size())
          reader.fail(line, instance_name(element, i) + ": too few values");
        return reader.number(line, line.words[word++], what);
      };
      Eigen::Vector3d point;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        if (property.list_count) {
          double items = value(property.name + " count");
          if (items < 0 || items != std::floor(items))
            reader.fail(line, property.name + ": bad list length");
          for (double k = 0; k < items; ++k) {
            const double item = value(property.name);
            const std::string bad =
                is_vertex_list(element, property) ? bad_vertex_index(item, vertices) : "";
            if (!bad.empty()) reader.fail(line, instance_name(element, i) + ": " + bad);
          }
          continue;
        }
        double v = value(property.name);
        for (int axis = 0; axis < 3; ++axis) {
          if (e == layout.element && p == layout.coordinate[axis]) point[axis] = v;
        }
      }
      if (word != line.words.size())
        reader.fail(line, instance_name(element, i) + ": too many values");
      if (e == layout.element) points.push_back(point);
    }
  }
  if (!reader.at_end()) reader.fail(reader.peek("more"), "more lines than the header declares");
  return points;
}

}  // namespace

std::vector<Eigen::Vector3d> parse_ply_points(const std::string& file_name, std::string_view bytes,
                                              std::vector<std::string>* warnings) {
  Header header = parse_header(file_name, bytes, warnings);
  VertexLayout layout = vertex_layout(file_name, header);
  if (header.encoding == Encoding::Ascii) return read_ascii_body(file_name, bytes, header, layout);
  return read_binary_body(file_name, bytes, header, layout);
}

}  // namespace sinew
