#include <catch2/catch.hpp>

#include "formats/word_reader.h"
#include "tests/unit/error_text.h"

using namespace sinew;
using sinew::test::error_text;

TEST_CASE("word lines: words, line numbers, comments, CRLF, blank lines") {
  WordReader reader("t.txt", "a b\tc\r\n\n  # only a comment\nd e # tail\n", '#');
  const WordLine& first = reader.next("a line");
  CHECK(first.line == 1);
  CHECK(first.words == std::vector<std::string_view>{"a", "b", "c"});
  const WordLine& second = reader.next("a line");
  CHECK(second.line == 4);
  CHECK(second.words == std::vector<std::string_view>{"d", "e"});
  CHECK(reader.at_end());
  CHECK(reader.where_end().line == 4);
  CHECK(error_text([&] { reader.next("more"); }) ==
        "t.txt:4: unexpected end of file, expected more");
}

TEST_CASE("word lines: a later first line, numbers and integers") {
  WordReader reader("t.ply", "1.5 x 7\n", '\0', 10);
  const WordLine& line = reader.next("a line");
  CHECK(line.line == 10);
  CHECK(reader.number(line, line.words[0], "x") == 1.5);
  CHECK(reader.integer(line, line.words[2], "n") == 7);
  CHECK(error_text([&] { reader.number(line, line.words[1], "y"); }) ==
        "t.ply:10: y: 'x' is not a finite number");
  CHECK(error_text([&] { reader.integer(line, line.words[0], "n"); }) ==
        "t.ply:10: n: '1.5' is not an integer");
  CHECK(WordReader("e", "", '#').where_end().line == 1);
  CHECK(WordReader("e", "", '#').empty());
}
