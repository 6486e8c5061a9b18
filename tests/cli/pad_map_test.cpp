// The report's pad map (cli/src/report/pad_map.hpp) on the SPICEsat tank and its 128 pads: every
// pad is drawn inside the part of the wall it sits on, the pads of a wall strip share their
// azimuth (one row of the unrolled cylinder) and the strips are in azimuth order, a head's apex is
// its disc's centre, and the colours follow the readings (the largest positive reading full red,
// the largest negative full blue, zero white).
#include "report/pad_map.hpp"

#include "support/spicesat_tank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>

namespace sloshkit::cli::report {
namespace {

using test_support::spicesat_tank;

TEST(PadMap, PadsLieOnTheirPartOfTheUnrolledWall) {
  const mesher::Tank tank = spicesat_tank();
  const std::vector<vof::PadPatch> pads = vof::make_pad_layout(tank, vof::PadLayout{});
  ASSERT_EQ(pads.size(), 128u);
  const PadMapLayout l = pad_map_layout(tank, 900.0);
  const double s = l.pixels_per_metre;
  // Apexes at the disc centres.
  vof::SurfacePoint apex;
  apex.part = vof::WallPart::lower_head;
  EXPECT_EQ(pad_map_position(l, apex), l.lower_centre);
  apex.part = vof::WallPart::upper_head;
  EXPECT_EQ(pad_map_position(l, apex), l.upper_centre);
  std::map<int, double> strip_row; // wall strip -> picture y of its pads
  for (const vof::PadPatch& pad : pads) {
    const Eigen::Vector2d p = pad_map_position(l, pad.centre);
    const double half = 0.5 * pad.size * s * std::sqrt(2.0); // the square's half diagonal
    switch (pad.centre.part) {
    case vof::WallPart::lower_head:
      EXPECT_LE((p - l.lower_centre).norm() + half, l.lower_head_radius * s + 1e-9) << pad.name;
      break;
    case vof::WallPart::upper_head:
      EXPECT_LE((p - l.upper_centre).norm() + half, l.upper_head_radius * s + 1e-9) << pad.name;
      break;
    case vof::WallPart::cylinder: {
      EXPECT_GE(p.x() - half, l.cylinder_corner.x()) << pad.name;
      EXPECT_LE(p.x() + half, l.cylinder_corner.x() + l.cylinder_length * s) << pad.name;
      EXPECT_GE(p.y(), l.cylinder_corner.y()) << pad.name;
      EXPECT_LE(p.y(), l.cylinder_corner.y() + l.circumference * s) << pad.name;
      const int strip = std::stoi(pad.name.substr(4, pad.name.find('_', 4) - 4));
      const auto [row, inserted] = strip_row.emplace(strip, p.y());
      if (!inserted) {
        EXPECT_NEAR(p.y(), row->second, 1e-9) << pad.name; // one azimuth per strip
      }
      break;
    }
    }
  }
  // Six wall strips at azimuths 0, 60, ..., 300 deg, phi in (-pi, pi]: strips 0-3 at
  // 0-180 deg below the middle row in order, 4 and 5 (-120, -60 deg) above it.
  ASSERT_EQ(strip_row.size(), 6u);
  const double middle = l.cylinder_corner.y() + 0.5 * l.circumference * s;
  EXPECT_NEAR(strip_row[0], middle, 1e-9);
  EXPECT_LT(strip_row[0], strip_row[1]);
  EXPECT_LT(strip_row[1], strip_row[2]);
  EXPECT_LT(strip_row[2], strip_row[3]);
  EXPECT_LT(strip_row[4], strip_row[5]);
  EXPECT_LT(strip_row[5], strip_row[0]);
}

TEST(PadMap, ColoursFollowTheReadings) {
  const mesher::Tank tank = spicesat_tank();
  const std::vector<vof::PadPatch> pads = vof::make_pad_layout(tank, vof::PadLayout{});
  std::vector<double> pressures(pads.size(), 0.0);
  pressures[5] = 4.0;   // the peak, Pa
  pressures[70] = -4.0; // as large, negative
  pressures[100] = 2.0;
  const std::string svg = svg_pad_map(tank, pads, pressures, "test");
  const auto fill_of = [&](const std::string& name) {
    const std::regex pattern("fill=\"(#[0-9a-f]{6})\"[^>]*><title>" + name + ":");
    std::smatch match;
    return std::regex_search(svg, match, pattern) ? match[1].str() : std::string("none");
  };
  EXPECT_EQ(fill_of(pads[5].name), "#ff0000");
  EXPECT_EQ(fill_of(pads[70].name), "#0000ff");
  EXPECT_EQ(fill_of(pads[100].name), "#ff7f7f"); // half the peak: 255 (1 - 1/2) = 127 = 0x7f
  EXPECT_EQ(fill_of(pads[0].name), "#ffffff");
  std::ptrdiff_t drawn = 0;
  for (std::size_t at = svg.find("<title>pad_"); at != std::string::npos;
       at = svg.find("<title>pad_", at + 1)) {
    ++drawn;
  }
  EXPECT_EQ(drawn, 128);
  EXPECT_THROW(svg_pad_map(tank, pads, std::vector<double>(3, 0.0), "test"), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::cli::report
