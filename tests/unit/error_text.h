#pragma once
// The message a call fails with, for tests of error cases.

#include <string>

#include "lib/core/error.h"

namespace sinew::test {

// "file:line: message" of the sinew::Error that `call` throws, or "no error".
template <class Call>
std::string error_text(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.describe();
  }
  return "no error";
}

}  // namespace sinew::test
