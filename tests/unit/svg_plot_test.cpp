#include <catch2/catch.hpp>

#include "formats/svg_plot.h"
#include "lib/core/error.h"

using namespace sinew;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("an SVG plot has one panel and one line per series, on a shared time axis") {
  TimePlot plot;
  plot.title = "forefinger <test>";
  plot.times = {0, 0.5, 1};
  plot.series = {{"flexor", {0, 1, 0.5}}, {"extensor", {1, 0, 2}}};
  const std::string svg = format_svg_plot(plot);
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(count(svg, "<polyline") == 2);
  CHECK(svg.find(">flexor</text>") != std::string::npos);
  CHECK(svg.find("forefinger &lt;test&gt;") != std::string::npos);
  // Panel 1 spans y 40–110, x 150–700: (0, 0) (0.5, 1) (1, 0.5).
  CHECK(svg.find("points=\"150,110 425,40 700,75\"") != std::string::npos);
  // Values beyond y_max are clipped to the panel's top (panel 2: y 122–192).
  CHECK(svg.find("points=\"150,122 425,192 700,122\"") != std::string::npos);
  CHECK(svg.find(">0.4</text>") != std::string::npos);  // a time tick, every 0.2 s
  CHECK(svg.find("</svg>") != std::string::npos);
}

TEST_CASE("an SVG plot refuses a series that does not match the times") {
  TimePlot plot;
  plot.times = {0, 1};
  plot.series = {{"flexor", {0}}};
  CHECK_THROWS_AS(format_svg_plot(plot), Error);
}

TEST_CASE("a plot of columns makes one series per name") {
  const TimePlot plot = plot_of_columns("a", {"x", "y"}, {0, 1},
                                        {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.3, 0.4)});
  REQUIRE(plot.series.size() == 2);
  CHECK(plot.series[1].name == "y");
  CHECK(plot.series[1].values == std::vector<double>{0.2, 0.4});
  CHECK_THROWS_AS(plot_of_columns("a", {"x"}, {0}, {Eigen::Vector2d(0, 0)}), Error);
}
