#include <catch2/catch.hpp>

#include "formats/byte_reader.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

TEST_CASE("bytes: little- and big-endian values, checked against the end") {
  std::string bytes("\x01\x02\x00\x00\x80\x3f", 6);
  ByteReader little("t.bin", bytes, 0, false);
  CHECK(little.read<std::uint16_t>("a") == 0x0201);
  CHECK(little.read<std::uint16_t>("b") == 0);
  CHECK(little.remaining() == 2);
  CHECK(error_text([&] { little.read<float>("the float"); }) ==
        "t.bin: truncated: the file ends at byte 6, inside the float");
  CHECK(little.read<std::uint16_t>("c") == 0x3f80);
  ByteReader big("t.bin", bytes, 0, true);
  CHECK(big.read<std::uint16_t>("a") == 0x0102);
  std::string one("\x3f\x80\x00\x00", 4);
  CHECK(ByteReader("t.bin", one, 0, true).read<float>("f") == 1.0f);
}
