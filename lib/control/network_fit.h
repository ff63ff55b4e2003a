#pragma once
// A network fitted to targets (supervised learning): the genes (its weights, and its thresholds
// where they are genes; network.h's chromosome) that minimise
//   L = (1/S) Σ_s ‖net(x_s) − y_s‖² + ridge · ‖genes‖² / G
// over S samples and G genes, from the network's current genes, by L-BFGS (NLopt's, a
// well-kept implementation) with the gradient by back-propagation. The same inputs give the
// same genes, bit for bit.

#include <vector>

#include <Eigen/Core>

#include "lib/control/network.h"

namespace sinew {

struct NetworkFitSettings {
  int iterations = 2000;  // L-BFGS iterations at most
  double ridge = 1e-6;    // the weight penalty (keeps a net on targets of 0 or 1 finite)
};

struct NetworkFitResult {
  double initial_loss = 0, final_loss = 0;  // L before and after
  int evaluations = 0;                      // of L and its gradient
};

// L and its gradient with respect to the genes (#gene_count(thresholds)) at the network's genes.
double fit_loss(const Network& network, const std::vector<Eigen::VectorXd>& inputs,
                const std::vector<Eigen::VectorXd>& targets, bool thresholds, double ridge,
                Eigen::VectorXd* gradient);

// Fits `network` to `targets` (one per input, #output_size each), its genes set to the fit.
// Inputs and targets of other sizes, or none, are an Error.
NetworkFitResult fit_network(Network& network, const std::vector<Eigen::VectorXd>& inputs,
                             const std::vector<Eigen::VectorXd>& targets, bool thresholds,
                             const NetworkFitSettings& settings = {});

}  // namespace sinew
