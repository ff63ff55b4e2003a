#include "lib/evolution/genetic_operators.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "lib/evolution/genetic_algorithm.h"
#include "lib/evolution/random_streams.h"

using namespace sinew;

TEST_CASE("learning rates, eq. 5.10-5.11", "[genetic_operators]") {
  CHECK(gene_learning_rate(16) == Approx(1 / std::sqrt(8.0)));       // 1/√(2·4)
  CHECK(chromosome_learning_rate(8) == Approx(0.25));                // 1/√16
  CHECK(gene_learning_rate(1050) == Approx(0.12422).epsilon(1e-4));  // 1/√(2·32.40)
}

TEST_CASE("fitness scaling makes signed fitness a wheel with room for the worst",
          "[genetic_operators]") {
  const std::vector<double> scaled = scale_fitness({-3, -1, -2, -5});
  // (F − F_worst)/(F_best − F_worst) + 1/N
  CHECK(scaled[0] == Approx(0.5 + 0.25));
  CHECK(scaled[1] == Approx(1.25));
  CHECK(scaled[3] == Approx(0.25));
  CHECK(scale_fitness({2, 2, 2}) == std::vector<double>{1, 1, 1});
}

TEST_CASE("the roulette wheel, eq. 5.5-5.7", "[genetic_operators]") {
  // sections of 10%, 30%, 60%
  const std::vector<double> f = {1, 3, 6};
  CHECK(roulette_pick(f, 0.0) == 0);
  CHECK(roulette_pick(f, 0.099) == 0);
  CHECK(roulette_pick(f, 0.1) == 1);
  CHECK(roulette_pick(f, 0.39) == 1);
  CHECK(roulette_pick(f, 0.4) == 2);
  CHECK(roulette_pick(f, 0.999999) == 2);
  CHECK(roulette_pick({1, 0}, 0.9999999999) == 0);  // a zero section is never picked
}

TEST_CASE("single-point crossover", "[genetic_operators]") {
  std::vector<double> child = {1, 2, 3, 4};
  single_point_crossover(child, {5, 6, 7, 8}, 1);
  CHECK(child == std::vector<double>{1, 6, 7, 8});
}

TEST_CASE("Gaussian mutation, eq. 5.8-5.9", "[genetic_operators]") {
  // no gene mutated: nothing changes
  std::vector<double> genes = {1, 2, 3}, sigma = {0.1, -0.2, 0.3};
  Random random(7);
  gaussian_mutation(genes, sigma, 0, 1e-6, random);
  CHECK(genes == std::vector<double>{1, 2, 3});
  CHECK(sigma == std::vector<double>{0.1, -0.2, 0.3});

  // every gene: by hand, with the same draws
  Random a(11), b(11);
  gaussian_mutation(genes, sigma, 1, 1e-6, a);
  const double tau = gene_learning_rate(3), tau_prime = chromosome_learning_rate(3);
  const double global = tau_prime * b.normal();
  std::vector<double> expected_sigma = {0.1, 0.2, 0.3}, expected = {1, 2, 3};
  for (int i = 0; i < 3; ++i) {
    b.uniform();
    expected_sigma[i] *= std::exp(global + tau * b.normal());
    expected[i] += expected_sigma[i] * b.normal();
  }
  for (int i = 0; i < 3; ++i) {
    CHECK(sigma[i] == Approx(expected_sigma[i]));
    CHECK(genes[i] == Approx(expected[i]));
  }

  // the floor holds
  std::vector<double> tiny = {0}, tiny_sigma = {1e-30};
  Random c(3);
  gaussian_mutation(tiny, tiny_sigma, 1, 1e-4, c);
  CHECK(tiny_sigma[0] == 1e-4);
}

TEST_CASE("elites: a rounded fraction, at least one", "[genetic_operators]") {
  CHECK(elite_count(0.1, 50) == 5);
  CHECK(elite_count(0.01, 50) == 1);
  CHECK(elite_count(0, 50) == 0);
  CHECK(elite_count(1, 50) == 50);
}

TEST_CASE("random streams depend on their whole key only", "[genetic_operators]") {
  Random a = random_stream(1, 2, 3, StreamPurpose::Mutation);
  Random b = random_stream(1, 2, 3, StreamPurpose::Mutation);
  Random c = random_stream(1, 2, 4, StreamPurpose::Mutation);
  Random d = random_stream(1, 3, 3, StreamPurpose::Mutation);
  const double x = a.uniform();
  CHECK(x == b.uniform());
  CHECK(x != c.uniform());
  CHECK(x != d.uniform());
}
