#include "lib/control/muscle_tracker.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "forefinger_sample.h"
#include "formats/motion_input.h"
#include "lib/control/start_pose.h"
#include "lib/motion/rig_motion.h"
#include "lib/simulation/replay_motion.h"
#include "lib/simulation/simulate.h"
#include "lib/training/tracking_error.h"

using namespace sinew;

namespace {

Motion sample_clip(long long first, long long last) {
  MotionConversion conversion;
  conversion.options.chains = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};
  conversion.options.first_frame = first;
  conversion.options.last_frame = last;
  return read_motion_as_vectors(test::sample_path("forefinger.bvh"), conversion).motion;
}

}  // namespace

TEST_CASE("the tracker makes the sample finger follow its clip, and says what it could not give",
          "[muscle_tracker]") {
  const Rig rig = test::forefinger_rig();
  const Motion clip = sample_clip(30, 90);
  const std::vector<std::vector<std::string>> chains = end_effector_chains(rig);
  const std::vector<IkFrame> fit = fit_rig_to_capture(rig, clip, chains, "clip");
  const double frame_time = *clip.frame_time;
  MuscleTracker tracker(rig, captured_coordinate_curves(rig, fit, frame_time, 8), frame_time,
                        MuscleModel::ViaPoint, TrackerSettings());
  SimulateSettings settings;
  settings.physics.frame_rate = 1 / frame_time;
  settings.frames = static_cast<int>(clip.frames.size());
  settings.start_positions = start_coordinates(rig, clip.frames.front(), StartPose::Captured);
  const Replay replay = simulate(rig, tracker, settings);
  const Motion replayed = replay_vectors(rig, replay, chains);
  std::vector<std::vector<VectorChain>> simulated;
  for (const MotionFrame& frame : replayed.frames) simulated.push_back(frame.chains);
  const TrackingError error = tracking_error(clip, simulated);
  for (double bend : error.joint_rms_degrees) CHECK(bend < 0.5);
  CHECK(error.fingertip_rms_mm < 1);
  // Every frame tracked, the muscles giving nearly all that was needed.
  REQUIRE(tracker.frames().size() == clip.frames.size());
  double needed = 0, unmet = 0;
  for (const TrackedFrame& frame : tracker.frames()) {
    needed += frame.needed_torque;
    unmet += frame.unmet_torque;
    CHECK(frame.saturated + frame.idle <= static_cast<int>(rig.muscles.size()));
  }
  CHECK(unmet < 0.1 * needed);
  // Activations in [0, 1], flexors and extensors not both held high.
  for (const Eigen::VectorXd& a : replay.activations)
    CHECK((a.array() >= 0 && a.array() <= 1).all());
  CHECK(mean_activation(replay.activations) < 0.3);
}
