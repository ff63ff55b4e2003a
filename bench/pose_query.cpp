// pose-query's two costs: the scan of a frame table with the pose differential (eq. 5.24),
// and parsing the thesis motion format. Each is the median of several runs, against a
// baseline timed in the same run on the same data: a plain pass over the table's memory,
// and strtod over every number of the text.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bench/ratio.h"
#include "formats/vec.h"
#include "lib/motion/pose_search.h"

namespace {

using Clock = std::chrono::steady_clock;

double median_seconds(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    auto start = Clock::now();
    work();
    times.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// A finger-like 4-vector chain at frame f: flexion waves of different periods per joint and
// a slow abduction, so that poses repeat only approximately.
sinew::VectorChain finger_pose(std::size_t f) {
  double t = static_cast<double>(f);
  double abduction = 0.2 * std::sin(t * 0.0037);
  double bends[3] = {0.7 * (1 - std::cos(t * 0.011)), 0.9 * (1 - std::cos(t * 0.017)),
                     0.6 * (1 - std::cos(t * 0.023))};
  double lengths[4] = {0.09, 0.05, 0.025, 0.02};
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  double angle = 0;
  for (int i = 0; i < 4; ++i) {
    if (i > 0) angle += bends[i - 1];
    Eigen::Vector3d direction(-std::cos(angle) * std::cos(abduction), -std::sin(angle),
                              std::cos(angle) * std::sin(abduction));
    points.push_back(points.back() + lengths[i] * direction);
  }
  sinew::VectorChain chain = sinew::make_vector_chain(0, points, {}, "bench");
  chain.R_WR = Eigen::Matrix3d::Identity();
  return chain;
}

sinew::Motion finger_motion(std::size_t frames, std::size_t first = 0) {
  sinew::Motion motion;
  motion.frame_time = 1.0 / 30;
  motion.frames.reserve(frames);
  for (std::size_t f = 0; f < frames; ++f) {
    sinew::MotionFrame frame;
    frame.number = static_cast<long long>(first + f) + 1;
    frame.chains.push_back(finger_pose(first + f));
    motion.frames.push_back(std::move(frame));
  }
  return motion;
}

// A table of `frames` frames, built block by block so that the Motion never holds them all.
sinew::PoseTable finger_table(std::size_t frames) {
  sinew::PoseTable table;
  const std::size_t block = 65536;
  for (std::size_t first = 0; first < frames; first += block) {
    sinew::PoseTable part = sinew::make_pose_table(
        finger_motion(std::min(block, frames - first), first), sinew::PoseSpace::Global);
    table.vectors_per_frame = part.vectors_per_frame;
    table.frame_numbers.insert(table.frame_numbers.end(), part.frame_numbers.begin(),
                               part.frame_numbers.end());
    table.angles.insert(table.angles.end(), part.angles.begin(), part.angles.end());
  }
  return table;
}

// strtod over every number of the text (tag lines skipped): what a plain C parser costs.
double strtod_everything(const std::string& text) {
  double sum = 0;
  const char* p = text.c_str();
  while (*p) {
    if (*p == '<') {
      while (*p && *p != '\n') ++p;
    } else if (*p == ' ' || *p == '\n') {
      ++p;
    } else {
      char* end = nullptr;
      sum += std::strtod(p, &end);
      p = end > p ? end : p + 1;
    }
  }
  return sum;
}

}  // namespace

int main() {
  const std::size_t frames = std::size_t(1) << 20;
  const int runs = 7;
  sinew::PoseTable table = finger_table(frames);
  const double* query = table.frame_angles(123456);
  std::size_t matches = 0;
  double scan =
      median_seconds(runs, [&] { matches = sinew::find_poses(table, query, 0.015).size(); });
  volatile double sink = 0;
  double pass = median_seconds(runs, [&] {
    double sum = 0;
    for (double a : table.angles) sum += a;
    sink = sum;
  });
  std::printf(
      "pose-query scan: %zu frames of %zu vectors (%.0f MB of angles), median of %d runs, one "
      "thread\n",
      frames, table.vectors_per_frame, table.angles.size() * sizeof(double) / 1e6, runs);
  std::printf("  find_poses (delta 0.015, %zu matches)  %8.1f M frames/s  (%.2f ms)\n", matches,
              frames / scan / 1e6, scan * 1e3);
  std::printf(
      "  baseline: summing the table            %8.1f M frames/s  (%.2f ms); scan takes %.2fx its "
      "time\n",
      frames / pass / 1e6, pass * 1e3, scan / pass);
  sinew::bench::print_ratio("pose scan (find_poses) / summing the table", scan / pass, "×",
                            "a plain pass over the table's memory");

  const std::size_t text_frames = 50000;
  sinew::Motion motion = finger_motion(text_frames);
  double build = median_seconds(3, [&] {
    sink = static_cast<double>(
        sinew::make_pose_table(motion, sinew::PoseSpace::LocalRootFrame).frames());
  });
  std::printf("  building the table (angles once, local space)  %8.1f M frames/s\n",
              text_frames / build / 1e6);

  std::string text = sinew::format_vec(motion);
  const double megabytes = static_cast<double>(text.size()) / 1e6;
  double parse = median_seconds(5, [&] {
    sink = static_cast<double>(sinew::parse_vec("bench.vec", text).motion.frames.size());
  });
  double baseline = median_seconds(5, [&] { sink = strtod_everything(text); });
  std::printf("motion format parse: %zu frames, %.1f MB, median of 5 runs\n", text_frames,
              megabytes);
  std::printf("  parse_vec                   %8.1f MB/s  (%.0f ms)\n", megabytes / parse,
              parse * 1e3);
  std::printf("  baseline: strtod per number %8.1f MB/s  (%.0f ms); parse_vec is %.2fx its speed\n",
              megabytes / baseline, baseline * 1e3, baseline / parse);
  sinew::bench::print_ratio("parse speed, parse_vec / strtod", baseline / parse, "×",
                            "strtod over every number of the text");
  (void)sink;
  return 0;
}
