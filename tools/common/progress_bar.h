#pragma once
// One line of progress on standard error, rewritten in place: only when standard error is a
// terminal (and the tool was not told to be quiet), so that logs and tests stay clean.

#include <cstdio>
#include <string>

#include <unistd.h>

namespace sinew {

class ProgressBar {
 public:
  explicit ProgressBar(bool quiet) : enabled_(!quiet && isatty(fileno(stderr))) {}
  ~ProgressBar() { finish(); }

  void show(const std::string& line) {
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  // Ends the line, if one was shown.
  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

// "1:05" or "12 s": a duration for a progress line.
inline std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s < 60) return std::to_string(s) + " s";
  const long minutes = s / 60, rest = s % 60;
  return std::to_string(minutes) + ":" + (rest < 10 ? "0" : "") + std::to_string(rest);
}

}  // namespace sinew
