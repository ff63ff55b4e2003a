#include <catch2/catch.hpp>

#include <string>

#include "formats/line_ends.h"
#include "lib/core/error.h"
#include "tests/unit/error_text.h"

using namespace sinew;

TEST_CASE("line ends: LF and CRLF pass, CR alone is refused, and bytes that are not text say so") {
  CHECK_NOTHROW(check_line_ends("a.txt", "one\ntwo\n"));
  CHECK_NOTHROW(check_line_ends("a.txt", "one\r\ntwo\r\n"));
  CHECK_NOTHROW(check_line_ends("a.txt", "no line end at all"));
  // A stray CR among LF line ends is not classic Mac OS: the parser judges the line.
  CHECK_NOTHROW(check_line_ends("a.txt", "one\rstill one\ntwo\n"));
  CHECK_THAT(test::error_text([] { check_line_ends("mac.txt", "one\rtwo\r"); }),
             Catch::StartsWith("mac.txt:1: its lines end in CR alone"));
  // Random bytes, or UTF-16 text (every ASCII character beside a NUL): not text at all.
  const std::string binary("v 1\nv 2\n\x9c\r\x00\x17", 12);
  CHECK(test::error_text([&] { check_line_ends("noise.obj", binary); }) ==
        "noise.obj:3: not a text file: a NUL byte at byte 11 (binary data, or text in UTF-16: "
        "sinew reads ASCII or UTF-8 text)");
  const std::string utf16be(
      "\x00v\x00 \x00"
      "1\x00\n",
      8);
  CHECK_THAT(test::error_text([&] { check_line_ends("wide.obj", utf16be); }),
             Catch::StartsWith("wide.obj:1: not a text file: a NUL byte at byte 1"));
}
