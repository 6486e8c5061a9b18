#pragma once
// Inline SVG figures for the HTML reports: line plots of histories (with "nice" axis ticks,
// Heckbert 1990, "Nice numbers for graph labels") and a heat map of pad pressure over time.

#include <string>
#include <vector>

namespace sloshkit::cli::report {

struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string color; ///< CSS colour; empty = from the palette
  bool dashed = false;
};

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 720;
  int height = 260;
};

/// Series are thinned to at most ~1500 points each, keeping every bucket's min and max so peaks
/// survive.
std::string svg_line_plot(const std::vector<Series>& series, const PlotOptions& options);

/// Rows = pads (labels), columns = time samples; colour = value on a diverging scale symmetric
/// about 0. Time is binned to at most 160 columns (each bin shows its largest-magnitude value).
std::string svg_heat_map(const std::vector<double>& time,
                         const std::vector<std::vector<double>>& rows,
                         const std::vector<std::string>& row_labels, const std::string& title,
                         const std::string& unit, double display_scale);

/// A diverging colour for `value` on the scale [-peak, peak]: white at 0, red at +peak, blue at
/// -peak (clamped beyond), as "#rrggbb".
std::string diverging_colour(double value, double peak);

/// Ticks covering [low, high]: about `target` nice round values.
std::vector<double> nice_ticks(double low, double high, int target);

std::string html_escape(const std::string& text);

} // namespace sloshkit::cli::report
