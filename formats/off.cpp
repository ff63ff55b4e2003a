#include "formats/off.h"

#include "formats/word_reader.h"

namespace sinew {
namespace {

// "OFF" with the optional prefixes of per-vertex extras: ST (texture), C (colour), N (normal).
bool is_off_keyword(std::string_view word) {
  if (word.substr(0, 2) == "ST") word.remove_prefix(2);
  if (!word.empty() && word.front() == 'C') word.remove_prefix(1);
  if (!word.empty() && word.front() == 'N') word.remove_prefix(1);
  return word == "OFF";
}

long long count(const WordReader& reader, const WordLine& line, std::string_view word,
                std::string_view what) {
  long long value = reader.integer(line, word, what);
  if (value < 0) reader.fail(line, std::string(what) + ": negative count");
  return value;
}

}  // namespace

std::vector<Eigen::Vector3d> parse_off_points(const std::string& file_name, std::string_view text) {
  WordReader reader(file_name, text, '#');
  if (reader.empty()) reader.fail_at_end("empty file");
  const WordLine& header = reader.next("the OFF header");
  std::string_view keyword = header.words.front();
  if (keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF" &&
      !is_off_keyword(keyword)) {
    reader.fail(header, "'" + std::string(keyword) +
                            "': only 3-D OFF (optionally ST, C, N) is supported, not 4OFF or nOFF");
  }
  if (!is_off_keyword(keyword))
    reader.fail(header, "expected the OFF header, found '" + std::string(keyword) + "'");
  if (header.words.size() > 1 && header.words[1] == "BINARY")
    reader.fail(header, "binary OFF is not supported");

  // The counts "vertices faces [edges]" follow on the header's line or on the next one.
  const WordLine& counts =
      header.words.size() > 1 ? header : reader.next("the vertex and face counts");
  std::size_t first = &counts == &header ? 1 : 0;
  if (counts.words.size() - first < 2 || counts.words.size() - first > 3) {
    reader.fail(counts, "expected the counts 'vertices faces [edges]'");
  }
  long long vertex_count = count(reader, counts, counts.words[first], "vertex count");
  long long face_count = count(reader, counts, counts.words[first + 1], "face count");
  std::string declared = "the header declares " + std::to_string(vertex_count) + " vertices and " +
                         std::to_string(face_count) + " faces";

  std::vector<Eigen::Vector3d> points;
  for (long long i = 0; i < vertex_count; ++i) {
    if (reader.at_end()) {
      reader.fail_at_end("truncated: " + declared + ", the file ends after " + std::to_string(i) +
                         " vertices");
    }
    const WordLine& line = reader.next("a vertex");
    if (line.words.size() < 3) {
      reader.fail(line,
                  "a vertex needs x y z, found " + std::to_string(line.words.size()) + " values");
    }
    double xyz[3] = {};
    for (std::size_t k = 0; k < line.words.size(); ++k) {
      double value = reader.number(line, line.words[k], "vertex");
      if (k < 3) xyz[k] = value;
    }
    points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  for (long long i = 0; i < face_count; ++i) {
    if (reader.at_end()) {
      reader.fail_at_end("truncated: " + declared + ", the file ends after " + std::to_string(i) +
                         " faces");
    }
    const WordLine& line = reader.next("a face");
    long long corners = count(reader, line, line.words.front(), "face corner count");
    if (static_cast<long long>(line.words.size()) - 1 < corners) {
      reader.fail(line, "the face has " + std::to_string(corners) + " corners, the line names " +
                            std::to_string(line.words.size() - 1));
    }
    for (long long k = 1; k <= corners; ++k) {
      long long index = reader.integer(line, line.words[k], "vertex index");
      if (index < 0 || index >= vertex_count) {
        reader.fail(line, "vertex index " + std::to_string(index) +
                              " names no vertex (the file has " + std::to_string(vertex_count) +
                              ")");
      }
    }
    // What follows the corners is the face's colour.
    for (std::size_t k = corners + 1; k < line.words.size(); ++k)
      reader.number(line, line.words[k], "face colour");
  }
  if (!reader.at_end()) reader.fail(reader.peek("more"), "more lines than " + declared);
  return points;
}

}  // namespace sinew
