#pragma once
// Line graphs over time as SVG, written by hand: the activation–time graphs of the thesis
// (fig. 6.12–6.15), one panel per series, stacked, on a shared time axis. See
// formats/svg-plot.md.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace sinew {

// A further line in a series' panel (the capture beside its replay), drawn under the series' own.
struct PlotLine {
  std::string name;            // for the legend
  std::vector<double> values;  // one per time
  std::string colour = "#d9822b";
  bool dashed = false;
};

struct PlotSeries {
  std::string name;
  std::vector<double> values;  // one per time
  std::vector<PlotLine> others;
  // The panel's own vertical range (nullopt: the plot's): `fit_range` sets one round range
  // that holds every line.
  std::optional<std::pair<double, double>> range;
};

// A range of round numbers (ticks of 1, 2 or 5 × 10ⁿ) holding every value of `series`'s lines,
// at least `least` wide.
std::pair<double, double> fit_range(const PlotSeries& series, double least);

struct TimePlot {
  std::string title;
  std::string x_label = "time (s)";
  std::string y_label = "activation";
  double y_min = 0, y_max = 1;  // every panel's vertical range; values outside are clipped
  std::vector<double> times;    // increasing: s, or whatever x_label says
  std::vector<PlotSeries> series;
  // The lines' names and colours under the title (the series' own line first, "#1f5fbf");
  // empty: none.
  std::vector<std::pair<std::string, std::string>> legend;
};

// A plot of `values` (one vector per time, one value per name): series i is component i,
// named names[i]. A vector of another length is an Error.
TimePlot plot_of_columns(const std::string& title, const std::vector<std::string>& names,
                         const std::vector<double>& times,
                         const std::vector<Eigen::VectorXd>& values);

// The SVG text of `plot`. A series whose length differs from the times is an Error.
std::string format_svg_plot(const TimePlot& plot);

}  // namespace sinew
