// SVG line plots: axes with 1-2-5 ticks (whole decades on a logarithmic y axis), polylines
// decimated to at most ~2000 points per series (min/max per pixel column are kept, so peaks
// survive), legend.
#include "sloshkit/identify/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

double nice_step(double span, int target_ticks) {
  const double raw = span / target_ticks;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
  return nice * magnitude;
}

std::string escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '&':
      out += "&amp;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string number(double value) {
  std::ostringstream s;
  s << std::setprecision(4) << value;
  return s.str();
}

// A logarithmic panel as a linear one of log10(y), so ticks, decimation and the legend are shared.
PlotPanel log10_of_y(const PlotPanel& panel) {
  PlotPanel logarithmic = panel;
  for (PlotSeries& s : logarithmic.series) {
    if (s.y.size() > 0 && !(s.y.minCoeff() > 0.0)) {
      throw std::invalid_argument("SVG plot: series '" + s.label +
                                  "' has a value <= 0 on a logarithmic axis");
    }
    s.y = s.y.array().log10().matrix();
  }
  return logarithmic;
}

// "1e-4" for the decade -4 (1 and 10 written out).
std::string decade_label(double exponent) {
  const long e = std::lround(exponent);
  return e == 0 ? "1" : e == 1 ? "10" : "1e" + std::to_string(e);
}

} // namespace

void write_svg_plot(std::ostream& out, const std::vector<PlotPanel>& panels, int width,
                    int panel_height) {
  const int height = panel_height * static_cast<int>(panels.size());
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" "
      << "font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double left = 80.0;
  const double right = 20.0;
  const double top = 30.0;
  const double bottom = 45.0;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const PlotPanel panel = panels[p].log_y ? log10_of_y(panels[p]) : panels[p];
    const double y0 = static_cast<double>(p) * panel_height;
    double x_min = std::numeric_limits<double>::infinity();
    double x_max = -x_min;
    double y_min = x_min;
    double y_max = -x_min;
    for (const PlotSeries& s : panel.series) {
      if (s.x.size() != s.y.size()) {
        throw std::invalid_argument("SVG plot: series '" + s.label +
                                    "' has x and y of different "
                                    "lengths");
      }
      if (s.x.size() == 0) {
        continue;
      }
      x_min = std::min(x_min, s.x.minCoeff());
      x_max = std::max(x_max, s.x.maxCoeff());
      y_min = std::min(y_min, s.y.minCoeff());
      y_max = std::max(y_max, s.y.maxCoeff());
    }
    if (!std::isfinite(x_min)) {
      continue;
    }
    if (!(x_max > x_min)) {
      x_max = x_min + 1.0;
    }
    if (!(y_max > y_min)) {
      y_max = y_min + 1.0;
    }
    if (panel.log_y) { // whole decades
      y_min = std::floor(y_min);
      y_max = std::max(std::ceil(y_max), y_min + 1.0);
    } else {
      const double pad = 0.05 * (y_max - y_min);
      y_min -= pad;
      y_max += pad;
    }
    const double plot_w = width - left - right;
    const double plot_h = panel_height - top - bottom;
    auto sx = [&](double x) { return left + (x - x_min) / (x_max - x_min) * plot_w; };
    auto sy = [&](double y) { return y0 + top + (y_max - y) / (y_max - y_min) * plot_h; };
    out << "<text x=\"" << width / 2 << "\" y=\"" << y0 + 18
        << "\" text-anchor=\"middle\" font-weight=\"bold\">" << escape(panel.title) << "</text>\n";
    out << "<rect x=\"" << left << "\" y=\"" << y0 + top << "\" width=\"" << plot_w
        << "\" height=\"" << plot_h << "\" fill=\"none\" stroke=\"black\"/>\n";
    const double x_step = nice_step(x_max - x_min, 8);
    for (double t = std::ceil(x_min / x_step) * x_step; t <= x_max + 1e-9 * x_step; t += x_step) {
      out << "<line x1=\"" << sx(t) << "\" y1=\"" << y0 + top << "\" x2=\"" << sx(t) << "\" y2=\""
          << y0 + top + plot_h << "\" stroke=\"#dddddd\"/>\n<text x=\"" << sx(t) << "\" y=\""
          << y0 + top + plot_h + 15 << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
    }
    const double y_step = panel.log_y ? std::max(1.0, std::round(nice_step(y_max - y_min, 6)))
                                      : nice_step(y_max - y_min, 5);
    for (double v = std::ceil(y_min / y_step) * y_step; v <= y_max + 1e-9 * y_step; v += y_step) {
      out << "<line x1=\"" << left << "\" y1=\"" << sy(v) << "\" x2=\"" << left + plot_w
          << "\" y2=\"" << sy(v) << "\" stroke=\"#dddddd\"/>\n<text x=\"" << left - 5 << "\" y=\""
          << sy(v) + 4 << "\" text-anchor=\"end\">" << (panel.log_y ? decade_label(v) : number(v))
          << "</text>\n";
    }
    out << "<text x=\"" << left + plot_w / 2 << "\" y=\"" << y0 + panel_height - 8
        << "\" text-anchor=\"middle\">" << escape(panel.x_label) << "</text>\n";
    out << "<text transform=\"translate(15," << y0 + top + plot_h / 2
        << ") rotate(-90)\" text-anchor=\"middle\">" << escape(panel.y_label) << "</text>\n";
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const PlotSeries& series = panel.series[s];
      const Eigen::Index n = series.x.size();
      const Eigen::Index stride = std::max<Eigen::Index>(1, n / 1000);
      out << "<polyline fill=\"none\" stroke=\"" << series.colour << "\" stroke-width=\"1.5\""
          << (series.dashed ? " stroke-dasharray=\"6,3\"" : "") << " points=\"";
      for (Eigen::Index k = 0; k < n; k += stride) {
        // Keep the extremes of each decimated block so that peaks are drawn.
        const Eigen::Index end = std::min(n, k + stride);
        Eigen::Index lo = k;
        Eigen::Index hi = k;
        for (Eigen::Index j = k; j < end; ++j) {
          lo = series.y(j) < series.y(lo) ? j : lo;
          hi = series.y(j) > series.y(hi) ? j : hi;
        }
        const Eigen::Index first = std::min(lo, hi);
        const Eigen::Index second = std::max(lo, hi);
        out << sx(series.x(first)) << "," << sy(series.y(first)) << " ";
        if (second != first) {
          out << sx(series.x(second)) << "," << sy(series.y(second)) << " ";
        }
      }
      out << "\"/>\n";
      const double ly = y0 + top + 15 + 16 * static_cast<double>(s);
      out << "<line x1=\"" << left + plot_w - 170 << "\" y1=\"" << ly - 4 << "\" x2=\""
          << left + plot_w - 145 << "\" y2=\"" << ly - 4 << "\" stroke=\"" << series.colour
          << "\" stroke-width=\"2\"" << (series.dashed ? " stroke-dasharray=\"6,3\"" : "")
          << "/>\n<text x=\"" << left + plot_w - 140 << "\" y=\"" << ly << "\">"
          << escape(series.label) << "</text>\n";
    }
  }
  out << "</svg>\n";
}

} // namespace sloshkit::identify
