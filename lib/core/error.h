#pragma once
// Errors that reach the user: a message, and where in which input file it was found.

#include <stdexcept>
#include <string>

namespace sinew {

// A place in an input file. line 0 means the file as a whole; an empty file name means
// no file (an error in options or in computed data).
struct SourceLocation {
  std::string file;
  int line = 0;
};

// Every error sinew reports to a user. Tools print it as `tool: file:line: message`.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(SourceLocation where, const std::string& message)
      : std::runtime_error(message), where_(std::move(where)) {}

  const SourceLocation& where() const { return where_; }
  // "file:line: message", "file: message" or "message", with control bytes escaped.
  std::string describe() const;

 private:
  SourceLocation where_;
};

// `text` with its ASCII control bytes but newline and tab written as \xNN, so that bytes
// from an input (a terminal escape, a CR) reach a terminal as text. UTF-8 passes unchanged.
std::string escape_control_bytes(const std::string& text);

}  // namespace sinew
