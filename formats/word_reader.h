#pragma once
// Plain line-oriented text of the mesh formats (OBJ, OFF, ASCII PLY and STL): each non-blank
// line split into words at spaces and tabs, with its line number for messages.
// (The thesis's tagged formats have their own reader, formats/tagged_text.h.)

#include <string>
#include <string_view>
#include <vector>

#include "lib/core/error.h"

namespace sinew {

struct WordLine {
  int line = 0;                         // 1-based line number in the file
  std::vector<std::string_view> words;  // at least one; views into the reader's text
};

class WordReader {
 public:
  // `text` must outlive the reader. `comment` starts a comment that runs to the end of the
  // line ('\0': none). `first_line` is the number of the text's first line (a PLY body
  // starts after its header).
  WordReader(std::string file_name, std::string_view text, char comment, int first_line = 1);

  const std::string& file_name() const { return file_name_; }
  bool at_end() const { return position_ >= lines_.size(); }
  bool empty() const { return lines_.empty(); }
  // The current line; at the end of the text, an Error "unexpected end of file, expected
  // <what>".
  const WordLine& peek(std::string_view what) const;
  const WordLine& next(std::string_view what);

  // The finite number or the integer `word` spells, or an Error at `line` naming `what`.
  double number(const WordLine& line, std::string_view word, std::string_view what) const;
  long long integer(const WordLine& line, std::string_view word, std::string_view what) const;

  SourceLocation where(const WordLine& line) const { return {file_name_, line.line}; }
  // The last line of the text, where messages about its end point.
  SourceLocation where_end() const { return {file_name_, last_line_}; }
  [[noreturn]] void fail(const WordLine& line, const std::string& message) const;
  [[noreturn]] void fail_at_end(const std::string& message) const;

 private:
  std::string file_name_;
  std::vector<WordLine> lines_;
  std::size_t position_ = 0;
  int last_line_ = 0;
};

}  // namespace sinew
