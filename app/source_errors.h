#pragma once
// Errors name their file at the tool boundary: the library speaks of what is wrong, the
// application layer, which knows which file the data came from, adds it.

#include <string>
#include <utility>

#include "lib/core/error.h"

namespace sinew {

// `call()`, with any sinew::Error it throws that names no file turned into one naming `file`
// (line 0: the file as a whole). Errors that name their place already pass unchanged.
template <class Call>
auto with_source(const std::string& file, Call&& call) -> decltype(call()) {
  try {
    return std::forward<Call>(call)();
  } catch (const Error& e) {
    if (!e.where().file.empty()) throw;
    throw Error({file, 0}, e.what());
  }
}

// How a capture whose root frames disagree with the rig's is fitted onto it (check_capture_on_rig).
inline const char* const kFitHint =
    ": mocap-to-vectors CAPTURE --rig RIG --chain ... (inverse kinematics)";

}  // namespace sinew
