#include "formats/tracking_report.h"

#include <cstdio>

#include "lib/core/error.h"

namespace sinew {
namespace {

std::string fixed(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", value);
  return text;
}

// Three significant digits, for quantities that span decades (torques).
std::string significant(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

}  // namespace

std::string format_tracking_report(const TrackingError& error,
                                   const std::vector<std::vector<std::string>>& chain_joints,
                                   const std::vector<std::string>& chain_ends, int frames,
                                   const std::string& motion) {
  std::vector<std::string> names;
  for (const std::vector<std::string>& chain : chain_joints) {
    for (std::size_t j = 1; j < chain.size(); ++j) names.push_back(chain[j]);
  }
  if (names.size() < error.joint_rms_degrees.size())
    throw Error("the tracking error has more bends than the chains have joints");
  std::string out = "tracking error of the replay against " + motion + ", RMS over frames 2-" +
                    std::to_string(frames) + "\n";
  out += "what\trms\tunit\n";
  for (std::size_t j = 0; j < error.joint_rms_degrees.size(); ++j) {
    out += names[j] + "\t" + fixed(error.joint_rms_degrees[j]) + "\tdegrees\n";
  }
  if (chain_ends.size() != error.chain_fingertip_rms_mm.size())
    throw Error("the tracking error's chains have no names");
  if (chain_ends.size() > 1) {
    for (std::size_t c = 0; c < chain_ends.size(); ++c) {
      out += chain_ends[c] + "\t" + fixed(error.chain_fingertip_rms_mm[c]) + "\tmm\n";
    }
  }
  out += "fingertip\t" + fixed(error.fingertip_rms_mm) + "\tmm\n";
  out += "fingertip_local\t" + fixed(error.fingertip_local_rms_mm) + "\tmm\n";
  if (error.fingertip_after_push_mm)
    out += "fingertip_after_push\t" + fixed(*error.fingertip_after_push_mm) + "\tmm\n";
  out += "start_fingertip\t" + fixed(error.start_fingertip_mm) + "\tmm\n";
  out += "start_bend\t" + fixed(error.start_bend_max_degrees) + "\tdegrees\n";
  if (error.reachable) {
    const ReachableError& r = *error.reachable;
    out += "reachable_fingertip\t" + fixed(r.fingertip_rms_mm) + "\tmm\n";
    out += "reachable_bend\t" + fixed(r.bend_max_rms_degrees) + "\tdegrees\n";
    out += "fingertip_to_reachable\t" + fixed(r.replay_fingertip_rms_mm) + "\tmm\n";
  }
  out += "mean_activation\t" + fixed(error.mean_activation) + "\t-\n";
  if (error.tracker) {
    const TrackerSummary& t = *error.tracker;
    out += "needed_torque\t" + significant(t.needed_torque_rms) + "\tN·m\n";
    out += "unmet_torque\t" + significant(t.unmet_torque_rms) + "\tN·m\n";
    out += "frames_unmet\t" + std::to_string(t.frames_unmet) + "/" + std::to_string(t.frames) +
           "\tframes\n";
    out += "saturated\t" + fixed(t.saturated_mean) + "\tmuscles\n";
  }
  if (error.object) {
    const ObjectError& o = *error.object;
    out += "object_position\t" + fixed(o.position_rms_mm) + "\tmm\n";
    out += "object_position_max\t" + fixed(o.position_max_mm) + "\tmm\n";
    out += "object_orientation\t" + fixed(o.orientation_rms_degrees) + "\tdegrees\n";
    out += "object_within_2cm\t" + fixed(o.within_fraction) + "\tframes\n";
    out += "object_dropped\t" + std::to_string(o.dropped_frame) + "\tframe\n";
    out += "object_held\t" + std::string(o.held ? "1" : "0") + "\t-\n";
    if (o.lifted) out += "object_lifted\t" + std::string(*o.lifted ? "1" : "0") + "\t-\n";
    if (o.before_lift_mm) out += "object_before_lift\t" + fixed(*o.before_lift_mm) + "\tmm\n";
    if (o.position_rms_after_push_mm)
      out += "object_position_after_push\t" + fixed(*o.position_rms_after_push_mm) + "\tmm\n";
  }
  out +=
      "fingertip: in the world; fingertip_local: from the chain's root, in its root frame (judge "
      "a capture of another skeleton by it); start_*: frame 1, where the replay starts "
      "(start_bend: the largest); mean_activation: the effort";
  if (error.fingertip_after_push_mm)
    out += "; fingertip_after_push: fingertip over the frames from the first push on";
  if (error.reachable) {
    out +=
        "; reachable_*: the motion fitted onto the rig within its joint limits (inverse "
        "kinematics, the root where the replay holds it: what the tracker follows) against the "
        "motion, the part the rig's joints cannot reach (reachable_bend: the largest joint's); "
        "fingertip_to_reachable: the replay against that fit";
  }
  if (error.tracker) {
    out +=
        "; the tracker: needed_torque and unmet_torque RMS over the frames, frames_unmet those "
        "missing more than a tenth, saturated the muscles at activation 1 per frame";
  }
  if (error.object) {
    out +=
        "; object_*: the object's frame against its captured path over every frame (RMS, "
        "_max the worst), object_within_2cm the share of frames within 2 cm, object_dropped the "
        "first frame 25 cm away (MyoDM's end of an episode; 0: none), object_held 1 where it "
        "never dropped and stayed within 2 cm on 80% of the frames, object_lifted (where the "
        "capture lifts the object 2 cm) 1 where the replay lifted it 2 cm too, object_before_lift "
        "its distance on the last frame before the capture raises it 5 mm (what the approach did)";
    if (error.object->position_rms_after_push_mm) out += ", _after_push from the push on";
  }
  out += "\n";
  return out;
}

}  // namespace sinew
