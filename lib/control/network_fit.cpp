#include "lib/control/network_fit.h"

#include <nlopt.h>

#include "lib/core/error.h"

namespace sinew {

namespace {

// The samples side by side: a column each.
Eigen::MatrixXd columns(const std::vector<Eigen::VectorXd>& vectors) {
  Eigen::MatrixXd m(vectors.front().size(), static_cast<Eigen::Index>(vectors.size()));
  for (std::size_t s = 0; s < vectors.size(); ++s) m.col(static_cast<Eigen::Index>(s)) = vectors[s];
  return m;
}

// L and (where asked) its gradient, every sample at once: the layers' outputs as matrices.
double batch_loss(const Network& network, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y,
                  bool thresholds, double ridge, Eigen::VectorXd* gradient) {
  const std::vector<NetworkLayer>& layers = network.layers();
  const double per_sample = 1.0 / static_cast<double>(X.cols());
  std::vector<Eigen::MatrixXd> A(layers.size() + 1);  // A[0]: the input layer's output
  A[0] = (X.array().colwise() * network.input_weights().array()).colwise() -
         network.input_thresholds().array();
  for (std::size_t l = 0; l < layers.size(); ++l) {
    A[l + 1] = layers[l].weights * A[l];
    A[l + 1].colwise() -= layers[l].thresholds;
    A[l + 1] = A[l + 1].unaryExpr([](double z) { return sigmoid(z); });
  }
  const Eigen::MatrixXd error = A.back() - Y;
  const std::vector<double> genes = network.genes(thresholds);
  const Eigen::Map<const Eigen::VectorXd> g(genes.data(), static_cast<Eigen::Index>(genes.size()));
  const double per_gene = ridge / static_cast<double>(genes.size());
  const double loss = per_sample * error.squaredNorm() + per_gene * g.squaredNorm();
  if (!gradient) return loss;
  // δ of the output layer: dL/dy · σ'(z), σ' = y(1 − y); back through the sigmoid layers to
  // the linear input layer.
  std::vector<Eigen::MatrixXd> dW(layers.size());
  std::vector<Eigen::VectorXd> dtheta(layers.size());
  Eigen::MatrixXd delta =
      2 * per_sample * error.array() * A.back().array() * (1 - A.back().array());
  for (std::size_t l = layers.size(); l-- > 0;) {
    dW[l] = delta * A[l].transpose();
    dtheta[l] = -delta.rowwise().sum();
    if (l == 0) break;
    delta = (layers[l].weights.transpose() * delta).array() * A[l].array() * (1 - A[l].array());
  }
  gradient->resize(g.size());
  Eigen::Index at = 0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    for (Eigen::Index i = 0; i < dW[l].rows(); ++i) {
      for (Eigen::Index j = 0; j < dW[l].cols(); ++j) (*gradient)[at++] = dW[l](i, j);
      if (thresholds) (*gradient)[at++] = dtheta[l][i];
    }
  }
  *gradient += 2 * per_gene * g;
  return loss;
}

}  // namespace

double fit_loss(const Network& network, const std::vector<Eigen::VectorXd>& inputs,
                const std::vector<Eigen::VectorXd>& targets, bool thresholds, double ridge,
                Eigen::VectorXd* gradient) {
  return batch_loss(network, columns(inputs), columns(targets), thresholds, ridge, gradient);
}

namespace {

struct FitData {
  Network* network;
  Eigen::MatrixXd X, Y;  // the inputs and targets, a column each
  bool thresholds;
  double ridge;
  int evaluations = 0;
};

double nlopt_loss(unsigned n, const double* x, double* grad, void* data) {
  FitData& fit = *static_cast<FitData*>(data);
  fit.network->set_genes(x, fit.thresholds);
  ++fit.evaluations;
  Eigen::VectorXd gradient;
  const double loss =
      batch_loss(*fit.network, fit.X, fit.Y, fit.thresholds, fit.ridge, grad ? &gradient : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = gradient;
  return loss;
}

}  // namespace

NetworkFitResult fit_network(Network& network, const std::vector<Eigen::VectorXd>& inputs,
                             const std::vector<Eigen::VectorXd>& targets, bool thresholds,
                             const NetworkFitSettings& settings) {
  if (inputs.empty() || inputs.size() != targets.size()) {
    throw Error("a network fit needs as many targets as inputs, at least one");
  }
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    if (inputs[s].size() != network.input_size() || targets[s].size() != network.output_size()) {
      throw Error("a network fit's inputs and targets must have the network's sizes");
    }
  }
  std::vector<double> genes = network.genes(thresholds);
  FitData data{&network, columns(inputs), columns(targets), thresholds, settings.ridge};
  NetworkFitResult result;
  result.initial_loss = fit_loss(network, inputs, targets, thresholds, settings.ridge, nullptr);
  nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(genes.size()));
  if (!opt) throw Error("NLopt: cannot make an L-BFGS optimiser");
  nlopt_set_min_objective(opt, nlopt_loss, &data);
  nlopt_set_maxeval(opt, settings.iterations);
  nlopt_set_ftol_rel(opt, 1e-10);
  nlopt_set_vector_storage(
      opt, 10);  // L-BFGS memory: NLopt's heuristic keeps far more, at O(n) each per step
  double loss = result.initial_loss;
  const nlopt_result status = nlopt_optimize(opt, genes.data(), &loss);
  nlopt_destroy(opt);
  // A stop at the evaluation bound, or where rounding stalls the line search, keeps the best point.
  if (status < 0 && status != NLOPT_ROUNDOFF_LIMITED) {
    throw Error("NLopt's L-BFGS failed (status " + std::to_string(static_cast<int>(status)) + ")");
  }
  network.set_genes(genes.data(), thresholds);
  result.final_loss = fit_loss(network, inputs, targets, thresholds, settings.ridge, nullptr);
  result.evaluations = data.evaluations;
  return result;
}

}  // namespace sinew
