#include "lib/training/tracking_error.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "lib/core/error.h"

using namespace sinew;

TEST_CASE("tracking error: each chain's fingertip on its own, and all together",
          "[tracking_error]") {
  const VectorChain straight = make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, "a");
  const VectorChain bent = make_vector_chain(1, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {}, "b");
  Motion captured;
  captured.frames.resize(3);
  for (MotionFrame& frame : captured.frames) frame.chains = {straight, straight};
  // The second chain's tip is sqrt(2) m off in frame 2 of the two compared, the first's never.
  const std::vector<std::vector<VectorChain>> simulated = {
      {straight, straight}, {straight, bent}, {straight, straight}};
  const TrackingError error = tracking_error(captured, simulated);
  REQUIRE(error.chain_fingertip_rms_mm.size() == 2);
  CHECK(error.chain_fingertip_rms_mm[0] == 0);
  CHECK(error.chain_fingertip_rms_mm[1] == Approx(1000));  // sqrt(2 m² / 2 frames)
  CHECK(error.fingertip_rms_mm ==
        Approx(1000 * std::sqrt(0.5)));  // sqrt(2 m² / (2 frames · 2 chains))
  REQUIRE(error.joint_rms_degrees.size() == 2);
  CHECK(error.joint_rms_degrees[1] == Approx(90 / std::sqrt(2.0)));
  CHECK_THROWS_AS(
      tracking_error(captured, {{straight, straight}, {straight}, {straight, straight}}), Error);
}

TEST_CASE("tracking error: the fingertip from the chain's root in its root frame, and the start",
          "[tracking_error]") {
  // The replay stands 1 m to the side of the capture, else the same but in its first frame,
  // where its tip is bent up by 90° at the second joint.
  VectorChain captured_chain = make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, "a");
  VectorChain shifted = make_vector_chain(0, {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}}, {}, "b");
  VectorChain shifted_bent = make_vector_chain(0, {{0, 1, 0}, {1, 1, 0}, {1, 2, 0}}, {}, "c");
  captured_chain.R_WR = shifted.R_WR = shifted_bent.R_WR = Eigen::Matrix3d::Identity();
  Motion captured;
  captured.frames.resize(3);
  for (MotionFrame& frame : captured.frames) frame.chains = {captured_chain};
  const TrackingError error = tracking_error(captured, {{shifted_bent}, {shifted}, {shifted}});
  CHECK(error.fingertip_rms_mm == Approx(1000));
  CHECK(error.fingertip_local_rms_mm == 0);
  CHECK(error.start_fingertip_mm == Approx(1000 * std::sqrt(5.0)));  // (1, 2, 0) against (2, 0, 0)
  CHECK(error.start_bend_max_degrees == Approx(90));
}

TEST_CASE("reachable error: the fit against the capture, and the replay against the fit",
          "[tracking_error]") {
  const VectorChain straight = make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}, "a");
  const VectorChain bent = make_vector_chain(0, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {}, "a");
  Motion captured, fitted;
  captured.frames.resize(3);
  fitted.frames.resize(3);
  // The capture bends 90° in its last two frames; the fit reaches it in the last only, and the
  // replay stays straight.
  captured.frames[0].chains = fitted.frames[0].chains = fitted.frames[1].chains = {straight};
  captured.frames[1].chains = captured.frames[2].chains = fitted.frames[2].chains = {bent};
  const std::vector<std::vector<VectorChain>> replay = {{straight}, {straight}, {straight}};
  const ReachableError error = reachable_error(captured, fitted, replay);
  CHECK(error.fingertip_rms_mm == Approx(1000));  // sqrt(2 m² / 2 frames)
  CHECK(error.bend_max_rms_degrees == Approx(90 / std::sqrt(2.0)));
  CHECK(error.replay_fingertip_rms_mm == Approx(1000));  // frame 3 only
}
