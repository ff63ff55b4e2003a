// The tagged text under the thesis's formats (formats/tagged_text.h): every line read, and each
// value and attribute read as a number and as an integer, as the formats' parsers read them.
#include "formats/tagged_text.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using sinew::TaggedLine;
  sinew::fuzz::refuses_cleanly([&] {
    sinew::TaggedReader reader("fuzz.txt", sinew::fuzz::text_of(data, size));
    while (!reader.at_end()) {
      if (reader.peek_is_tag("matrix")) {
        reader.expect_matrix();
        continue;
      }
      const TaggedLine& line = reader.next();
      sinew::describe_line(line);
      auto read_numbers = [&](const std::string& text) {
        sinew::fuzz::refuses_cleanly([&] { reader.number(line, text, "a value"); });
        sinew::fuzz::refuses_cleanly([&] { reader.integer(line, text, "a value"); });
      };
      read_numbers(line.value);
      for (const auto& attribute : line.attributes) read_numbers(attribute.second);
    }
  });
  return 0;
}
