#include "lib/control/network.h"

#include <cmath>
#include <string>

#include "lib/core/error.h"

namespace sinew {

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

double net_input(const Eigen::VectorXd& weights, const Eigen::VectorXd& x, double threshold) {
  return weights.dot(x) - threshold;
}

Network::Network(const std::vector<int>& sizes) : sizes_(sizes) {
  if (sizes.size() < 2) throw Error("a network needs at least an input and an output layer");
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    if (sizes[l] < 1) throw Error("layer " + std::to_string(l) + " of the network has no neurons");
  }
  input_weights_ = Eigen::VectorXd::Ones(sizes.front());
  input_thresholds_ = Eigen::VectorXd::Zero(sizes.front());
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    layers_.push_back(
        {Eigen::MatrixXd::Zero(sizes[l], sizes[l - 1]), Eigen::VectorXd::Zero(sizes[l])});
  }
}

void Network::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& out,
                       std::vector<Eigen::VectorXd>& work) const {
  if (x.size() != input_size()) {
    throw Error("the network takes " + std::to_string(input_size()) + " inputs, given " +
                std::to_string(x.size()));
  }
  work.resize(layers_.size());
  Eigen::VectorXd* previous = &work[0];
  *previous = input_weights_.cwiseProduct(x) - input_thresholds_;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    Eigen::VectorXd& next = (l + 1 == layers_.size()) ? out : work[l + 1];
    // eq. 5.39 for every neuron of the layer at once, then eq. 5.38 (together eq. 5.41).
    next.noalias() = layers_[l].weights * *previous;
    next -= layers_[l].thresholds;
    for (Eigen::Index i = 0; i < next.size(); ++i) next[i] = sigmoid(next[i]);
    previous = &next;
  }
}

Eigen::VectorXd Network::evaluate(const Eigen::VectorXd& x) const {
  Eigen::VectorXd out;
  std::vector<Eigen::VectorXd> work;
  evaluate(x, out, work);
  return out;
}

int Network::gene_count(bool thresholds) const {
  int count = 0;
  for (std::size_t l = 1; l < sizes_.size(); ++l)
    count += sizes_[l] * (sizes_[l - 1] + (thresholds ? 1 : 0));
  return count;
}

void Network::set_genes(const double* genes, bool thresholds) {
  for (NetworkLayer& layer : layers_) {
    for (Eigen::Index i = 0; i < layer.weights.rows(); ++i) {
      for (Eigen::Index j = 0; j < layer.weights.cols(); ++j) layer.weights(i, j) = *genes++;
      if (thresholds) layer.thresholds[i] = *genes++;
    }
  }
}

std::vector<double> Network::genes(bool thresholds) const {
  std::vector<double> out;
  out.reserve(gene_count(thresholds));
  for (const NetworkLayer& layer : layers_) {
    for (Eigen::Index i = 0; i < layer.weights.rows(); ++i) {
      for (Eigen::Index j = 0; j < layer.weights.cols(); ++j) out.push_back(layer.weights(i, j));
      if (thresholds) out.push_back(layer.thresholds[i]);
    }
  }
  return out;
}

}  // namespace sinew
