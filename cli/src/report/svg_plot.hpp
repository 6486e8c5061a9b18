#pragma once
// SVG figures without a plotting dependency: line plots of histories and spectra ("nice" axis
// ticks, Heckbert 1990, "Nice numbers for graph labels"; whole decades on a logarithmic y axis),
// stacked into one document for the files of `slosh identify`, `slosh spectrum` and the
// campaign, or inline in the HTML reports; and a heat map of pad pressure over time.

#include <Eigen/Core>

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

/// A series of Eigen vectors (the identification histories and spectra).
Series series_of(const std::string& label, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                 const std::string& color = "", bool dashed = false);

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  int width = 720;
  int height = 260;
  bool log_y = false; ///< logarithmic y axis; every finite y value must then be positive
  /// The y axis spans the first `y_range_series` series only, widened by a quarter of their span
  /// on each side (0: every series); the others are clipped to it and their legend entries say
  /// "off scale" where they leave it, so one diverging model does not flatten the measured
  /// history it is drawn against.
  std::size_t y_range_series = 0;
};

/// One line plot: its options and its series.
struct LinePlot {
  PlotOptions options;
  std::vector<Series> series;
};

/// Series are thinned to at most ~1500 points each, keeping every bucket's min and max so peaks
/// survive; non-finite points are left out. Throws std::invalid_argument for a value <= 0 on a
/// logarithmic axis.
std::string svg_line_plot(const std::vector<Series>& series, const PlotOptions& options);

/// The plots stacked vertically in one standalone SVG document on a white background.
std::string svg_stacked_plots(const std::vector<LinePlot>& plots);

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
