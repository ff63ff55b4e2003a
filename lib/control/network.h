#pragma once
// The controller network (thesis §5.5.3, fig. 5.8): a fully connected feed-forward network of
// sigmoid units with thresholds. The input layer scales each input (appendix C's .net gives
// every input neuron one weight and a threshold); every later layer (hidden ones, then the
// output) is fully connected to the one before it and squashes its net input with the
// sigmoid, so that the outputs are muscle activations in (0, 1) (§5.6).
//
// Net input with a threshold (eq. 5.39, with the threshold θ subtracted as in Negnevitsky,
// whom §5.5 follows): X_i = Σ_j w_ij x_j − θ_i. Input neuron j passes w_j x_j − θ_j on
// unsquashed (§5.5.3 puts the sigmoid in the hidden and output layers only); a network sinew
// makes has input weights 1 and thresholds 0, so that its input layer passes inputs on.
//
// Chromosome (§5.4.1: the synaptic weights are the genes): the connection weights of every
// layer after the input, layer by layer, neuron by neuron, each neuron's incoming weights in
// input order, followed by that neuron's threshold when thresholds are genes. Without
// thresholds a 27-30-8 network has 27·30 + 30·8 = 1050 genes (eq. 6.22, appendix C's .gao);
// with them 1088. The input layer's scaling is never a gene.

#include <vector>

#include <Eigen/Core>

namespace sinew {

// eq. 5.38: S = 1 / (1 + e^(−X)).
double sigmoid(double x);

// eq. 5.39 with a threshold: X = Σ_j w_j x_j − θ, for one neuron's incoming weights
// `weights` (#inputs) and inputs `x` (#inputs).
double net_input(const Eigen::VectorXd& weights, const Eigen::VectorXd& x, double threshold);

struct NetworkLayer {
  Eigen::MatrixXd weights;     // #neurons × #inputs: weights(i, j) from input j to neuron i
  Eigen::VectorXd thresholds;  // #neurons
};

class Network {
 public:
  // Layer sizes, input first, output last (at least two layers, each at least one neuron);
  // input weights 1, all other weights and every threshold 0. Anything else is an Error.
  explicit Network(const std::vector<int>& sizes);

  // Neurons per layer, input first.
  const std::vector<int>& sizes() const { return sizes_; }
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }

  // The input layer: input j enters as input_weights[j]·x_j − input_thresholds[j].
  Eigen::VectorXd& input_weights() { return input_weights_; }
  Eigen::VectorXd& input_thresholds() { return input_thresholds_; }
  const Eigen::VectorXd& input_weights() const { return input_weights_; }
  const Eigen::VectorXd& input_thresholds() const { return input_thresholds_; }
  // The layers after the input: layers()[0] the first hidden layer, the last the output.
  std::vector<NetworkLayer>& layers() { return layers_; }
  const std::vector<NetworkLayer>& layers() const { return layers_; }

  // eq. 5.41 through every layer: the outputs (#output_size, each in (0, 1)) for the inputs
  // `x` (#input_size). `work` is scratch space the caller may keep between calls.
  void evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& out,
                std::vector<Eigen::VectorXd>& work) const;
  Eigen::VectorXd evaluate(const Eigen::VectorXd& x) const;

  // The chromosome's length (eq. 6.22, plus the thresholds of every non-input neuron when
  // `thresholds` are genes).
  int gene_count(bool thresholds) const;
  // Reads the weights (and thresholds) from `genes` (#gene_count, laid out as above);
  // thresholds that are not genes are left as they are.
  void set_genes(const double* genes, bool thresholds);
  std::vector<double> genes(bool thresholds) const;

 private:
  std::vector<int> sizes_;
  Eigen::VectorXd input_weights_, input_thresholds_;
  std::vector<NetworkLayer> layers_;
};

}  // namespace sinew
