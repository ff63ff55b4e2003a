#pragma once
// The message a call fails with, for tests of error paths.

#include <string>

#include "lib/core/error.h"

namespace sinew::test {

// What `call()` throws as `file:line: message` (Error::describe), or "no error".
template <class Call>
std::string error_text(Call call) {
  try {
    call();
  } catch (const Error& e) {
    return e.describe();
  }
  return "no error";
}

}  // namespace sinew::test
