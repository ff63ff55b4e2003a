#include "formats/chromosome_text.h"

#include <algorithm>
#include <cctype>
#include <limits>

#include "formats/numbers.h"
#include "formats/text_words.h"

namespace sinew {
namespace {

// `count` numbers, one per line, between <name> and </name>.
std::vector<double> number_block(TaggedReader& reader, std::string_view name, int count) {
  const TaggedLine& open = reader.expect_tag(name);
  std::vector<double> values;
  // A header's count is checked against the values that follow, not trusted with memory.
  values.reserve(std::min<std::size_t>(static_cast<std::size_t>(count), reader.line_count()));
  while (!reader.peek_is_end_tag(name)) {
    const TaggedLine& line = reader.peek();
    if (line.kind == TaggedLine::Kind::Text && line.text[0] == '.' &&
        (line.text.size() == 1 || !std::isdigit(static_cast<unsigned char>(line.text[1])))) {
      reader.fail(line, "'" + line.text +
                            "' stands for lines left out (appendix C prints its samples abridged): "
                            "this is not a complete file");
    }
    if (static_cast<int>(values.size()) == count) {
      reader.fail(line, "<" + std::string(name) + "> holds more than the header's " +
                            std::to_string(count) + " values");
    }
    values.push_back(reader.expect_numbers(1)[0]);
  }
  if (static_cast<int>(values.size()) != count) {
    reader.fail_here("<" + std::string(name) + "> of line " + std::to_string(open.line) +
                     " holds " + std::to_string(values.size()) + " values, the header says " +
                     std::to_string(count));
  }
  reader.next();
  return values;
}

}  // namespace

long long integer_attribute(const TaggedReader& reader, const TaggedLine& line,
                            std::string_view key) {
  for (const auto& [name, value] : line.attributes) {
    if (same_name(name, key)) return reader.integer(line, value, key);
  }
  reader.fail(line, "<" + line.name + "> needs " + std::string(key) + "=");
}

const TaggedLine& read_chromosome(TaggedReader& reader, std::string_view tag, int gene_count,
                                  Individual& individual) {
  const TaggedLine& open = reader.expect_tag(tag);
  individual.evaluation.fitness = reader.expect_number_field("FITNESS");
  individual.evaluation.terms.clear();
  if (reader.peek_is_field("TERMS")) {
    const TaggedLine& line = reader.next();
    for (std::string_view word : split_words(line.value)) {
      individual.evaluation.terms.push_back(reader.number(line, word, "TERMS"));
    }
  }
  individual.evaluated = true;
  individual.genes = number_block(reader, "GENES", gene_count);
  individual.sigma = number_block(reader, "VARIANCE", gene_count);
  reader.expect_end_tag(tag);
  return open;
}

void write_chromosome(TaggedWriter& out, std::string_view tag,
                      const std::vector<std::pair<std::string, std::string>>& attributes,
                      const Individual& individual) {
  out.tag(tag, attributes);
  out.field("FITNESS", individual.fitness());
  if (!individual.evaluation.terms.empty()) {
    std::string terms;
    for (double term : individual.evaluation.terms)
      terms += (terms.empty() ? "" : " ") + format_double(term);
    out.field("TERMS", terms);
  }
  out.tag("GENES");
  for (double gene : individual.genes) out.line(format_double(gene));
  out.end_tag("GENES");
  out.tag("VARIANCE");
  for (double sigma : individual.sigma) out.line(format_double(sigma));
  out.end_tag("VARIANCE");
  out.end_tag(tag);
}

long long expect_count_field(TaggedReader& reader, std::string_view key, long long least) {
  const TaggedLine& line = reader.peek();
  const long long value = reader.expect_integer_field(key);
  if (value < least)
    reader.fail(line, std::string(key) + " must be at least " + std::to_string(least));
  if (value > std::numeric_limits<int>::max())
    reader.fail(line, std::string(key) + " must be at most " +
                          std::to_string(std::numeric_limits<int>::max()));
  return value;
}

double expect_probability_field(TaggedReader& reader, std::string_view key) {
  const TaggedLine& line = reader.peek();
  const double value = reader.expect_number_field(key);
  if (!(value >= 0 && value <= 1)) reader.fail(line, std::string(key) + " must lie in [0, 1]");
  return value;
}

}  // namespace sinew
