#pragma once
// The chromosome record the .gao and .gas files share (appendix C):
//   <CHROMOSOME ID=k>
//   FITNESS=f
//   TERMS=t1 t2 …        sinew: the objective's terms (optional)
//   <GENES>              one gene per line
//   <VARIANCE>           one step size per line ("variance vector")
//   </CHROMOSOME>

#include <string>
#include <string_view>
#include <vector>

#include "formats/tagged_text.h"
#include "lib/evolution/individual.h"

namespace sinew {

// Reads a chromosome record opening with <`tag` …> with `gene_count` genes and step sizes;
// returns its opening line, whose attributes (ID=…) are the caller's to read. A '.' line
// (appendix C's abridged listings) is an Error saying so.
const TaggedLine& read_chromosome(TaggedReader& reader, std::string_view tag, int gene_count,
                                  Individual& individual);
// The integer attribute `key` of a tag line; its absence is an Error at that line.
long long integer_attribute(const TaggedReader& reader, const TaggedLine& line,
                            std::string_view key);
void write_chromosome(TaggedWriter& out, std::string_view tag,
                      const std::vector<std::pair<std::string, std::string>>& attributes,
                      const Individual& individual);

// A header field `KEY=integer` that must be at least `least` and at most what an int holds
// (read in 64 bits: a count past 2^32 is an error, never wrapped into a small one).
long long expect_count_field(TaggedReader& reader, std::string_view key, long long least);
// A header field `KEY=number` in [0, 1].
double expect_probability_field(TaggedReader& reader, std::string_view key);

}  // namespace sinew
