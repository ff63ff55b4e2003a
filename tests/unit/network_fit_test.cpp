#include "lib/control/network_fit.h"

#include <catch2/catch.hpp>

#include "lib/core/error.h"

using namespace sinew;

namespace {

// A 3-5-2 network with small non-zero genes, and samples of a smooth map it can learn.
Network small_network(std::vector<Eigen::VectorXd>& inputs, std::vector<Eigen::VectorXd>& targets) {
  Network network({3, 5, 2});
  std::vector<double> genes(network.gene_count(true));
  for (std::size_t i = 0; i < genes.size(); ++i)
    genes[i] = 0.1 * std::sin(1.7 * static_cast<double>(i));
  network.set_genes(genes.data(), true);
  for (int s = 0; s < 40; ++s) {
    const Eigen::Vector3d x(std::sin(0.3 * s), std::cos(0.2 * s), 0.05 * s - 1);
    inputs.push_back(x);
    targets.push_back(Eigen::Vector2d(0.5 + 0.4 * std::tanh(x[0] - x[1]), 0.2 + 0.1 * x[2] * x[2]));
  }
  return network;
}

}  // namespace

TEST_CASE("the fit's gradient is the loss's, by back-propagation", "[network_fit]") {
  std::vector<Eigen::VectorXd> inputs, targets;
  Network network = small_network(inputs, targets);
  for (bool thresholds : {true, false}) {
    Eigen::VectorXd gradient;
    fit_loss(network, inputs, targets, thresholds, 1e-3, &gradient);
    std::vector<double> genes = network.genes(thresholds);
    REQUIRE(gradient.size() == static_cast<Eigen::Index>(genes.size()));
    for (std::size_t i = 0; i < genes.size(); i += 3) {
      Network plus = network, minus = network;
      std::vector<double> g = genes;
      g[i] += 1e-6;
      plus.set_genes(g.data(), thresholds);
      g[i] -= 2e-6;
      minus.set_genes(g.data(), thresholds);
      const double numeric = (fit_loss(plus, inputs, targets, thresholds, 1e-3, nullptr) -
                              fit_loss(minus, inputs, targets, thresholds, 1e-3, nullptr)) /
                             2e-6;
      CHECK(gradient[static_cast<Eigen::Index>(i)] == Approx(numeric).margin(1e-8));
    }
  }
}

TEST_CASE("a network fitted to targets it can reach comes close to them, the same every time",
          "[network_fit]") {
  std::vector<Eigen::VectorXd> inputs, targets;
  Network network = small_network(inputs, targets);
  Network again = network;
  const NetworkFitResult fit = fit_network(network, inputs, targets, true);
  CHECK(fit.final_loss < 0.01 * fit.initial_loss);
  CHECK(fit.final_loss < 1e-4);
  fit_network(again, inputs, targets, true);
  CHECK(again.genes(true) == network.genes(true));
  CHECK_THROWS_AS(fit_network(network, inputs, {}, true), Error);
}
