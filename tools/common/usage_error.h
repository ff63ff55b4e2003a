#pragma once
// A command line that names things a run cannot do (beyond what the option parser checks):
// the tool prints "tool: message" and the hint to its --help, and exits with 2, as for a
// usage error CLI11 finds.

#include <stdexcept>

namespace sinew {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sinew
