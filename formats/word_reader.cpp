#include "formats/word_reader.h"

#include <algorithm>

#include "formats/line_ends.h"
#include "formats/numbers.h"

namespace sinew {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

}  // namespace

WordReader::WordReader(std::string file_name, std::string_view text, char comment, int first_line)
    : file_name_(std::move(file_name)) {
  check_line_ends(file_name_, text);
  int number = first_line - 1;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = std::min(text.find('\n', start), text.size());
    ++number;
    std::string_view content = text.substr(start, end - start);
    if (comment != '\0') content = content.substr(0, content.find(comment));
    WordLine line{number, {}};
    for (std::size_t i = 0; i < content.size();) {
      while (i < content.size() && is_blank(content[i])) ++i;
      std::size_t word = i;
      while (i < content.size() && !is_blank(content[i])) ++i;
      if (i > word) line.words.push_back(content.substr(word, i - word));
    }
    if (!line.words.empty()) lines_.push_back(std::move(line));
    if (end == text.size()) break;
    start = end + 1;
  }
  // A final newline ends the last line; it does not start another.
  last_line_ = (!text.empty() && text.back() == '\n') ? std::max(number - 1, first_line) : number;
}

const WordLine& WordReader::peek(std::string_view what) const {
  if (at_end()) fail_at_end("unexpected end of file, expected " + std::string(what));
  return lines_[position_];
}

const WordLine& WordReader::next(std::string_view what) {
  const WordLine& line = peek(what);
  ++position_;
  return line;
}

double WordReader::number(const WordLine& line, std::string_view word,
                          std::string_view what) const {
  std::optional<double> value = parse_double(word);
  if (!value)
    fail(line, std::string(what) + ": '" + std::string(word) + "' is not a finite number");
  return *value;
}

long long WordReader::integer(const WordLine& line, std::string_view word,
                              std::string_view what) const {
  std::optional<long long> value = parse_integer(word);
  if (!value) fail(line, std::string(what) + ": '" + std::string(word) + "' is not an integer");
  return *value;
}

void WordReader::fail(const WordLine& line, const std::string& message) const {
  throw Error(where(line), message);
}

void WordReader::fail_at_end(const std::string& message) const {
  throw Error(where_end(), message);
}

}  // namespace sinew
