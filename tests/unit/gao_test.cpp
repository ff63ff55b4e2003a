#include "formats/gao.h"

#include <catch2/catch.hpp>

#include "error_text.h"
#include "forefinger_sample.h"
#include "formats/gas.h"

using namespace sinew;

namespace {

Evaluation bowl(const std::vector<double>& x, int) {
  double sum = 0;
  for (double v : x) sum += (v - 0.3) * (v - 0.3);
  return {-sum, {sum, 2 * sum}};
}

EvolutionState run_for(OptimizerKind optimizer, int generations) {
  EvolutionSettings settings;
  settings.optimizer = optimizer;
  settings.population = 6;
  settings.seed = 42;
  settings.ga.mutation_probability = 0.3;
  Evolution evolution(settings, 5);
  ExitCriteria exit;
  exit.generations = generations;
  evolution.run(exit, Evaluator(bowl), 1);
  return evolution.state();
}

const std::vector<std::string> kTerms = {"error", "twice"};

}  // namespace

TEST_CASE("a .gao holds the header of appendix C and reads back what it was written from",
          "[gao]") {
  for (OptimizerKind optimizer : {OptimizerKind::GeneticAlgorithm, OptimizerKind::CmaEs}) {
    const EvolutionState state = run_for(optimizer, 4);
    const std::string text = format_gao(state, kTerms);
    CHECK(text.rfind("<HEADER>\nEPOCH=4\nPOPULATION SIZE=6\nMUTATION PROB=0.3\nCROSSOVER "
                     "PROB=0\nGENE SIZE=5\n"
                     "VVECTOR SIZE=30\n</HEADER>\n<CHROMOSOME ID=0>\nFITNESS=",
                     0) == 0);
    const GaoFile back = parse_gao("pop.gao", text);
    CHECK(back.term_names == kTerms);
    CHECK(back.state.epoch == 4);
    CHECK(back.state.settings.optimizer == optimizer);
    CHECK(back.state.settings.seed == 42);
    REQUIRE(back.state.population.size() == 6);
    for (std::size_t k = 0; k < 6; ++k) {
      CHECK(back.state.population[k].genes == state.population[k].genes);
      CHECK(back.state.population[k].sigma == state.population[k].sigma);
      CHECK(back.state.population[k].fitness() == state.population[k].fitness());
      CHECK(back.state.population[k].evaluation.terms == state.population[k].evaluation.terms);
    }
    CHECK(back.state.history.size() == 4);
    CHECK(back.state.history[2].best_terms == state.history[2].best_terms);
    CHECK(back.state.best->genes == state.best->genes);
    CHECK(back.state.best->generation == state.best->generation);
    CHECK(back.state.cma_fitness == state.cma_fitness);
    CHECK(format_gao(back.state, back.term_names) == text);

    // resuming from the file continues as the uninterrupted run
    Evolution resumed(back.state);
    ExitCriteria two;
    two.generations = 2;
    resumed.run(two, Evaluator(bowl), 1);
    CHECK(format_gao(resumed.state(), kTerms) == format_gao(run_for(optimizer, 6), kTerms));
  }
}

TEST_CASE("appendix C's abridged samples are refused where they leave lines out", "[gao]") {
  CHECK(test::error_text([] { read_gao_file(test::sample_path("appendix-c.gao")); }) ==
        test::sample_path("appendix-c.gao") +
            ":22: '.' stands for lines left out (appendix C prints its samples abridged): this is "
            "not a complete file");
  CHECK(test::error_text([] { read_gas_file(test::sample_path("appendix-c.gas")); }) ==
        test::sample_path("appendix-c.gas") +
            ":16: '.' stands for lines left out (appendix C prints its samples abridged): this is "
            "not a complete file");
}

TEST_CASE("a .gao that contradicts its header is an error at the line", "[gao]") {
  const std::string text = format_gao(run_for(OptimizerKind::GeneticAlgorithm, 1), kTerms);
  std::string vvector = text;
  vvector.replace(vvector.find("VVECTOR SIZE=30"), 15, "VVECTOR SIZE=31");
  CHECK(test::error_text([&] { parse_gao("p.gao", vvector); }) ==
        "p.gao:7: VVECTOR SIZE is POPULATION SIZE × GENE SIZE, 30, not 31");
  std::string genes = text;
  genes.replace(genes.find("GENE SIZE=5"), 11, "GENE SIZE=4");
  genes.replace(genes.find("VVECTOR SIZE=30"), 15, "VVECTOR SIZE=24");
  CHECK(test::error_text([&] { parse_gao("p.gao", genes); }) ==
        "p.gao:17: <GENES> holds more than the header's 4 values");
  std::string population = text;
  population.replace(population.find("POPULATION SIZE=6"), 17, "POPULATION SIZE=7");
  population.replace(population.find("VVECTOR SIZE=30"), 15, "VVECTOR SIZE=35");
  CHECK(test::error_text([&] {
          parse_gao("p.gao", population);
        }).find("expected chromosome 6 of the POPULATION SIZE=7 of line 3, found <SINEW>") !=
        std::string::npos);
}

TEST_CASE("header counts past 2^32 are errors, never wrapped into small ones", "[gao]") {
  // 4294967301 = 2^32 + 5 would read as 5 in 32 bits, and the file would read as if it said 5.
  std::string gao = format_gao(run_for(OptimizerKind::GeneticAlgorithm, 1), kTerms);
  gao.replace(gao.find("GENE SIZE=5"), 11, "GENE SIZE=4294967301");
  CHECK(test::error_text([&] { parse_gao("p.gao", gao); }) ==
        "p.gao:6: GENE SIZE must be at most 2147483647");
  std::string population = format_gao(run_for(OptimizerKind::GeneticAlgorithm, 1), kTerms);
  population.replace(population.find("POPULATION SIZE=6"), 17, "POPULATION SIZE=4294967302");
  CHECK(test::error_text([&] { parse_gao("p.gao", population); }) ==
        "p.gao:3: POPULATION SIZE must be at most 2147483647");
  // A count an int holds but the file does not: the values that follow are counted, and no
  // memory is set aside for the header's word.
  std::string huge = format_gao(run_for(OptimizerKind::GeneticAlgorithm, 1), kTerms);
  huge.replace(huge.find("GENE SIZE=5"), 11, "GENE SIZE=2000000000");
  huge.replace(huge.find("VVECTOR SIZE=30"), 15, "VVECTOR SIZE=12000000000");
  CHECK(test::error_text([&] { parse_gao("p.gao", huge); })
            .find("holds 5 values, the header says "
                  "2000000000") != std::string::npos);
}

TEST_CASE("a .gas holds one chromosome with its population's header", "[gao]") {
  const EvolutionState state = run_for(OptimizerKind::GeneticAlgorithm, 2);
  GasFile file;
  file.population_size = 6;
  file.id = 3;
  file.chromosome = *state.best;
  const std::string text = format_gas(file);
  CHECK(text.rfind("<HEADER>\nPOPULATION SIZE=6\nGENE SIZE=5\nVVECTOR "
                   "SIZE=30\n</HEADER>\n<CHROMOSOME ID=3>\n",
                   0) == 0);
  const GasFile back = parse_gas("best.gas", text);
  CHECK(back.id == 3);
  CHECK(back.chromosome.genes == state.best->genes);
  CHECK(back.chromosome.evaluation.terms == state.best->evaluation.terms);
  CHECK(format_gas(back) == text);
}
