// A small self-contained SVG line plot (no plotting dependency): one panel per call, several
// series on shared axes with "nice" 1-2-5 ticks (or decades on a logarithmic y axis), a legend,
// axis labels with units.
#pragma once

#include <Eigen/Dense>

#include <iosfwd>
#include <string>
#include <vector>

namespace sloshkit::identify {

struct PlotSeries {
  std::string label;
  Eigen::VectorXd x;
  Eigen::VectorXd y;
  std::string colour = "#1f77b4";
  bool dashed = false;
};

struct PlotPanel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  bool log_y = false; // logarithmic y axis; every y value must then be positive
};

// Panels stacked vertically in one SVG document, each width x panel_height pixels.
void write_svg_plot(std::ostream& out, const std::vector<PlotPanel>& panels, int width = 900,
                    int panel_height = 300);

} // namespace sloshkit::identify
