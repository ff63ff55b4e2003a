#include "formats/gao.h"

#include "formats/chromosome_text.h"
#include "formats/numbers.h"
#include "formats/tagged_text.h"
#include "formats/text_file.h"
#include "formats/text_words.h"

namespace sinew {
namespace {

std::string numbers_text(const std::vector<double>& values) {
  std::string text;
  for (double value : values) text += (text.empty() ? "" : " ") + format_double(value);
  return text;
}

std::vector<double> numbers_of(const TaggedReader& reader, const TaggedLine& line,
                               std::string_view text) {
  std::vector<double> values;
  for (std::string_view word : split_words(text))
    values.push_back(reader.number(line, word, "number"));
  return values;
}

void parse_sinew_block(TaggedReader& reader, GaoFile& file) {
  EvolutionState& state = file.state;
  EvolutionSettings& settings = state.settings;
  reader.expect_tag("SINEW");
  const TaggedLine& optimizer = reader.peek();
  if (!parse_optimizer(reader.expect_field("OPTIMIZER"), settings.optimizer)) {
    reader.fail(optimizer, "OPTIMIZER: '" + optimizer.value + "' is not ga or cmaes");
  }
  const TaggedLine& seed = reader.peek();
  const long long seed_value = reader.expect_integer_field("SEED");
  if (seed_value < 0) reader.fail(seed, "SEED must not be negative");
  settings.seed = static_cast<std::uint64_t>(seed_value);
  settings.ga.elite_fraction = expect_probability_field(reader, "ELITE FRACTION");
  settings.ga.sigma_floor = reader.expect_number_field("STEP SIZE FLOOR");
  settings.init_range = reader.expect_number_field("INITIAL RANGE");
  settings.init_sigma = reader.expect_number_field("INITIAL STEP SIZE");
  const TaggedLine& covariance = reader.peek();
  if (!parse_covariance(reader.expect_field("CMA COVARIANCE"), settings.cma_covariance)) {
    reader.fail(covariance, "CMA COVARIANCE: '" + covariance.value + "' is not full or diagonal");
  }
  settings.cma_eigen_interval =
      static_cast<int>(expect_count_field(reader, "CMA EIGEN INTERVAL", 0));
  const std::string names = reader.expect_field("TERM NAMES");
  for (std::string_view name : split_words(names)) file.term_names.emplace_back(name);

  reader.expect_tag("HISTORY");
  while (!reader.peek_is_end_tag("HISTORY")) {
    const TaggedLine& line = reader.next();
    const std::vector<double> values = numbers_of(reader, line, line.text);
    if (values.size() != 4 + file.term_names.size()) {
      reader.fail(line, "a history line holds the generation, best, mean, worst and " +
                            std::to_string(file.term_names.size()) +
                            " terms: " + std::to_string(4 + file.term_names.size()) +
                            " numbers, not " + std::to_string(values.size()));
    }
    if (values[0] != static_cast<double>(state.history.size() + 1)) {
      reader.fail(line, "history: expected generation " + std::to_string(state.history.size() + 1));
    }
    GenerationRecord record;
    record.generation = static_cast<int>(values[0]);
    record.best = values[1];
    record.mean = values[2];
    record.worst = values[3];
    record.best_terms.assign(values.begin() + 4, values.end());
    state.history.push_back(std::move(record));
  }
  reader.next();

  if (reader.peek_is_tag("CMAES")) {
    reader.next();
    while (!reader.peek_is_end_tag("CMAES")) {
      const TaggedLine& line = reader.next();
      std::vector<double> values = numbers_of(reader, line, line.text);
      if (static_cast<int>(values.size()) != settings.population) {
        reader.fail(line, "a CMA-ES line holds one fitness per sample: " +
                              std::to_string(settings.population) + ", not " +
                              std::to_string(values.size()));
      }
      state.cma_fitness.push_back(std::move(values));
    }
    reader.next();
  }

  Individual best;
  const TaggedLine& open = read_chromosome(reader, "BEST", state.gene_count, best);
  best.generation = static_cast<int>(integer_attribute(reader, open, "GENERATION"));
  best.slot = static_cast<int>(integer_attribute(reader, open, "ID"));
  state.best = std::move(best);
  reader.expect_end_tag("SINEW");
}

}  // namespace

GaoFile parse_gao(const std::string& file_name, const std::string& text) {
  TaggedReader reader(file_name, text);
  if (reader.empty()) throw Error({file_name, 1}, "empty file");
  GaoFile file;
  EvolutionState& state = file.state;
  reader.expect_tag("HEADER");
  state.epoch = static_cast<int>(expect_count_field(reader, "EPOCH", 1));
  const TaggedLine& size_line = reader.peek();
  state.settings.population = static_cast<int>(expect_count_field(reader, "POPULATION SIZE", 2));
  state.settings.ga.mutation_probability = expect_probability_field(reader, "MUTATION PROB");
  state.settings.ga.crossover_probability = expect_probability_field(reader, "CROSSOVER PROB");
  state.gene_count = static_cast<int>(expect_count_field(reader, "GENE SIZE", 1));
  const TaggedLine& vvector = reader.peek();
  const long long vvector_size = reader.expect_integer_field("VVECTOR SIZE");
  if (vvector_size != static_cast<long long>(state.settings.population) * state.gene_count) {
    reader.fail(vvector, "VVECTOR SIZE is POPULATION SIZE × GENE SIZE, " +
                             std::to_string(static_cast<long long>(state.settings.population) *
                                            state.gene_count) +
                             ", not " + std::to_string(vvector_size));
  }
  reader.expect_end_tag("HEADER");
  for (int k = 0; k < state.settings.population; ++k) {
    if (!reader.peek_is_tag("CHROMOSOME")) {
      reader.fail_here("expected chromosome " + std::to_string(k) +
                       " of the POPULATION SIZE=" + std::to_string(state.settings.population) +
                       " of line " + std::to_string(size_line.line) + ", found " + reader.found());
    }
    Individual individual;
    const TaggedLine& open = read_chromosome(reader, "CHROMOSOME", state.gene_count, individual);
    if (integer_attribute(reader, open, "ID") != k)
      reader.fail(open, "expected <CHROMOSOME ID=" + std::to_string(k) + ">");
    individual.generation = state.epoch;
    individual.slot = k;
    state.population.push_back(std::move(individual));
  }
  if (!reader.at_end()) parse_sinew_block(reader, file);
  if (!reader.at_end()) reader.fail_here("expected the end of the file, found " + reader.found());
  for (const Individual& individual : state.population) {
    if (individual.evaluation.terms.size() != file.term_names.size()) {
      throw Error({file_name, 0}, "every chromosome needs TERMS= with one value per TERM NAMES");
    }
  }
  return file;
}

GaoFile read_gao_file(const std::string& path) { return parse_gao(path, read_text_file(path)); }

std::string format_gao(const EvolutionState& state, const std::vector<std::string>& term_names) {
  const EvolutionSettings& settings = state.settings;
  TaggedWriter out;
  out.tag("HEADER");
  out.field("EPOCH", std::to_string(state.epoch));
  out.field("POPULATION SIZE", std::to_string(state.population.size()));
  out.field("MUTATION PROB", settings.ga.mutation_probability);
  out.field("CROSSOVER PROB", settings.ga.crossover_probability);
  out.field("GENE SIZE", std::to_string(state.gene_count));
  out.field("VVECTOR SIZE",
            std::to_string(static_cast<long long>(state.population.size()) * state.gene_count));
  out.end_tag("HEADER");
  for (std::size_t k = 0; k < state.population.size(); ++k) {
    write_chromosome(out, "CHROMOSOME", {{"ID", std::to_string(k)}}, state.population[k]);
  }
  out.tag("SINEW");
  out.field("OPTIMIZER", optimizer_name(settings.optimizer));
  out.field("SEED", std::to_string(settings.seed));
  out.field("ELITE FRACTION", settings.ga.elite_fraction);
  out.field("STEP SIZE FLOOR", settings.ga.sigma_floor);
  out.field("INITIAL RANGE", settings.init_range);
  out.field("INITIAL STEP SIZE", settings.init_sigma);
  out.field("CMA COVARIANCE", covariance_name(settings.cma_covariance));
  out.field("CMA EIGEN INTERVAL", std::to_string(settings.cma_eigen_interval));
  std::string names;
  for (const std::string& name : term_names) names += (names.empty() ? "" : " ") + name;
  out.field("TERM NAMES", names);
  out.tag("HISTORY");
  for (const GenerationRecord& record : state.history) {
    std::vector<double> values = {static_cast<double>(record.generation), record.best, record.mean,
                                  record.worst};
    values.insert(values.end(), record.best_terms.begin(), record.best_terms.end());
    out.line(numbers_text(values));
  }
  out.end_tag("HISTORY");
  if (settings.optimizer == OptimizerKind::CmaEs) {
    out.tag("CMAES");
    for (const std::vector<double>& fitness : state.cma_fitness) out.line(numbers_text(fitness));
    out.end_tag("CMAES");
  }
  if (!state.best) throw Error("a population file needs at least one evaluated generation");
  write_chromosome(out, "BEST",
                   {{"GENERATION", std::to_string(state.best->generation)},
                    {"ID", std::to_string(state.best->slot)}},
                   *state.best);
  out.end_tag("SINEW");
  return out.text();
}

}  // namespace sinew
