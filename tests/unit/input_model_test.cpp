#include "lib/control/input_model.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "error_text.h"

using namespace sinew;

namespace {

VectorChain chain_through(const std::vector<Eigen::Vector3d>& points) {
  return make_vector_chain(0, points, {}, "test");
}

}  // namespace

TEST_CASE("per frame, a chain of n vectors gives 3(n − 1) pose numbers or 3 end-effector ones",
          "[input_model]") {
  CHECK(chain_feature_count(InputKind::PoseVectors, 4) == 9);
  CHECK(chain_feature_count(InputKind::EndEffector, 4) == 3);
  CHECK(test::error_text([] { chain_feature_count(InputKind::PoseVectors, 1); }) ==
        "a chain of 1 vector(s) gives no input: the first vector only sets the local frame");
}

TEST_CASE("the window is t + lead − (w − 1 − k)s, held at the clip's ends", "[input_model]") {
  InputModel model;  // w = 3, s = 1, lead 0
  CHECK(window_frame(model, 5, 0, 100) == 3);
  CHECK(window_frame(model, 5, 1, 100) == 4);
  CHECK(window_frame(model, 5, 2, 100) == 5);
  CHECK(window_frame(model, 0, 0, 100) == 0);
  CHECK(window_frame(model, 120, 2, 100) == 99);
  model.spacing = 15;
  CHECK(window_frame(model, 20, 0, 100) == 0);
  CHECK(window_frame(model, 20, 1, 100) == 5);
  CHECK(window_frame(model, 40, 0, 100) == 10);
  model.lead = 1;
  CHECK(window_frame(model, 40, 2, 100) == 41);
  CHECK(window_frame(model, 99, 2, 100) == 99);
}

TEST_CASE("input counts: 27 for the thesis's forefinger predictor", "[input_model]") {
  InputModel model;
  CHECK(input_count(model, {4}, 8) == 27);
  model.state_feedback = true;
  CHECK(input_count(model, {4}, 8) == 36);
  model.recurrent = true;
  CHECK(input_count(model, {4}, 8) == 44);
  model.velocity_feedback = true;
  CHECK(input_count(model, {4}, 8) == 53);
  model.relative_window = true;  // the window's numbers, relative: no more of them
  CHECK(input_count(model, {4}, 8) == 53);
  CHECK(reads_simulated_pose(model));
  InputModel relative;
  relative.relative_window = true;
  CHECK(reads_simulated_pose(relative));
  CHECK_FALSE(reads_simulated_pose(InputModel()));
  InputModel end;
  end.kind = InputKind::EndEffector;
  CHECK(input_count(end, {4}, 8) == 9);  // §6.4.2: three temporal end-effector positions
  CHECK(input_count(InputModel(), {4, 4, 4, 4, 4}, 40) == 135);  // table 6.2's whole hand
  InputModel bad;
  bad.window = 0;
  CHECK(test::error_text([&] { check_input_model(bad); }) ==
        "the input window must hold at least one frame, not 0");
}

TEST_CASE("pose inputs are unit directions in the root vector's frame", "[input_model]") {
  // root along x; then 2 along y; then 1 along x
  const VectorChain chain = chain_through({{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {4, 2, 0}});
  double f[6];
  chain_features(chain, InputKind::PoseVectors, PoseSpace::LocalRootVector, f);
  CHECK(Eigen::Map<Eigen::VectorXd>(f, 6).isApprox(
      (Eigen::VectorXd(6) << 0, 1, 0, 1, 0, 0).finished()));

  const Eigen::Map<Eigen::VectorXd> at_rest(f, 6);

  // turned about global Y and moved: the same inputs in the root vector's frame
  const auto turn = [](const Eigen::Isometry3d& X, bool with_frame) {
    VectorChain turned =
        chain_through({X * Eigen::Vector3d(0, 0, 0), X * Eigen::Vector3d(3, 0, 0),
                       X * Eigen::Vector3d(3, 2, 0), X * Eigen::Vector3d(4, 2, 0)});
    if (with_frame) turned.R_WR = X.linear();
    return turned;
  };
  double g[6];
  const Eigen::Map<Eigen::VectorXd> moved(g, 6);
  const Eigen::Isometry3d yaw =
      Eigen::Translation3d(1, -2, 5) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY());
  chain_features(turn(yaw, false), InputKind::PoseVectors, PoseSpace::LocalRootVector, g);
  CHECK(moved.isApprox(at_rest, 1e-12));
  // turned about any axis: the same inputs in the root bone's frame R_WR, not in W
  const Eigen::Isometry3d any = Eigen::Translation3d(1, -2, 5) *
                                Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  chain_features(turn(any, true), InputKind::PoseVectors, PoseSpace::LocalRootFrame, g);
  CHECK(moved.isApprox(at_rest, 1e-12));
  chain_features(turn(any, true), InputKind::PoseVectors, PoseSpace::Global, g);
  CHECK_FALSE(moved.isApprox(at_rest, 1e-3));
}

TEST_CASE("the end-effector input is V_end − V_root over the chain's length, eq. 6.24",
          "[input_model]") {
  const VectorChain straight = chain_through({{0, 0, 0}, {1, 0, 0}, {1, 0.03, 0}, {1, 0.07, 0}});
  double f[3];
  chain_features(straight, InputKind::EndEffector, PoseSpace::LocalRootVector, f);
  CHECK(Eigen::Vector3d(f[0], f[1], f[2]).isApprox(Eigen::Vector3d(0, 1, 0)));
  const VectorChain bent = chain_through({{0, 0, 0}, {1, 0, 0}, {1, 0.03, 0}, {1.04, 0.03, 0}});
  chain_features(bent, InputKind::EndEffector, PoseSpace::LocalRootVector, f);
  CHECK(Eigen::Vector3d(f[0], f[1], f[2]).isApprox(Eigen::Vector3d(0.04, 0.03, 0) / 0.07));
}
