// The report's pad map (pad_map.hpp).
#include "report/pad_map.hpp"

#include "case_pads.hpp"
#include "report/svg_plot.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace sloshkit::cli::report {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPascalPerPsi = 6894.757293168;
constexpr double kMargin = 24.0;  // px around and between the parts
constexpr double kCaption = 40.0; // px above the parts for the caption
constexpr double kLegend = 210.0; // px right of the parts for the colour legend

std::string px(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

} // namespace

PadMapLayout pad_map_layout(const mesher::Tank& tank, double target_width) {
  PadMapLayout l;
  l.lower_head_radius = vof::head_meridian_length(tank, mesher::TankEnd::lower);
  l.upper_head_radius = vof::head_meridian_length(tank, mesher::TankEnd::upper);
  l.cylinder_length = tank.spec().straight_length;
  l.circumference = 2.0 * kPi * tank.radius();
  const double metres_across =
      2.0 * l.lower_head_radius + l.cylinder_length + 2.0 * l.upper_head_radius;
  l.pixels_per_metre = (target_width - 4.0 * kMargin - kLegend) / metres_across;
  const double s = l.pixels_per_metre;
  const double tallest =
      std::max({2.0 * l.lower_head_radius, l.circumference, 2.0 * l.upper_head_radius}) * s;
  const double middle = kCaption + kMargin + 0.5 * tallest;
  l.lower_centre = Eigen::Vector2d(kMargin + l.lower_head_radius * s, middle);
  l.cylinder_corner = Eigen::Vector2d(kMargin + 2.0 * l.lower_head_radius * s + kMargin,
                                      middle - 0.5 * l.circumference * s);
  l.upper_centre = Eigen::Vector2d(
      l.cylinder_corner.x() + l.cylinder_length * s + kMargin + l.upper_head_radius * s, middle);
  l.width = l.upper_centre.x() + l.upper_head_radius * s + kMargin + kLegend;
  l.height = middle + 0.5 * tallest + kMargin;
  return l;
}

Eigen::Vector2d pad_map_position(const PadMapLayout& layout, const vof::SurfacePoint& point) {
  const double s = layout.pixels_per_metre;
  const Eigen::Vector2d& uv = point.coordinates;
  switch (point.part) {
  case vof::WallPart::lower_head:
    return layout.lower_centre + s * uv;
  case vof::WallPart::upper_head:
    return layout.upper_centre + s * uv;
  case vof::WallPart::cylinder:
    break;
  }
  // u = s from the tank centre, v = R phi with phi in (-pi, pi].
  return layout.cylinder_corner + s * Eigen::Vector2d(uv.x() + 0.5 * layout.cylinder_length,
                                                      uv.y() + 0.5 * layout.circumference);
}

std::string svg_pad_map(const mesher::Tank& tank, const std::vector<vof::PadPatch>& pads,
                        const std::vector<double>& pressures, const std::string& caption) {
  if (pads.size() != pressures.size()) {
    throw std::invalid_argument("pad map: " + std::to_string(pads.size()) + " pads but " +
                                std::to_string(pressures.size()) + " pressures");
  }
  const PadMapLayout l = pad_map_layout(tank, 900.0);
  double peak = 0.0;
  for (const double p : pressures) {
    peak = std::max(peak, std::abs(p));
  }
  const double scale = peak > 0.0 ? peak : 1.0;
  const double s = l.pixels_per_metre;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(l.width) << "\" height=\""
      << px(l.height) << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<text x=\"" << kMargin << "\" y=\"16\" font-size=\"13\" font-weight=\"bold\">"
      << html_escape(caption) << "</text>\n";
  // The wall: two head discs and the unrolled cylinder, grey outlines with the part names.
  const auto disc = [&](const Eigen::Vector2d& centre, double radius, const char* name) {
    svg << "<circle cx=\"" << px(centre.x()) << "\" cy=\"" << px(centre.y()) << "\" r=\""
        << px(radius * s) << "\" fill=\"#f4f4f4\" stroke=\"#888\"/>\n<text x=\"" << px(centre.x())
        << "\" y=\"" << px(kCaption + 10.0) << "\" text-anchor=\"middle\">" << name << "</text>\n";
  };
  disc(l.lower_centre, l.lower_head_radius, "lower head");
  disc(l.upper_centre, l.upper_head_radius, "upper head");
  svg << "<rect x=\"" << px(l.cylinder_corner.x()) << "\" y=\"" << px(l.cylinder_corner.y())
      << "\" width=\"" << px(l.cylinder_length * s) << "\" height=\"" << px(l.circumference * s)
      << "\" fill=\"#f4f4f4\" stroke=\"#888\"/>\n<text x=\""
      << px(l.cylinder_corner.x() + 0.5 * l.cylinder_length * s) << "\" y=\"" << px(kCaption + 10.0)
      << "\" text-anchor=\"middle\">cylinder (axial position across, "
      << "azimuth down)</text>\n";
  for (std::size_t n = 0; n < pads.size(); ++n) {
    const Eigen::Vector2d centre = pad_map_position(l, pads[n].centre);
    const double half = 0.5 * pads[n].size * s;
    svg << "<rect x=\"" << px(centre.x() - half) << "\" y=\"" << px(centre.y() - half)
        << "\" width=\"" << px(2.0 * half) << "\" height=\"" << px(2.0 * half) << "\" fill=\""
        << diverging_colour(pressures[n], scale) << "\" stroke=\"#444\" stroke-width=\"0.4\""
        << " transform=\"rotate(" << px(pads[n].orientation * 180.0 / kPi) << " " << px(centre.x())
        << " " << px(centre.y()) << ")\"><title>" << html_escape(pads[n].name) << ": "
        << pressures[n] << " Pa</title></rect>\n";
  }
  const double legend_x = l.width - kLegend + 10.0;
  for (int k = 0; k <= 4; ++k) {
    const double p = scale * (1.0 - 0.5 * k);
    const double y = kCaption + kMargin + 16.0 * k;
    char label[64];
    std::snprintf(label, sizeof label, "%.3g psi (%.3g Pa)", p / kPascalPerPsi, p);
    svg << "<rect x=\"" << px(legend_x) << "\" y=\"" << px(y) << "\" width=\"14\" height=\"14\""
        << " fill=\"" << diverging_colour(p, scale) << "\" stroke=\"#888\"/><text x=\""
        << px(legend_x + 18.0) << "\" y=\"" << px(y + 11.0) << "\">" << label << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string load_pad_map(const std::filesystem::path& case_dir, const table::NumericTable& pads,
                         std::vector<std::string>& notes) {
  try {
    const Case the_case = load_case(case_dir);
    if (!the_case.pads.enabled || pads.columns.size() < 2 || pads.row_count() == 0) {
      return {};
    }
    const mesher::Tank tank = make_tank(the_case);
    const std::vector<vof::PadPatch> layout = pads_of_case(the_case, tank);
    std::size_t peak_row = 0;
    std::size_t peak_column = 1;
    for (std::size_t c = 1; c < pads.columns.size(); ++c) {
      for (std::size_t r = 0; r < pads.row_count(); ++r) {
        if (std::abs(pads.columns[c][r]) > std::abs(pads.columns[peak_column][peak_row])) {
          peak_row = r;
          peak_column = c;
        }
      }
    }
    std::vector<double> pressures;
    for (const vof::PadPatch& pad : layout) {
      const int column = pads.find(pad.name);
      if (column < 1) {
        notes.push_back("out/pads.csv: no column " + pad.name + " of the case's [pads] layout; " +
                        "no pad map");
        return {};
      }
      pressures.push_back(pads.columns[static_cast<std::size_t>(column)][peak_row]);
    }
    const double peak = pads.columns[peak_column][peak_row];
    char caption[160];
    std::snprintf(caption, sizeof caption,
                  "Pad pressures relative to tare at t = %.2f s, the peak (%s: %.3g psi = %.3g Pa)",
                  pads.columns[0][peak_row], pads.names[peak_column].c_str(), peak / kPascalPerPsi,
                  peak);
    return svg_pad_map(tank, layout, pressures, caption);
  } catch (const std::exception& e) {
    notes.push_back(std::string("pad map: ") + e.what());
    return {};
  }
}

} // namespace sloshkit::cli::report
