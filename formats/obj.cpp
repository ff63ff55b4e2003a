#include "formats/obj.h"

#include "formats/word_reader.h"

namespace sinew {
namespace {

// A face corner "v", "v/vt", "v//vn" or "v/vt/vn": its vertex index, 1-based, or negative
// counting back from the latest vertex.
struct CornerReference {
  const WordLine* line;
  long long index;
  std::size_t vertices_before;  // vertices defined above the line, for negative indices
};

}  // namespace

std::vector<Eigen::Vector3d> parse_obj_points(const std::string& file_name, std::string_view text) {
  WordReader reader(file_name, text, '#');
  if (reader.empty()) reader.fail_at_end("no vertices (an OBJ mesh has 'v x y z' lines)");
  std::vector<Eigen::Vector3d> points;
  std::vector<CornerReference> corners;
  while (!reader.at_end()) {
    const WordLine& line = reader.next("a line");
    std::string_view keyword = line.words.front();
    if (keyword == "v") {
      // x y z, optionally w (a weight, unused for polygons) or a colour r g b.
      std::size_t values = line.words.size() - 1;
      if (values != 3 && values != 4 && values != 6 && values != 7) {
        reader.fail(line, "a vertex needs x y z (and optionally w, or r g b), found " +
                              std::to_string(values) + " values");
      }
      double xyz[3];
      for (std::size_t i = 1; i <= values; ++i) {
        double value = reader.number(line, line.words[i], "vertex");
        if (i <= 3) xyz[i - 1] = value;
      }
      points.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f" || keyword == "l" || keyword == "p") {
      if (line.words.size() < 2)
        reader.fail(line, "'" + std::string(keyword) + "' without vertices");
      for (std::size_t i = 1; i < line.words.size(); ++i) {
        std::string_view corner = line.words[i];
        long long index = reader.integer(line, corner.substr(0, corner.find('/')), "vertex index");
        if (index == 0) reader.fail(line, "vertex index 0 (OBJ counts from 1)");
        corners.push_back({&line, index, points.size()});
      }
    }
  }
  if (points.empty()) reader.fail_at_end("no vertices (an OBJ mesh has 'v x y z' lines)");
  for (const CornerReference& corner : corners) {
    long long before = static_cast<long long>(corner.vertices_before);
    long long resolved = corner.index > 0 ? corner.index : before + corner.index + 1;
    if (resolved < 1 || resolved > static_cast<long long>(points.size())) {
      reader.fail(*corner.line, "vertex index " + std::to_string(corner.index) +
                                    " names no vertex (the file has " +
                                    std::to_string(points.size()) + ")");
    }
  }
  return points;
}

}  // namespace sinew
