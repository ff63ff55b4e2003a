#include "lib/control/network.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "lib/core/error.h"

using sinew::Network;

TEST_CASE("sigmoid, eq. 5.38", "[network]") {
  CHECK(sinew::sigmoid(0) == 0.5);
  CHECK(sinew::sigmoid(std::log(3.0)) == Approx(0.75));  // 1 / (1 + 1/3)
  CHECK(sinew::sigmoid(-std::log(3.0)) == Approx(0.25));
}

TEST_CASE("net input with a threshold, eq. 5.39", "[network]") {
  Eigen::VectorXd w(2), x(2);
  w << 1, 2;
  x << 3, 4;
  CHECK(sinew::net_input(w, x, 1) == 10);  // 1·3 + 2·4 − 1
}

TEST_CASE("a 2-1-1 network computes eq. 5.41 layer by layer", "[network]") {
  Network net({2, 1, 1});
  net.layers()[0].weights << std::log(3.0), 0;
  net.layers()[1].weights << 4;
  net.layers()[1].thresholds << 3;
  Eigen::VectorXd x(2);
  x << 1, 5;
  // hidden: S(ln 3·1 + 0·5) = 0.75; output: S(4·0.75 − 3) = S(0) = 0.5
  CHECK(net.evaluate(x)[0] == Approx(0.5));
  // the input layer scales: w·x − θ, unsquashed
  net.input_weights() << 2, 1;
  net.input_thresholds() << 1, 0;  // input 0 enters as 2·1 − 1 = 1: no change
  CHECK(net.evaluate(x)[0] == Approx(0.5));
  net.input_thresholds() << 2, 0;  // enters as 0: hidden S(0) = 0.5, output S(2 − 3)
  CHECK(net.evaluate(x)[0] == Approx(sinew::sigmoid(-1)));
}

TEST_CASE("the thesis's forefinger network has 1050 genes (appendix C's GENE SIZE)", "[network]") {
  Network net({27, 30, 8});
  CHECK(net.gene_count(false) == 27 * 30 + 30 * 8);
  CHECK(net.gene_count(false) == 1050);
  CHECK(net.gene_count(true) == 1050 + 30 + 8);
  // table 6.2's whole hand: 135 inputs, 47 hidden, 40 outputs
  CHECK(Network({135, 47, 40}).gene_count(false) == 8225);
}

TEST_CASE("genes are laid out neuron by neuron, thresholds after each neuron's weights",
          "[network]") {
  Network net({2, 2, 1});
  const std::vector<double> plain = {1, 2, 3, 4, 5, 6};
  net.set_genes(plain.data(), false);
  CHECK(net.layers()[0].weights(0, 1) == 2);
  CHECK(net.layers()[0].weights(1, 0) == 3);
  CHECK(net.layers()[1].weights(0, 1) == 6);
  CHECK(net.layers()[0].thresholds.isZero());
  CHECK(net.genes(false) == plain);

  const std::vector<double> with = {1, 2, 10, 3, 4, 20, 5, 6, 30};
  net.set_genes(with.data(), true);
  CHECK(net.layers()[0].thresholds[1] == 20);
  CHECK(net.layers()[1].thresholds[0] == 30);
  CHECK(net.layers()[1].weights(0, 0) == 5);
  CHECK(net.genes(true) == with);
  // without threshold genes, the thresholds stay as they are
  net.set_genes(plain.data(), false);
  CHECK(net.layers()[0].thresholds[1] == 20);
}

TEST_CASE("a network must have layers with neurons and take its own input size", "[network]") {
  CHECK_THROWS_AS(Network({3}), sinew::Error);
  CHECK_THROWS_AS(Network({3, 0, 2}), sinew::Error);
  Network net({3, 2});
  CHECK_THROWS_WITH(net.evaluate(Eigen::VectorXd::Zero(2)), "the network takes 3 inputs, given 2");
}
