#include "formats/mot.h"

#include <optional>
#include <string_view>

#include "formats/line_ends.h"
#include "formats/numbers.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"
#include "formats/text_words.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

struct Line {
  std::string_view text;
  int number = 0;
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    lines.push_back({trim_blanks(text.substr(start, end - start)), number});
    start = end + 1;
  }
  return lines;
}

// A count from the header ("nRows=308" or "datarows 308").
std::optional<long long> header_count(std::string_view value, const std::string& file, int line,
                                      const std::string& key) {
  std::optional<long long> count = parse_integer(value);
  if (!count || *count < 0)
    throw Error({file, line}, key + ": '" + std::string(value) + "' is not a count");
  return count;
}

}  // namespace

MotFile parse_mot(const std::string& file_name, const std::string& text) {
  check_line_ends(file_name, text);
  std::vector<Line> lines = split_lines(text);
  MotFile result;
  CoordinateTable& table = result.table;
  table.source = file_name;
  std::optional<long long> rows, columns;
  std::optional<bool> in_degrees;
  std::size_t i = 0;
  bool ended = false, any = false;
  for (; i < lines.size(); ++i) {
    std::string_view line = lines[i].text;
    if (line.empty()) continue;
    any = true;
    const int number = lines[i].number;
    if (same_name(line, "endheader")) {
      ended = true;
      ++i;
      break;
    }
    std::size_t equals = line.find('=');
    std::vector<std::string_view> fields = split_words(line);
    std::string_view key =
        equals != std::string_view::npos ? line.substr(0, equals) : fields.front();
    std::string_view value = equals != std::string_view::npos ? line.substr(equals + 1)
                             : fields.size() > 1              ? fields[1]
                                                              : std::string_view();
    if (same_name(key, "nRows") || same_name(key, "datarows")) {
      rows = header_count(value, file_name, number, std::string(key));
    } else if (same_name(key, "nColumns") || same_name(key, "datacolumns")) {
      columns = header_count(value, file_name, number, std::string(key));
    } else if (same_name(key, "inDegrees")) {
      if (same_name(value, "yes")) {
        in_degrees = true;
      } else if (same_name(value, "no")) {
        in_degrees = false;
      } else {
        throw Error({file_name, number},
                    "inDegrees: '" + std::string(value) + "' is neither yes nor no");
      }
    }
  }
  if (!any) throw Error({file_name, 1}, "empty file");
  if (!ended)
    throw Error({file_name, lines.empty() ? 0 : lines.back().number}, "no endheader line");
  if (!in_degrees) {
    result.warnings.push_back(
        Error({file_name, 0}, "warning: no inDegrees in the header; angles read as radians")
            .describe());
  }
  table.in_degrees = in_degrees.value_or(false);

  while (i < lines.size() && lines[i].text.empty()) ++i;
  if (i == lines.size())
    throw Error({file_name, lines.back().number}, "no column labels after endheader");
  const int label_line = lines[i].number;
  table.label_line = label_line;
  std::vector<std::string_view> labels = split_words(lines[i].text);
  if (!same_name(labels.front(), "time")) {
    throw Error({file_name, label_line},
                "the first column must be time, found '" + std::string(labels.front()) + "'");
  }
  if (columns && static_cast<long long>(labels.size()) != *columns) {
    throw Error({file_name, label_line}, std::to_string(labels.size()) +
                                             " column labels, but the header says " +
                                             std::to_string(*columns) + " columns");
  }
  for (std::size_t c = 1; c < labels.size(); ++c) {
    for (std::size_t d = 1; d < c; ++d) {
      if (labels[d] == labels[c])
        throw Error({file_name, label_line},
                    "column '" + std::string(labels[c]) + "' appears twice");
    }
    table.columns.emplace_back(labels[c]);
  }
  for (++i; i < lines.size(); ++i) {
    if (lines[i].text.empty()) continue;
    const int number = lines[i].number;
    std::vector<std::string_view> values = split_words(lines[i].text);
    if (values.size() != labels.size()) {
      throw Error({file_name, number}, "a row of " + std::to_string(values.size()) +
                                           " values under " + std::to_string(labels.size()) +
                                           " column labels");
    }
    std::vector<double> row;
    for (std::string_view word : values) {
      std::optional<double> value = parse_double(word);
      if (!value)
        throw Error({file_name, number}, "'" + std::string(word) + "' is not a finite number");
      row.push_back(*value);
    }
    if (!table.times.empty() && !(row.front() > table.times.back())) {
      throw Error({file_name, number}, "time " + format_double(row.front()) +
                                           " does not come after " +
                                           format_double(table.times.back()));
    }
    table.times.push_back(row.front());
    table.rows.emplace_back(row.begin() + 1, row.end());
    table.row_lines.push_back(number);
  }
  if (rows && static_cast<long long>(table.rows.size()) != *rows) {
    throw Error({file_name, 0}, "the header says " + std::to_string(*rows) +
                                    " rows, the file has " + std::to_string(table.rows.size()));
  }
  return result;
}

MotFile read_mot_file(const std::string& path) { return parse_mot(path, read_text_file(path)); }

std::string format_mot(const CoordinateTable& table, const std::string& name) {
  std::string text = name + "\nversion=1\nnRows=" + std::to_string(table.rows.size()) +
                     "\nnColumns=" + std::to_string(table.columns.size() + 1) +
                     "\ninDegrees=" + (table.in_degrees ? "yes" : "no") + "\nendheader\ntime";
  for (const std::string& column : table.columns) text += "\t" + column;
  text += "\n";
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    text += format_double(table.times[k]);
    for (double value : table.rows[k]) text += "\t" + format_double(value);
    text += "\n";
  }
  return text;
}

}  // namespace sinew
