#include "formats/tracking_report.h"

#include <catch2/catch.hpp>

#include "lib/core/error.h"

using namespace sinew;

namespace {
const char* const kNote =
    "fingertip: in the world; fingertip_local: from the chain's root, in its root frame (judge a "
    "capture of another skeleton by it); start_*: frame 1, where the replay starts (start_bend: "
    "the largest); mean_activation: the effort\n";
}  // namespace

TEST_CASE("a tracking report has a line per bend and one for the fingertip", "[tracking_report]") {
  TrackingError error;
  error.joint_rms_degrees = {1.5, 2.25};
  error.fingertip_rms_mm = 3;
  error.chain_fingertip_rms_mm = {3};
  error.fingertip_local_rms_mm = 2.5;
  error.start_fingertip_mm = 0.125;
  error.start_bend_max_degrees = 0.5;
  CHECK(format_tracking_report(error, {{"MCP", "PIP", "DIP"}}, {"tip"}, 12, "clip.vec") ==
        std::string(
            "tracking error of the replay against clip.vec, RMS over frames 2-12\n"
            "what\trms\tunit\nPIP\t1.500\tdegrees\nDIP\t2.250\tdegrees\nfingertip\t3.000\tmm\n"
            "fingertip_local\t2.500\tmm\nstart_fingertip\t0.125\tmm\nstart_bend\t0.500\tdegrees\n"
            "mean_activation\t0.000\t-\n") +
            kNote);
}

TEST_CASE("with several chains the report has a fingertip line per chain's end, then all together",
          "[tracking_report]") {
  TrackingError error;
  error.joint_rms_degrees = {1, 2};
  error.fingertip_rms_mm = 5;
  error.chain_fingertip_rms_mm = {3, 6.5};
  CHECK(format_tracking_report(error, {{"MCP", "PIP"}, {"MCP2", "PIP2"}}, {"tip", "tip2"}, 3,
                               "hand.vec") ==
        std::string(
            "tracking error of the replay against hand.vec, RMS over frames 2-3\n"
            "what\trms\tunit\nPIP\t1.000\tdegrees\nPIP2\t2.000\tdegrees\n"
            "tip\t3.000\tmm\ntip2\t6.500\tmm\nfingertip\t5.000\tmm\nfingertip_local\t0.000\tmm\n"
            "start_fingertip\t0.000\tmm\nstart_bend\t0.000\tdegrees\n"
            "mean_activation\t0.000\t-\n") +
            kNote);
  CHECK_THROWS_AS(
      format_tracking_report(error, {{"MCP", "PIP"}, {"MCP2", "PIP2"}}, {"tip"}, 3, "hand.vec"),
      Error);
}

TEST_CASE("a tracking report of the tracker says what the muscles could not give",
          "[tracking_report]") {
  TrackingError error;
  error.joint_rms_degrees = {1};
  error.chain_fingertip_rms_mm = {0};
  error.mean_activation = 0.25;
  error.tracker = TrackerSummary{0.0123, 0.000456, 2, 10, 0.5};
  const std::string report = format_tracking_report(error, {{"MCP", "PIP"}}, {"tip"}, 10, "a.vec");
  CHECK(report.find(
            "mean_activation\t0.250\t-\nneeded_torque\t0.0123\tN·m\nunmet_torque\t0.000456\t"
            "N·m\nframes_unmet\t2/10\tframes\nsaturated\t0.500\tmuscles\n") != std::string::npos);
  CHECK(report.find("the tracker: needed_torque and unmet_torque") != std::string::npos);
}

TEST_CASE("a tracking report with the motion fitted onto the rig says what the rig cannot reach",
          "[tracking_report]") {
  TrackingError error;
  error.joint_rms_degrees = {1};
  error.fingertip_rms_mm = 7.5;
  error.chain_fingertip_rms_mm = {7.5};
  error.reachable = ReachableError{6.25, 12.5, 2.125};
  const std::string report = format_tracking_report(error, {{"MCP", "PIP"}}, {"tip"}, 10, "a.vec");
  CHECK(report.find("start_bend\t0.000\tdegrees\nreachable_fingertip\t6.250\tmm\nreachable_bend\t"
                    "12.500\tdegrees\nfingertip_to_reachable\t2.125\tmm\nmean_activation") !=
        std::string::npos);
  CHECK(report.find("fingertip_to_reachable: the replay against that fit") != std::string::npos);
  // Without the fit, none of it.
  error.reachable.reset();
  CHECK(format_tracking_report(error, {{"MCP", "PIP"}}, {"tip"}, 10, "a.vec").find("reachable") ==
        std::string::npos);
}
