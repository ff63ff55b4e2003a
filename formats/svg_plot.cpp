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

}  // namespace

TimePlot plot_of_columns(const std::string& title, const std::vector<std::string>& names,
                         const std::vector<double>& times,
                         const std::vector<Eigen::VectorXd>& values) {
  TimePlot plot;
  plot.title = title;
  plot.times = times;
  for (const std::string& name : names) plot.series.push_back({name, {}});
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
  }
  const std::size_t panels = std::max<std::size_t>(plot.series.size(), 1);
  const double height = kTop + kBottom + panels * kPanelHeight + (panels - 1) * kPanelGap;
  const double t0 = plot.times.empty() ? 0 : plot.times.front();
  const double t1 = plot.times.empty() ? 1 : std::max(plot.times.back(), t0 + 1e-9);
  const double plot_width = kWidth - kLeft - kRight;
  auto x_of = [&](double t) { return kLeft + (t - t0) / (t1 - t0) * plot_width; };
  const double y_span = plot.y_max > plot.y_min ? plot.y_max - plot.y_min : 1;

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + coordinate(kWidth) +
         "\" height=\"" + coordinate(height) + "\" viewBox=\"0 0 " + coordinate(kWidth) + " " +
         coordinate(height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!plot.title.empty())
    svg += text_element(kWidth / 2, 22, "middle", plot.title, " font-size=\"14\"");

  for (std::size_t p = 0; p < plot.series.size(); ++p) {
    const PlotSeries& series = plot.series[p];
    const double top = kTop + p * (kPanelHeight + kPanelGap);
    const double bottom = top + kPanelHeight;
    auto y_of = [&](double v) {
      const double clipped = std::clamp(v, plot.y_min, plot.y_min + y_span);
      return bottom - (clipped - plot.y_min) / y_span * kPanelHeight;
    };
    svg += "<g>\n";
    svg += "<rect x=\"" + coordinate(kLeft) + "\" y=\"" + coordinate(top) + "\" width=\"" +
           coordinate(plot_width) + "\" height=\"" + coordinate(kPanelHeight) +
           "\" fill=\"none\" stroke=\"#999\"/>\n";
    svg += text_element(kLeft - 8, top + kPanelHeight / 2 + 4, "end", series.name);
    svg += text_element(kLeft - 3, top + 4, "end", format_double(plot.y_min + y_span),
                        " font-size=\"9\" fill=\"#666\"");
    svg += text_element(kLeft - 3, bottom, "end", format_double(plot.y_min),
                        " font-size=\"9\" fill=\"#666\"");
    if (!plot.times.empty()) {
      std::string points;
      for (std::size_t i = 0; i < plot.times.size(); ++i) {
        points += (i ? " " : "") + coordinate(x_of(plot.times[i])) + "," +
                  coordinate(y_of(series.values[i]));
      }
      svg += "<polyline fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.2\" points=\"" + points +
             "\"/>\n";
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
