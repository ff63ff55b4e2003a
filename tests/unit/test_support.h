#pragma once
// Small helpers the unit tests share.

#include <string>
#include <utility>
#include <vector>

#include "lib/core/error.h"
#include "lib/motion/mocap_to_vectors.h"

namespace sinew {

// The sinew::Error that `run()` throws, as a tool prints it ("file:line: message"), or
// "no error".
template <class Run>
std::string error_text(Run run) {
  try {
    run();
  } catch (const Error& e) {
    return e.describe();
  }
  return "no error";
}

// Options that extract one chain through `joints`.
inline MocapOptions one_chain(std::vector<std::string> joints) {
  MocapOptions options;
  options.chains.push_back(std::move(joints));
  return options;
}

}  // namespace sinew
