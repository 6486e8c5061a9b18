// SVG line plots and heat maps (see svg_plot.hpp). Everything is drawn in user units equal to
// pixels; data are mapped by x_px = left + (x - x0) / (x1 - x0) * plot_width, y likewise, flipped.
// A logarithmic y axis is drawn as a linear axis of log10(y), so thinning and legend are shared.
#include "report/svg_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sloshkit::cli::report {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};

std::string number(double value, const char* format = "%.4g") {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

double nice_number(double value, bool round) {
  const double exponent = std::floor(std::log10(value));
  const double fraction = value / std::pow(10.0, exponent);
  double nice = 10.0;
  if (round) {
    nice = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
  } else {
    nice = fraction <= 1.0 ? 1.0 : fraction <= 2.0 ? 2.0 : fraction <= 5.0 ? 5.0 : 10.0;
  }
  return nice * std::pow(10.0, exponent);
}

/// Indices to keep: per bucket the first, the min and the max sample.
std::vector<std::size_t> thin(const std::vector<double>& y, std::size_t buckets) {
  std::vector<std::size_t> keep;
  if (y.size() <= 3 * buckets) {
    keep.resize(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) {
      keep[i] = i;
    }
    return keep;
  }
  const std::size_t per = (y.size() + buckets - 1) / buckets;
  for (std::size_t start = 0; start < y.size(); start += per) {
    const std::size_t end = std::min(y.size(), start + per);
    std::size_t lo = start;
    std::size_t hi = start;
    for (std::size_t i = start; i < end; ++i) {
      lo = y[i] < y[lo] ? i : lo;
      hi = y[i] > y[hi] ? i : hi;
    }
    keep.push_back(start);
    keep.push_back(std::min(lo, hi));
    keep.push_back(std::max(lo, hi));
  }
  keep.push_back(y.size() - 1);
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  return keep;
}

using Point = std::array<double, 2>;

/// The polyline through `points` cut to the band y0 <= y <= y1 (Liang & Barsky 1984 in y alone):
/// the runs that lie inside, each begun where a segment enters the band (a run ended by leaving it
/// is closed when the next one begins). Sets `cut` when any part lay outside.
std::vector<std::vector<Point>> runs_within_band(const std::vector<Point>& points, double y0,
                                                 double y1, bool& cut) {
  std::vector<std::vector<Point>> runs;
  std::vector<Point> run;
  const auto inside = [&](const Point& p) { return p[1] >= y0 && p[1] <= y1; };
  if (points.size() == 1 && inside(points.front())) {
    runs.push_back(points);
  }
  cut = points.size() == 1 && !inside(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point& a = points[i - 1];
    const Point& b = points[i];
    const double dy = b[1] - a[1];
    double t0 = 0.0;
    double t1 = 1.0;
    if (dy == 0.0) {
      t1 = inside(a) ? 1.0 : -1.0;
    } else {
      const double ta = (y0 - a[1]) / dy;
      const double tb = (y1 - a[1]) / dy;
      t0 = std::max(t0, std::min(ta, tb));
      t1 = std::min(t1, std::max(ta, tb));
    }
    const auto at = [&](double t) { return Point{a[0] + t * (b[0] - a[0]), a[1] + t * dy}; };
    if (t0 > 0.0 || t1 < 1.0) {
      cut = true;
    }
    if (t0 > t1) {
      continue;
    }
    if (run.empty() || t0 > 0.0) {
      if (!run.empty()) {
        runs.push_back(std::move(run));
      }
      run = {at(t0)};
    }
    run.push_back(at(t1));
  }
  if (!run.empty()) {
    runs.push_back(std::move(run));
  }
  return runs;
}

} // namespace

std::string diverging_colour(double value, double peak) {
  const double s = std::clamp(value / peak, -1.0, 1.0);
  const int fade = static_cast<int>(255.0 * (1.0 - std::abs(s)));
  char text[16];
  if (s >= 0.0) {
    std::snprintf(text, sizeof text, "#ff%02x%02x", fade, fade);
  } else {
    std::snprintf(text, sizeof text, "#%02x%02xff", fade, fade);
  }
  return text;
}

std::string html_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
    case '<':
      escaped += "&lt;";
      break;
    case '>':
      escaped += "&gt;";
      break;
    case '&':
      escaped += "&amp;";
      break;
    case '"':
      escaped += "&quot;";
      break;
    default:
      escaped += c;
    }
  }
  return escaped;
}

std::vector<double> nice_ticks(double low, double high, int target) {
  if (!(high > low)) {
    const double pad = low == 0.0 ? 1.0 : std::abs(low) * 0.1;
    low -= pad;
    high += pad;
  }
  const double range = nice_number(high - low, false);
  const double step = nice_number(range / std::max(1, target - 1), true);
  std::vector<double> ticks;
  for (double tick = std::floor(low / step) * step; tick <= high + 0.5 * step; tick += step) {
    ticks.push_back(std::abs(tick) < 1e-12 * step ? 0.0 : tick);
  }
  return ticks;
}

Series series_of(const std::string& label, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                 const std::string& color, bool dashed) {
  return {label, std::vector<double>(x.data(), x.data() + x.size()),
          std::vector<double>(y.data(), y.data() + y.size()), color, dashed};
}

namespace {

/// The series of a logarithmic panel as log10(y).
std::vector<Series> log10_of_y(const std::vector<Series>& series) {
  std::vector<Series> logarithmic = series;
  for (Series& s : logarithmic) {
    for (double& y : s.y) {
      if (std::isfinite(y) && !(y > 0.0)) {
        throw std::invalid_argument("SVG plot: series '" + s.label +
                                    "' has a value <= 0 on a logarithmic axis");
      }
      y = std::log10(y);
    }
  }
  return logarithmic;
}

/// "1e-4" for the decade -4 (1 and 10 written out).
std::string decade_label(double exponent) {
  const long e = std::lround(exponent);
  return e == 0 ? "1" : e == 1 ? "10" : "1e" + std::to_string(e);
}

/// The whole decades covering [low, high] (log10 values), every one or every few.
std::vector<double> decade_ticks(double low, double high) {
  low = std::floor(low);
  high = std::max(std::ceil(high), low + 1.0);
  const double step = std::max(1.0, std::round(nice_number((high - low) / 6.0, true)));
  std::vector<double> ticks;
  for (double tick = low; tick <= high + 0.5 * step; tick += step) {
    ticks.push_back(tick);
  }
  return ticks;
}

/// The plot without its <svg> element, drawn from (0, 0).
void draw_line_plot(std::ostringstream& svg, const std::vector<Series>& given,
                    const PlotOptions& options) {
  const std::vector<Series> series = options.log_y ? log10_of_y(given) : given;
  double x0 = std::numeric_limits<double>::infinity();
  double x1 = -x0;
  double y0 = x0;
  double y1 = -x0;
  const std::size_t ranging =
      options.y_range_series > 0 ? std::min(options.y_range_series, series.size()) : series.size();
  const std::string off_scale = " (off scale)";
  std::size_t longest_label = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    longest_label = std::max(longest_label, s.label.size() + (k < ranging ? 0 : off_scale.size()));
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]);
        x1 = std::max(x1, s.x[i]);
        if (k < ranging) {
          y0 = std::min(y0, s.y[i]);
          y1 = std::max(y1, s.y[i]);
        }
      }
    }
  }
  if (!std::isfinite(x0)) {
    x0 = 0.0;
    x1 = 1.0;
  }
  if (!std::isfinite(y0)) {
    y0 = -1.0;
    y1 = 1.0;
  } else if (ranging < series.size()) {
    const double margin = 0.25 * std::max(y1 - y0, 1e-300);
    y0 -= margin;
    y1 += margin;
  }
  const std::vector<double> xticks = nice_ticks(x0, x1, 8);
  const std::vector<double> yticks = options.log_y ? decade_ticks(y0, y1) : nice_ticks(y0, y1, 6);
  x0 = xticks.front();
  x1 = xticks.back();
  y0 = yticks.front();
  y1 = yticks.back();
  const double left = 78.0;
  // The legend right of the plot: its text starts 34 px in, about 6.5 px per character.
  const double right = std::max(150.0, 40.0 + 6.5 * static_cast<double>(longest_label));
  const double top = 26.0;
  const double bottom = 42.0;
  const double pw = options.width - left - right;
  const double ph = options.height - top - bottom;
  const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  const auto py = [&](double y) { return top + (1.0 - (y - y0) / (y1 - y0)) * ph; };

  svg << "<text x=\"" << left << "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">"
      << html_escape(options.title) << "</text>\n";
  for (const double t : xticks) {
    svg << "<line x1=\"" << number(px(t)) << "\" x2=\"" << number(px(t)) << "\" y1=\"" << top
        << "\" y2=\"" << top + ph << "\" stroke=\"#e5e5e5\"/>"
        << "<text x=\"" << number(px(t)) << "\" y=\"" << top + ph + 14
        << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
  }
  for (const double t : yticks) {
    svg << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << number(py(t))
        << "\" y2=\"" << number(py(t)) << "\" stroke=\"#e5e5e5\"/>"
        << "<text x=\"" << left - 4 << "\" y=\"" << number(py(t) + 4) << "\" text-anchor=\"end\">"
        << (options.log_y ? decade_label(t) : number(t, "%.3g")) << "</text>\n";
  }
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
      << "\" fill=\"none\" stroke=\"#444\"/>\n"
      << "<text x=\"" << left + pw / 2 << "\" y=\"" << options.height - 8
      << "\" text-anchor=\"middle\">" << html_escape(options.x_label) << "</text>\n"
      << "<text transform=\"translate(14," << top + ph / 2 << ") rotate(-90)\" "
      << "text-anchor=\"middle\">" << html_escape(options.y_label) << "</text>\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const std::string color = s.color.empty() ? kPalette[k % 6] : s.color;
    std::vector<Point> points;
    for (const std::size_t i : thin(s.y, 500)) {
      if (i < s.x.size() && std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        points.push_back({s.x[i], s.y[i]});
      }
    }
    bool cut = false;
    const std::vector<std::vector<Point>> runs = k < ranging
                                                     ? std::vector<std::vector<Point>>{points}
                                                     : runs_within_band(points, y0, y1, cut);
    for (const std::vector<Point>& run : runs) {
      svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.4\""
          << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << " points=\"";
      for (const Point& p : run) {
        svg << number(px(p[0]), "%.1f") << "," << number(py(p[1]), "%.1f") << " ";
      }
      svg << "\"/>\n";
    }
    const double ly = top + 14.0 + 16.0 * static_cast<double>(k);
    svg << "<line x1=\"" << left + pw + 10 << "\" x2=\"" << left + pw + 30 << "\" y1=\"" << ly - 4
        << "\" y2=\"" << ly - 4 << "\" stroke=\"" << color << "\" stroke-width=\"2\""
        << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << "/><text x=\"" << left + pw + 34
        << "\" y=\"" << ly << "\">" << html_escape(s.label + (cut ? off_scale : "")) << "</text>\n";
  }
}

void open_svg(std::ostringstream& svg, int width, int height) {
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
}

} // namespace

std::string svg_line_plot(const std::vector<Series>& series, const PlotOptions& options) {
  std::ostringstream svg;
  open_svg(svg, options.width, options.height);
  draw_line_plot(svg, series, options);
  svg << "</svg>\n";
  return svg.str();
}

std::string svg_stacked_plots(const std::vector<LinePlot>& plots) {
  int width = 0;
  int height = 0;
  for (const LinePlot& plot : plots) {
    width = std::max(width, plot.options.width);
    height += plot.options.height;
  }
  std::ostringstream svg;
  open_svg(svg, width, height);
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  int top = 0;
  for (const LinePlot& plot : plots) {
    svg << "<g transform=\"translate(0," << top << ")\">\n";
    draw_line_plot(svg, plot.series, plot.options);
    svg << "</g>\n";
    top += plot.options.height;
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string svg_heat_map(const std::vector<double>& time,
                         const std::vector<std::vector<double>>& rows,
                         const std::vector<std::string>& row_labels, const std::string& title,
                         const std::string& unit, double display_scale) {
  const std::size_t samples = time.size();
  const std::size_t columns = std::max<std::size_t>(1, std::min<std::size_t>(samples, 160));
  double peak = 0.0;
  for (const auto& row : rows) {
    for (const double v : row) {
      peak = std::max(peak, std::abs(v));
    }
  }
  peak = peak > 0.0 ? peak : 1.0;
  const double left = 78.0;
  const double top = 26.0;
  const double cell_w = 3.5;
  const double cell_h = rows.size() > 64 ? 2.5 : 6.0;
  const double pw = cell_w * static_cast<double>(columns);
  const double ph = cell_h * static_cast<double>(rows.size());
  const int width = static_cast<int>(left + pw + 120);
  const int height = static_cast<int>(top + ph + 44);
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"11\" shape-rendering=\"crispEdges\">\n"
      << "<text x=\"" << left << "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">"
      << html_escape(title) << "</text>\n";
  const auto colour = [peak](double v) { return diverging_colour(v, peak); };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      const std::size_t begin = c * samples / columns;
      const std::size_t end = std::max(begin + 1, (c + 1) * samples / columns);
      double value = 0.0;
      for (std::size_t i = begin; i < end && i < rows[r].size(); ++i) {
        value = std::abs(rows[r][i]) > std::abs(value) ? rows[r][i] : value;
      }
      svg << "<rect x=\"" << number(left + cell_w * static_cast<double>(c), "%.1f") << "\" y=\""
          << number(top + cell_h * static_cast<double>(r), "%.1f") << "\" width=\"" << cell_w
          << "\" height=\"" << cell_h << "\" fill=\"" << colour(value) << "\"/>";
    }
    svg << "\n";
    const std::size_t label_every = rows.size() > 64 ? 16 : 1;
    if (r % label_every == 0 && r < row_labels.size()) {
      svg << "<text x=\"" << left - 4 << "\" y=\"" << number(top + cell_h * (r + 1.0), "%.1f")
          << "\" text-anchor=\"end\">" << html_escape(row_labels[r]) << "</text>\n";
    }
  }
  if (samples > 0) {
    for (const double t : nice_ticks(time.front(), time.back(), 6)) {
      if (t < time.front() || t > time.back()) {
        continue;
      }
      const double x =
          left + (t - time.front()) / std::max(1e-300, time.back() - time.front()) * pw;
      svg << "<text x=\"" << number(x, "%.1f") << "\" y=\"" << top + ph + 14
          << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
    }
  }
  svg << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 8
      << "\" text-anchor=\"middle\">time [s]</text>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = peak * (1.0 - 0.5 * k);
    svg << "<rect x=\"" << left + pw + 12 << "\" y=\"" << top + 14.0 * k
        << "\" width=\"14\" height=\"14\" fill=\"" << colour(v) << "\" stroke=\"#888\"/>"
        << "<text x=\"" << left + pw + 30 << "\" y=\"" << top + 14.0 * k + 11 << "\">"
        << number(v * display_scale, "%.3g") << " " << html_escape(unit) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

} // namespace sloshkit::cli::report
