#include "formats/svg_plot.h"

#include <algorithm>
#include <cmath>

#include "formats/numbers.h"
#include "lib/core/error.h"
#include "lib/core/xml_text.h"

namespace sinew {
namespace {

// Layout, in SVG user units (pixels).
constexpr double kWidth = 720;
constexpr double kLeft = 150, kRight = 20;  // the left margin holds the series names
constexpr double kTop = 40, kBottom = 45;
constexpr double kPanelHeight = 70, kPanelGap = 12;

// Coordinates rounded to 0.01: small files that diff cleanly.
std::string coordinate(double value) { return format_double(std::round(value * 100) / 100); }

std::string text_element(double x, double y, const std::string& anchor, const std::string& text,
                         const std::string& extra = "") {
  return "<text x=\"" + coordinate(x) + "\" y=\"" + coordinate(y) + "\" text-anchor=\"" + anchor +
         "\"" + extra + ">" + xml_escaped(text) + "</text>\n";
}

std::string line_element(double x1, double y1, double x2, double y2, const std::string& style) {
  return "<line x1=\"" + coordinate(x1) + "\" y1=\"" + coordinate(y1) + "\" x2=\"" +
         coordinate(x2) + "\" y2=\"" + coordinate(y2) + "\" " + style + "/>\n";
}

// A tick spacing of 1, 2 or 5 times a power of ten giving about `count` ticks over `span`.
double tick_step(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double factor : {1.0, 2.0, 5.0}) {
    if (factor * power >= raw) return factor * power;
  }
  return 10 * power;
}

// The polyline of `values` in a panel.
template <class X, class Y>
std::string polyline(const std::vector<double>& times, const std::vector<double>& values, X x_of,
                     Y y_of, const std::string& style) {
  std::string points;
  for (std::size_t i = 0; i < times.size(); ++i)
    points += (i ? " " : "") + coordinate(x_of(times[i])) + "," + coordinate(y_of(values[i]));
  return "<polyline fill=\"none\" " + style + " points=\"" + points + "\"/>\n";
}

}  // namespace

std::pair<double, double> fit_range(const PlotSeries& series, double least) {
  double low = INFINITY, high = -INFINITY;
  auto take = [&](const std::vector<double>& values) {
    for (double v : values) {
      if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
    }
  };
  take(series.values);
  for (const PlotLine& line : series.others) take(line.values);
  if (!(low <= high)) return {0, least};
  const double middle = (low + high) / 2;
  low = std::min(low, middle - least / 2);
  high = std::max(high, middle + least / 2);
  const double step = tick_step(high - low, 2);
  return {std::floor(low / step) * step, std::ceil(high / step) * step};
}

TimePlot plot_of_columns(const std::string& title, const std::vector<std::string>& names,
                         const std::vector<double>& times,
                         const std::vector<Eigen::VectorXd>& values) {
  TimePlot plot;
  plot.title = title;
  plot.times = times;
  for (const std::string& name : names) plot.series.push_back({name, {}, {}, {}});
  for (const Eigen::VectorXd& row : values) {
    if (row.size() != static_cast<Eigen::Index>(names.size()))
      throw Error("a plot row does not have one value per series");
    for (std::size_t i = 0; i < names.size(); ++i)
      plot.series[i].values.push_back(row[static_cast<Eigen::Index>(i)]);
  }
  return plot;
}

std::string format_svg_plot(const TimePlot& plot) {
  for (const PlotSeries& series : plot.series) {
    if (series.values.size() != plot.times.size()) {
      throw Error("plot series " + series.name + " has " + std::to_string(series.values.size()) +
                  " values for " + std::to_string(plot.times.size()) + " times");
    }
    for (const PlotLine& line : series.others) {
      if (line.values.size() != plot.times.size())
        throw Error("plot line " + line.name + " of " + series.name + " has " +
                    std::to_string(line.values.size()) + " values for " +
                    std::to_string(plot.times.size()) + " times");
    }
  }
  const std::size_t panels = std::max<std::size_t>(plot.series.size(), 1);
  const double height = kTop + kBottom + panels * kPanelHeight + (panels - 1) * kPanelGap;
  const double t0 = plot.times.empty() ? 0 : plot.times.front();
  const double t1 = plot.times.empty() ? 1 : std::max(plot.times.back(), t0 + 1e-9);
  const double plot_width = kWidth - kLeft - kRight;
  auto x_of = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * plot_width; };

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + coordinate(kWidth) +
         "\" height=\"" + coordinate(height) + "\" viewBox=\"0 0 " + coordinate(kWidth) + " " +
         coordinate(height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!plot.title.empty())
    svg += text_element(kWidth / 2, 22, "middle", plot.title, " font-size=\"14\"");
  double legend_x = kLeft;
  for (const auto& [name, colour] : plot.legend) {
    svg += line_element(legend_x, 33, legend_x + 16, 33,
                        "stroke=\"" + colour + "\" stroke-width=\"1.5\"");
    svg += text_element(legend_x + 20, 36, "start", name, " font-size=\"10\"");
    legend_x += 28 + 6.5 * static_cast<double>(name.size());
  }

  for (std::size_t p = 0; p < plot.series.size(); ++p) {
    const PlotSeries& series = plot.series[p];
    const double top = kTop + p * (kPanelHeight + kPanelGap);
    const double bottom = top + kPanelHeight;
    const double y_min = series.range ? series.range->first : plot.y_min;
    const double y_max = series.range ? series.range->second : plot.y_max;
    const double y_span = y_max > y_min ? y_max - y_min : 1;
    auto y_of = [&](double v) {
      const double clipped = std::clamp(v, y_min, y_min + y_span);
      return bottom - (clipped - y_min) / y_span * kPanelHeight;
    };
    svg += "<g>\n";
    svg += "<rect x=\"" + coordinate(kLeft) + "\" y=\"" + coordinate(top) + "\" width=\"" +
           coordinate(plot_width) + "\" height=\"" + coordinate(kPanelHeight) +
           "\" fill=\"none\" stroke=\"#999\"/>\n";
    svg += text_element(kLeft - 8, top + kPanelHeight / 2 + 4, "end", series.name);
    svg += text_element(kLeft - 3, top + 4, "end", format_double(y_min + y_span),
                        " font-size=\"9\" fill=\"#666\"");
    svg += text_element(kLeft - 3, bottom, "end", format_double(y_min),
                        " font-size=\"9\" fill=\"#666\"");
    if (!plot.times.empty()) {
      for (const PlotLine& line : series.others) {
        svg += polyline(plot.times, line.values, x_of, y_of,
                        "stroke=\"" + line.colour + "\" stroke-width=\"1.2\"" +
                            (line.dashed ? " stroke-dasharray=\"4 3\"" : ""));
      }
      svg += polyline(plot.times, series.values, x_of, y_of,
                      "stroke=\"#1f5fbf\" stroke-width=\"1.2\"");
    }
    svg += "</g>\n";
  }

  // The shared time axis under the last panel.
  const double axis_y = height - kBottom;
  const double step = tick_step(t1 - t0, 8);
  for (long long k = static_cast<long long>(std::ceil(t0 / step - 1e-9));
       k * step <= t1 + 1e-9 * step; ++k) {
    const double t = std::round(k * step * 1e6) / 1e6;  // 0.3, not 0.30000000000000004
    const double x = x_of(t);
    svg += line_element(x, axis_y, x, axis_y + 4, "stroke=\"#666\"");
    svg += text_element(x, axis_y + 16, "middle", format_double(t));
  }
  svg += text_element(kLeft + plot_width / 2, height - 8, "middle", plot.x_label);
  svg += text_element(
      14, kTop + (height - kTop - kBottom) / 2, "middle", plot.y_label,
      " transform=\"rotate(-90 14 " + coordinate(kTop + (height - kTop - kBottom) / 2) + ")\"");
  svg += "</svg>\n";
  return svg;
}

}  // namespace sinew
