// Fill levels and initial liquid fractions against docs/benchmarks.md section 6 (70 % SPICEsat
// levels) and exact volumes; the per-cell fractions must reproduce the target liquid volume.

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/fill.hpp"
#include "sloshkit/mesher/tank.hpp"

#include "support/expect_relative.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sloshkit::mesher;
using sloshkit::test_support::expect_relative;

namespace {

constexpr double mm = 1e-3;
constexpr double pi = 3.14159265358979323846;

TankSpec spicesat_spec(TankAxis axis) {
  TankSpec spec;
  spec.inside_diameter = 90 * mm;
  spec.straight_length = 129.5 * mm;
  spec.axis = axis;
  spec.centre = Eigen::Vector3d(0.15, 0.01, -0.02);
  return spec;
}

} // namespace

TEST(MesherFill, SpicesatSeventyPercentHorizontal) {
  const Tank tank(spicesat_spec(TankAxis::x));
  const SettledFill fill = settled_liquid(tank, 0.7, Eigen::Vector3d(0.0, 0.0, -9.81));
  expect_relative("70% volume vs target", fill.liquid_volume, 0.7 * tank.volume(), 1e-12);
  const double level_mm = fill.level_above_lowest_point / mm;
  std::printf("70%% horizontal level: measured %.6f mm, expected 59.0387 mm, tolerance 5e-5 mm "
              "(%d Brent iterations)\n",
              level_mm, fill.iterations);
  EXPECT_NEAR(level_mm, 59.0387, 5e-5);
  const double t = fill.region.level;
  const double width_mm = 2.0 * std::sqrt(tank.radius() * tank.radius() - t * t) / mm;
  std::printf("free-surface width: measured %.4f mm, expected 85.508 mm\n", width_mm);
  EXPECT_NEAR(width_mm, 85.508, 5e-4);
  // Independent check of V(level): composite Simpson over s of the chord-segment area.
  const int n = 200000;
  const double lo = tank.lower_end();
  const double hi = tank.upper_end();
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double s = lo + (hi - lo) * i / n;
    const double rho = tank.profile_radius(s);
    double area = 0.0;
    if (t >= rho) {
      area = pi * rho * rho;
    } else if (t > -rho) {
      area = rho * rho * std::acos(-t / rho) + t * std::sqrt(rho * rho - t * t);
    }
    sum += (i == 0 || i == n ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * area;
  }
  expect_relative("V(level) vs Simpson", fill.liquid_volume, sum * (hi - lo) / (3.0 * n), 1e-8);
}

TEST(MesherFill, SpicesatSeventyPercentVertical) {
  const Tank tank(spicesat_spec(TankAxis::z));
  const SettledFill fill = settled_liquid(tank, 0.7, Eigen::Vector3d(0.0, 0.0, -1.0));
  expect_relative("70% vertical volume vs target", fill.liquid_volume, 0.7 * tank.volume(), 1e-12);
  const double level_mm = fill.level_above_lowest_point / mm;
  std::printf("70%% vertical level above apex: measured %.6f mm, expected 109.6031 mm, tolerance "
              "5e-5 mm\n",
              level_mm);
  EXPECT_NEAR(level_mm, 109.6031, 5e-5);
  const double above_tangent_mm = (fill.region.level + 0.5 * tank.spec().straight_length) / mm;
  EXPECT_NEAR(above_tangent_mm, 94.3627, 5e-5);
}

TEST(MesherFill, ObliqueAndInvertedSettlingSolveToTarget) {
  const Tank tank(spicesat_spec(TankAxis::y));
  for (const Eigen::Vector3d& g : {Eigen::Vector3d(1.0, 2.0, -0.5), Eigen::Vector3d(0.0, 1.0, 1e-9),
                                   Eigen::Vector3d(-1.0, 0.0, 0.0)}) {
    for (const double ratio : {0.02, 0.3, 0.7, 0.98}) {
      const SettledFill fill = settled_liquid(tank, ratio, g);
      const double error = std::abs(fill.liquid_volume / (ratio * tank.volume()) - 1.0);
      std::printf("settle (%g, %g, %g) fill %.2f: measured relative volume error %.3g, tolerance "
                  "1e-12\n",
                  g.x(), g.y(), g.z(), ratio, error);
      EXPECT_LE(error, 1e-12);
    }
  }
  // Complementary fills along opposite directions share the free surface plane.
  const SettledFill down = settled_liquid(tank, 0.3, Eigen::Vector3d(1.0, 2.0, -0.5));
  const SettledFill up = settled_liquid(tank, 0.7, Eigen::Vector3d(-1.0, -2.0, 0.5));
  EXPECT_NEAR(down.region.level, -up.region.level, 1e-12);
}

TEST(MesherFill, BothEndsAndRegionsHaveExactVolumes) {
  const Tank tank(spicesat_spec(TankAxis::x));
  const LiquidRegion ends = both_ends_liquid(tank, 0.7);
  expect_relative("both ends volume", liquid_volume(tank, ends), 0.7 * tank.volume(), 1e-12);
  // Gas slab inside the straight part: half-width from the cylinder formula.
  expect_relative("both ends gas half-width", ends.gas_half_width,
                  0.3 * tank.volume() / (2.0 * pi * tank.radius() * tank.radius()), 1e-12);
  const Eigen::Vector3d c = tank.spec().centre;
  const LiquidRegion inner = sphere_liquid(c + Eigen::Vector3d(0.01, 0.0, 0.0), 0.03);
  expect_relative("sphere inside tank", liquid_volume(tank, inner), 4.0 / 3.0 * pi * 2.7e-5, 1e-12);
  const LiquidRegion box =
      box_liquid(c - Eigen::Vector3d(0.02, 0.01, 0.01), c + Eigen::Vector3d(0.03, 0.01, 0.02));
  expect_relative("box inside tank", liquid_volume(tank, box), 0.05 * 0.02 * 0.03, 1e-12);
  // A sphere holding the whole tank and a box holding it return the tank volume.
  expect_relative("sphere around tank", liquid_volume(tank, sphere_liquid(c, 0.2)), tank.volume(),
                  1e-12);
  expect_relative("box around tank",
                  liquid_volume(tank, box_liquid(c - Eigen::Vector3d::Constant(0.1),
                                                 c + Eigen::Vector3d::Constant(0.1))),
                  tank.volume(), 1e-12);
}

// The zero-g equilibrium of "both ends" at 40 deg: the volume from the closed form the builder
// inverts against Gauss-Legendre over the cross-sections (an independent path), and the angle the
// boundary of liquid_contains makes with the wall, found by bisection at the wall and a little
// inside it.
TEST(MesherFill, MenisciMeetTheWallAtTheContactAngle) {
  const Tank tank(spicesat_spec(TankAxis::x));
  const double theta = 40.0 * pi / 180.0;
  const LiquidRegion menisci = menisci_liquid(tank, 0.7, theta);
  expect_relative("menisci volume", liquid_volume(tank, menisci), 0.7 * tank.volume(), 1e-12);
  const Eigen::Vector3d c = tank.spec().centre;
  // The gas-liquid boundary along the axial line at radius rho, on the s < 0 side.
  auto boundary = [&](double rho) {
    double liquid = -0.5 * tank.spec().straight_length, gas = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double s = 0.5 * (liquid + gas);
      (liquid_contains(tank, menisci, c + Eigen::Vector3d(s, 0.0, rho)) ? liquid : gas) = s;
    }
    return 0.5 * (liquid + gas);
  };
  const double wall = tank.radius() * (1.0 - 1e-12);
  const double step = 1e-6; // m: the finite-difference error of the slope is ~ step / R_m = 2e-5
  const double at_wall = boundary(wall);
  const double inside = boundary(wall - step);
  // Through the liquid (s < at_wall) from the wall, along -s, to the interface going inwards.
  const double angle = std::atan2(step, at_wall - inside);
  std::printf("menisci at 40 deg: d = %.4f mm, R_m = %.4f mm, contact line at s = %.4f mm; angle "
              "at the wall measured %.5f deg, tolerance 0.01 deg\n",
              menisci.meniscus_centre_offset / mm, menisci.meniscus_radius / mm, at_wall / mm,
              angle * 180.0 / pi);
  EXPECT_NEAR(angle * 180.0 / pi, 40.0, 0.01);
  EXPECT_NEAR(menisci.meniscus_radius, tank.radius() / std::cos(theta), 1e-15);
  // The gas touches the wall in a band: the liquid climbs the wall (wetting).
  EXPECT_GT(boundary(0.0), -(menisci.meniscus_radius - menisci.meniscus_centre_offset) - 1e-9);
  EXPECT_LT(boundary(0.0), at_wall);
}

TEST(MesherFill, CellFractionsReproduceTheTargetVolume) {
  const Tank tank(spicesat_spec(TankAxis::x));
  const SettledFill settled = settled_liquid(tank, 0.7, Eigen::Vector3d(0.0, 0.0, -1.0));
  const SettledFill oblique = settled_liquid(tank, 0.7, Eigen::Vector3d(1.0, 0.4, -0.3));
  const LiquidRegion ends = both_ends_liquid(tank, 0.7);
  const LiquidRegion menisci = menisci_liquid(tank, 0.7, 40.0 * pi / 180.0);
  const Eigen::Vector3d c = tank.spec().centre;
  const LiquidRegion sphere = sphere_liquid(c + Eigen::Vector3d(0.06, 0.02, 0.0), 0.04);
  const LiquidRegion box =
      box_liquid(c + Eigen::Vector3d(0.03, -0.03, -0.05), c + Eigen::Vector3d(0.09, 0.05, 0.01));
  {
    const CutCellGrid grid = build_cut_cell_grid(tank, 3 * mm);
    const double v = grid_liquid_volume(grid, initial_liquid_fraction(tank, grid, settled.region));
    std::printf("3 mm grid, 70%% settled: measured %.9f mL, VALIDATION 659.358 mL, relative %.3g, "
                "tolerance 1e-4; vs target relative %.3g, tolerance 1e-9\n",
                v * 1e6, std::abs(v * 1e6 / 659.358 - 1.0),
                std::abs(v / (0.7 * tank.volume()) - 1.0));
    EXPECT_NEAR(v * 1e6 / 659.358, 1.0, 1e-4);
    EXPECT_NEAR(v / (0.7 * tank.volume()), 1.0, 1e-9);
  }
  const CutCellGrid grid = build_cut_cell_grid(tank, 1.5 * mm);
  const struct {
    const char* name;
    LiquidRegion region;
  } cases[] = {{"settled -z", settled.region},
               {"settled oblique", oblique.region},
               {"both ends", ends},
               {"menisci", menisci},
               {"sphere", sphere},
               {"box", box}};
  for (const auto& item : cases) {
    const std::vector<double> fraction = initial_liquid_fraction(tank, grid, item.region);
    const double v = grid_liquid_volume(grid, fraction);
    const double exact = liquid_volume(tank, item.region);
    const double error = std::abs(v / exact - 1.0);
    std::printf("1.5 mm grid, %s: grid liquid %.9f mL, exact %.9f mL, measured relative error "
                "%.3g, tolerance 1e-9\n",
                item.name, v * 1e6, exact * 1e6, error);
    EXPECT_LE(error, 1e-9) << item.name;
    for (const double f : fraction) {
      ASSERT_GE(f, 0.0);
      ASSERT_LE(f, 1.0);
    }
  }
}

TEST(MesherFill, RejectsBadInput) {
  const Tank tank(spicesat_spec(TankAxis::x));
  EXPECT_THROW(settled_liquid(tank, 0.0, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(settled_liquid(tank, 1.0, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(settled_liquid(tank, std::nan(""), Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(settled_liquid(tank, 0.5, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(both_ends_liquid(tank, 1.5), std::invalid_argument);
  EXPECT_THROW(menisci_liquid(tank, 0.7, pi / 2.0), std::invalid_argument); // flat: both_ends
  EXPECT_THROW(menisci_liquid(tank, 0.7, 0.0), std::invalid_argument);
  EXPECT_THROW(menisci_liquid(tank, 0.95, 0.7), std::invalid_argument); // less gas than the caps
  EXPECT_THROW(menisci_liquid(tank, 0.05, 0.7), std::invalid_argument); // beyond the cylinder
  EXPECT_THROW(sphere_liquid(Eigen::Vector3d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(box_liquid(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 1.0)),
               std::invalid_argument);
  try {
    settled_liquid(tank, 1.2, Eigen::Vector3d::UnitZ());
  } catch (const std::invalid_argument& error) {
    std::printf("message: %s\n", error.what());
  }
}
