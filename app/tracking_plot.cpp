#include "app/tracking_plot.h"

#include <cmath>

#include "lib/core/error.h"
#include "lib/training/tracking_error.h"

namespace sinew {
namespace {

constexpr const char* kReplay = "#1f5fbf";  // the series' own line (svg_plot.cpp)
constexpr const char* kCapture = "#d9822b";
constexpr const char* kReach = "#4a9a4a";
constexpr double kDegrees = 180 / M_PI;

// Every bend of every chain of each frame, in degrees: [bend][frame].
std::vector<std::vector<double>> bends_over_time(const Motion& motion) {
  std::vector<std::vector<double>> bends;
  for (const MotionFrame& frame : motion.frames) {
    std::size_t b = 0;
    for (const VectorChain& chain : frame.chains) {
      for (double bend : chain_bends(chain)) {
        if (b == bends.size()) bends.emplace_back();
        bends[b++].push_back(bend * kDegrees);
      }
    }
  }
  return bends;
}

}  // namespace

TimePlot tracking_plot(const std::string& title, const Motion& captured, const Motion& replayed,
                       const Motion& reachable, const std::vector<std::string>& bend_names,
                       const std::vector<double>& times,
                       const std::vector<double>& object_error_mm) {
  const std::size_t frames = times.size();
  if (captured.frames.size() != frames || replayed.frames.size() != frames ||
      (!reachable.frames.empty() && reachable.frames.size() != frames))
    throw Error("the tracking plot compares the replay with the motion frame by frame");
  const auto capture = bends_over_time(captured), replay = bends_over_time(replayed);
  const auto reach = bends_over_time(reachable);
  if (replay.size() != capture.size() || bend_names.size() < capture.size())
    throw Error("the tracking plot's chains differ between the capture and the replay");
  TimePlot plot;
  plot.title = title;
  plot.y_label = "bend (degrees); error (mm)";
  plot.times = times;
  plot.legend = {{"replay", kReplay}, {"capture", kCapture}};
  bool reach_shown = false;
  for (std::size_t b = 0; b < capture.size(); ++b) {
    PlotSeries series{bend_names[b] + " (°)", replay[b], {{"capture", capture[b], kCapture}}, {}};
    double apart = 0;  // the fit against the capture, at worst
    for (std::size_t f = 0; b < reach.size() && f < frames; ++f)
      apart = std::max(apart, std::abs(reach[b][f] - capture[b][f]));
    if (apart > 0.5) {
      series.others.push_back({"reach", reach[b], kReach, true});
      reach_shown = true;
    }
    series.range = fit_range(series, 10);
    plot.series.push_back(std::move(series));
  }
  if (reach_shown) plot.legend.push_back({"what the rig can reach", kReach});
  PlotSeries tips{"fingertip (mm)", {}, {}, {}};
  for (std::size_t f = 0; f < frames; ++f) {
    const auto& a = captured.frames[f].chains;
    const auto& b = replayed.frames[f].chains;
    if (a.size() != b.size()) throw Error("the tracking plot's chains differ from frame to frame");
    double sum = 0;
    for (std::size_t c = 0; c < a.size(); ++c) sum += (b[c].endnode - a[c].endnode).squaredNorm();
    tips.values.push_back(a.empty() ? 0 : std::sqrt(sum / static_cast<double>(a.size())) * 1e3);
  }
  tips.range = fit_range(tips, 1);
  tips.range->first = 0;
  plot.series.push_back(std::move(tips));
  if (!object_error_mm.empty()) {
    PlotSeries object{"object (mm)", object_error_mm, {}, {}};
    object.range = fit_range(object, 10);
    object.range->first = 0;
    plot.series.push_back(std::move(object));
  }
  return plot;
}

}  // namespace sinew
