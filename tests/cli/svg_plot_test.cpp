// The SVG line plotter (cli/src/report/svg_plot.hpp) of the reports, `slosh identify`, `slosh
// spectrum` and the campaign: data mapped to pixels by x_px = left + (x - x0) / (x1 - x0) * width
// (checked against coordinates worked out by hand), a polyline per series, escaped text, decade
// ticks on a logarithmic axis, a legend margin that fits long labels, and stacked panels.
#include "report/svg_plot.hpp"

#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshkit::cli::report {
namespace {

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++count;
  }
  return count;
}

TEST(SvgPlot, WritesAPolylinePerSeriesAndEscapesText) {
  const std::vector<Series> series = {series_of("m", Eigen::VectorXd::LinSpaced(10, 0, 1),
                                                Eigen::VectorXd::LinSpaced(10, 0, 2), "#000000"),
                                      series_of("p", Eigen::VectorXd::LinSpaced(10, 0, 1),
                                                Eigen::VectorXd::LinSpaced(10, 2, 0), "#ff0000",
                                                true)};
  const std::string svg = svg_line_plot(series, {"a <b>", "time [s]", "y"});
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("a &lt;b&gt;"), std::string::npos);
  EXPECT_EQ(count_of(svg, "<polyline"), 2U);
}

// 720 x 260 px, margins left 78, right 150 (legend), top 26, bottom 42: the plot area is 492 x
// 192 px; x and y in [0, 1] have ticks 0 .. 1, so (0, 0) is at (78, 218) and (1, 1) at (570, 26).
// A NaN point is left out. A 40-character label widens the right margin to 40 + 6.5 x 40 = 300 px,
// so (1, 1) moves to x = 720 - 300 = 420 and the label ends inside the 720 px.
TEST(SvgPlot, MapsDataToPixelsAndWidensTheLegendForLongLabels) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string svg =
      svg_line_plot({{"short", {0.0, 0.5, 1.0}, {0.0, nan, 1.0}, "", false}}, {"", "", ""});
  EXPECT_NE(svg.find("points=\"78.0,218.0 570.0,26.0 \""), std::string::npos) << svg;
  const std::string long_label(40, 'l');
  const std::string wide = svg_line_plot({{long_label, {0.0, 1.0}, {0.0, 1.0}, "", false}}, {});
  EXPECT_NE(wide.find("points=\"78.0,218.0 420.0,26.0 \""), std::string::npos) << wide;
}

// With y_range_series = 1 the first series, y in [0, 1], sets the axis: widened by a quarter of
// its span to [-0.25, 1.25], ticks every 0.5 from -0.5 to 1.5, so y = 0 is at 26 + 0.75 x 192 =
// 170 px and y = 1.5 at the top, 26 px. A second series rising to 3.5 at x = 0.5 and back to 0 at
// x = 1 leaves the band at x = 0.5 x 1.5 / 3.5 = 0.2143 (78 + 0.2143 x 492 = 183.4 px; the labels
// are short, so the plot is 492 px wide) and comes back at x = 0.7857 (464.6 px): two polylines
// ending on the edge, and its legend says so. A third series inside the band is drawn whole,
// without the mark.
TEST(SvgPlot, SeriesBeyondTheRangeOfTheFirstAreCutAtTheEdgeAndMarkedOffScale) {
  PlotOptions options;
  options.y_range_series = 1;
  const std::string svg = svg_line_plot({{"m", {0.0, 1.0}, {0.0, 1.0}, "", false},
                                         {"d", {0.0, 0.5, 1.0}, {0.0, 3.5, 0.0}, "", true},
                                         {"c", {0.0, 1.0}, {0.1, 0.9}, "", true}},
                                        options);
  EXPECT_NE(svg.find("points=\"78.0,170.0 570.0,74.0 \""), std::string::npos) << svg;
  EXPECT_NE(svg.find("points=\"78.0,170.0 183.4,26.0 \""), std::string::npos) << svg;
  EXPECT_NE(svg.find("points=\"464.6,26.0 570.0,170.0 \""), std::string::npos) << svg;
  EXPECT_EQ(count_of(svg, "<polyline"), 4U);
  EXPECT_NE(svg.find(">d (off scale)<"), std::string::npos);
  EXPECT_NE(svg.find(">c<"), std::string::npos);
  EXPECT_NE(svg.find(">m<"), std::string::npos);
}

TEST(SvgPlot, LogarithmicAxisHasDecadeTicksAndRejectsNonPositiveValues) {
  PlotOptions options;
  options.log_y = true;
  // 3e-5 .. 2e-2: the axis spans the whole decades 1e-5 .. 1e-1.
  std::vector<Series> series = {{"a", {0.0, 1.0}, {3e-5, 2e-2}, "", false}};
  const std::string svg = svg_line_plot(series, options);
  for (const char* tick : {">1e-5<", ">1e-4<", ">0.001<", ">1e-1<"}) {
    const bool expected = std::string(tick) != ">0.001<"; // decades are written 1e-N
    EXPECT_EQ(svg.find(tick) != std::string::npos, expected) << tick;
  }
  series.front().y[0] = 0.0;
  const std::string message =
      test_support::thrown_message<std::invalid_argument>([&] { svg_line_plot(series, options); });
  EXPECT_NE(message.find("value <= 0 on a logarithmic axis"), std::string::npos) << message;
}

// Two panels of 300 and 200 px: one 500 px document, the second panel drawn 300 px down.
TEST(SvgPlot, StackedPlotsShareOneDocumentOnePanelBelowTheOther) {
  LinePlot first;
  first.options.height = 300;
  first.series = {{"a", {0.0, 1.0}, {0.0, 1.0}, "", false}};
  LinePlot second = first;
  second.options.height = 200;
  second.options.width = 900;
  const std::string svg = svg_stacked_plots({first, second});
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"500\"", 0),
            0U)
      << svg.substr(0, 120);
  EXPECT_NE(svg.find("<g transform=\"translate(0,0)\">"), std::string::npos);
  EXPECT_NE(svg.find("<g transform=\"translate(0,300)\">"), std::string::npos);
  EXPECT_EQ(count_of(svg, "<polyline"), 2U);
  EXPECT_EQ(count_of(svg, "</svg>"), 1U);
}

} // namespace
} // namespace sloshkit::cli::report
