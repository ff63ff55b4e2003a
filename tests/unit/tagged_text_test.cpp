#include <catch2/catch.hpp>

#include "formats/numbers.h"
#include "formats/tagged_text.h"

using namespace sinew;

TEST_CASE("numbers parse locale-independently and reject what is not a finite number") {
  CHECK(parse_double("1.5") == 1.5);
  CHECK(parse_double("+2") == 2);
  CHECK(parse_double("-2.067951531e-025") == -2.067951531e-25);
  CHECK(parse_double("1.734723476e-017") == 1.734723476e-17);
  CHECK_FALSE(parse_double(""));
  CHECK_FALSE(parse_double("1.5x"));
  CHECK_FALSE(parse_double("nan"));
  CHECK_FALSE(parse_double("inf"));
  CHECK_FALSE(parse_double("1e999"));
  CHECK_FALSE(parse_double("1,5"));
  CHECK_FALSE(parse_double("++1"));
  CHECK(parse_integer("42") == 42);
  CHECK_FALSE(parse_integer("4.2"));
}

TEST_CASE("numbers format in their shortest round-trip form") {
  for (double value : {0.1, 1.0 / 3.0, -12.88794707, 1e-25, 6.02e23, 5e-324}) {
    CHECK(parse_double(format_double(value)) == value);
  }
  CHECK(format_double(0.1) == "0.1");
  CHECK(format_double(-0.0) == "0");
  CHECK(format_double(3) == "3");
}

TEST_CASE("tagged lines are classified with their line numbers") {
  TaggedReader reader("t.txt",
                      "<jnt>\r\nname=DIPJnt\n\n<frame=1>\n<CHROMOSOME ID=0>\n1 2 3\n</ jnt >\n");
  CHECK(reader.peek_is_tag("JNT"));
  CHECK(reader.next().line == 1);
  CHECK(reader.expect_field("name") == "DIPJnt");
  const TaggedLine& frame = reader.expect_tag("frame");
  CHECK(frame.value == "1");
  CHECK(frame.line == 4);
  const TaggedLine& chromosome = reader.expect_tag("chromosome");
  REQUIRE(chromosome.attributes.size() == 1);
  CHECK(chromosome.attributes[0].first == "ID");
  CHECK(chromosome.attributes[0].second == "0");
  CHECK(reader.expect_numbers(3) == std::vector<double>{1, 2, 3});
  reader.expect_end_tag("jnt");
  CHECK(reader.at_end());
}

TEST_CASE("tagged reader errors name the file and line") {
  TaggedReader reader("bad.jnt", "<jnt>\nname=x\n1 2 nan\n");
  reader.next();
  reader.next();
  try {
    reader.expect_numbers(3);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.describe() == "bad.jnt:3: number: 'nan' is not a finite number");
  }
  reader.next();
  try {
    reader.expect_end_tag("jnt");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.describe() == "bad.jnt:3: expected </jnt>, found end of file");
  }
}
