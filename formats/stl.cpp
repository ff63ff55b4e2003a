#include "formats/stl.h"

#include "formats/byte_reader.h"
#include "formats/tagged_text.h"
#include "formats/word_reader.h"

namespace sinew {
namespace {

constexpr std::size_t kBinaryHeaderSize = 84;    // 80-byte comment, uint32 triangle count
constexpr std::size_t kBinaryTriangleSize = 50;  // normal, 3 corners (12 float32), uint16 attribute

std::vector<Eigen::Vector3d> read_binary(const std::string& file_name, std::string_view bytes,
                                         std::uint32_t triangles) {
  ByteReader reader(file_name, bytes, kBinaryHeaderSize, false);
  std::vector<Eigen::Vector3d> points;
  points.reserve(3 * static_cast<std::size_t>(triangles));
  for (std::uint32_t t = 0; t < triangles; ++t) {
    std::string what = "triangle " + std::to_string(t + 1) + " of " + std::to_string(triangles);
    for (int k = 0; k < 3; ++k) reader.read<float>(what);  // the normal: unused
    for (int corner = 0; corner < 3; ++corner) {
      Eigen::Vector3d p;
      for (int axis = 0; axis < 3; ++axis) p[axis] = reader.read<float>(what);
      if (!p.allFinite()) reader.fail(what + ": a corner is not finite");
      points.push_back(p);
    }
    reader.read<std::uint16_t>(what);
  }
  return points;
}

// The next line, which must start with `keyword` (and `second`, when given).
const WordLine& expect(WordReader& reader, std::string_view keyword, std::string_view second = {}) {
  std::string wanted = std::string(keyword) + (second.empty() ? "" : " " + std::string(second));
  const WordLine& line = reader.next("'" + wanted + "'");
  if (!same_name(line.words.front(), keyword) ||
      (!second.empty() && (line.words.size() < 2 || !same_name(line.words[1], second)))) {
    reader.fail(line, "expected '" + wanted + "', found '" + std::string(line.words.front()) + "'");
  }
  return line;
}

std::vector<Eigen::Vector3d> read_ascii(const std::string& file_name, std::string_view text) {
  WordReader reader(file_name, text, '\0');
  std::vector<Eigen::Vector3d> points;
  // solid [name], facets, endsolid [name]; some files hold several solids.
  do {
    expect(reader, "solid");
    while (!same_name(reader.peek("'facet' or 'endsolid'").words.front(), "endsolid")) {
      const WordLine& facet = expect(reader, "facet", "normal");
      if (facet.words.size() != 5) reader.fail(facet, "expected 'facet normal nx ny nz'");
      expect(reader, "outer", "loop");
      for (int corner = 0; corner < 3; ++corner) {
        const WordLine& line = expect(reader, "vertex");
        if (line.words.size() != 4) reader.fail(line, "expected 'vertex x y z'");
        Eigen::Vector3d p;
        for (int axis = 0; axis < 3; ++axis)
          p[axis] = reader.number(line, line.words[axis + 1], "vertex");
        points.push_back(p);
      }
      expect(reader, "endloop");
      expect(reader, "endfacet");
    }
    reader.next("'endsolid'");
  } while (!reader.at_end());
  if (points.empty()) reader.fail_at_end("no triangles");
  return points;
}

}  // namespace

std::vector<Eigen::Vector3d> parse_stl_points(const std::string& file_name,
                                              std::string_view bytes) {
  if (bytes.size() >= kBinaryHeaderSize) {
    ByteReader header(file_name, bytes, kBinaryHeaderSize - 4, false);
    std::uint32_t triangles = header.read<std::uint32_t>("the header");
    std::size_t size =
        kBinaryHeaderSize + kBinaryTriangleSize * static_cast<std::size_t>(triangles);
    if (bytes.size() == size) {
      if (triangles == 0) throw Error({file_name, 0}, "no triangles");
      return read_binary(file_name, bytes, triangles);
    }
    // Not binary by its size: ASCII, or a binary file cut short or padded.
    bool text = bytes.find('\0') == std::string_view::npos;
    std::size_t start = bytes.find_first_not_of(" \t\r\n");
    if (!text || start == std::string_view::npos || !same_name(bytes.substr(start, 5), "solid")) {
      throw Error({file_name, 0}, "a binary STL whose header declares " +
                                      std::to_string(triangles) + " triangles has " +
                                      std::to_string(size) + " bytes, the file " +
                                      std::to_string(bytes.size()) + " (truncated?)");
    }
  }
  return read_ascii(file_name, bytes);
}

}  // namespace sinew
