#include "formats/gas.h"

#include "formats/chromosome_text.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"

namespace sinew {

GasFile parse_gas(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  GasFile file;
  reader.expect_tag("HEADER");
  file.population_size = static_cast<int>(expect_count_field(reader, "POPULATION SIZE", 1));
  const int gene_count = static_cast<int>(expect_count_field(reader, "GENE SIZE", 1));
  const TaggedLine& vvector = reader.peek();
  const long long vvector_size = reader.expect_integer_field("VVECTOR SIZE");
  if (vvector_size != static_cast<long long>(file.population_size) * gene_count) {
    reader.fail(vvector,
                "VVECTOR SIZE is POPULATION SIZE × GENE SIZE, " +
                    std::to_string(static_cast<long long>(file.population_size) * gene_count) +
                    ", not " + std::to_string(vvector_size));
  }
  reader.expect_end_tag("HEADER");
  const TaggedLine& open = read_chromosome(reader, "CHROMOSOME", gene_count, file.chromosome);
  file.id = static_cast<int>(integer_attribute(reader, open, "ID"));
  if (!reader.at_end()) reader.fail_here("expected the end of the file, found " + reader.found());
  return file;
}

GasFile read_gas_file(const std::string& path) { return parse_gas(path, read_text_file(path)); }

std::string format_gas(const GasFile& file) {
  const long long genes = static_cast<long long>(file.chromosome.genes.size());
  TaggedWriter out;
  out.tag("HEADER");
  out.field("POPULATION SIZE", std::to_string(file.population_size));
  out.field("GENE SIZE", std::to_string(genes));
  out.field("VVECTOR SIZE", std::to_string(file.population_size * genes));
  out.end_tag("HEADER");
  write_chromosome(out, "CHROMOSOME", {{"ID", std::to_string(file.id)}}, file.chromosome);
  return out.text();
}

}  // namespace sinew
