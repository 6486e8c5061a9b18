// Zero-g meniscus in a flat-bottomed circular cylinder:
// R = 45 mm, water/air, sigma = 0.0728 N/m, static contact angle theta = 40 deg on the cut-cell
// side wall and the bottom. At Bo = 0 the equilibrium interface has constant mean curvature: the
// spherical cap of radius
//
//   R_m = R / cos(theta) = 58.743 mm,  pressure jump  p_gas - p_liquid = 2 sigma cos(theta) / R
//   = 2.479 Pa.
//
// The default test starts from the exact cap and checks it stays (0.5 s, water); the long test
// lets it relax to the numerical equilibrium with the liquid viscosity raised to 0.05 Pa s to
// damp the oscillation (the equilibrium does not depend on it), and forms the cap from the flat
// surface holding the same liquid (the contact line climbs 11.2 mm, the centre sinks 9.8 mm).
// Measured: a sphere fitted to the PLIC centroids of the interfacial cells not touching a wall (its
// radius and max deviation), and the mean pressures of the gas and the liquid cells farther than 2
// cells from the fitted sphere. No-slip walls (the contact line moves by the velocity half a cell
// off the wall). R/h = 12 and 18 (the required 1 % and 2 % hold from R/h = 18); tolerances and
// measured values beside each test.

#include "ns_test_grids.hpp"
#include "st_contact_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

struct MeniscusResult {
  double radius_error = 0.0;
  double jump_error = 0.0;
};

// The cylinder holds the 40 deg equilibrium volume (contact line at z = R); started either flat
// or as the exact 40 deg cap, run with `imposed` on the walls to end_time.
MeniscusResult run_meniscus(int cells_per_radius, double end_time, bool start_flat, double imposed,
                            double viscosity, WallCondition wall = WallCondition::no_slip) {
  const double radius = 0.045;
  const double theta = 40.0 * pi / 180.0;
  const double contact_line = radius; // wall contact line height at equilibrium, m
  const double tank_height = 1.5 * radius;
  const mesher::CutCellGrid grid =
      test::make_upright_cylinder_grid(radius, tank_height, cells_per_radius);
  const double h = grid.spacing;
  Fluids fluids; // water and air at 20 C
  fluids.liquid_viscosity = viscosity;
  fluids.surface_tension = 0.0728;
  fluids.contact_angle = imposed;
  FlowSolver solver(grid, fluids, test::test_options(wall));
  // Flat start holding the liquid of the equilibrium: pi R^2 z_c - V_cap.
  const double meniscus_radius = radius / std::cos(theta);
  const double depth = meniscus_radius * (1.0 - std::sin(theta));
  const double cap_volume = pi * depth * depth * (3.0 * meniscus_radius - depth) / 3.0;
  const double liquid = pi * radius * radius * contact_line - cap_volume;
  const double flat_level = liquid / (pi * radius * radius);
  const Eigen::Vector3d sphere_centre(0.0, 0.0, contact_line - depth + meniscus_radius);
  FluidState state =
      solver.make_state(test::liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) {
        return start_flat ? x.z() - flat_level : meniscus_radius - (x - sphere_centre).norm();
      }));
  const test::Relaxation run = test::relax(solver, state, end_time);

  const test::SphereFit fit =
      test::fit_sphere_to_interface(grid, state.volume_fraction, theta, [&](int i, int j, int k) {
        return !cell_wall_normal(grid, i, j, k).has_value();
      });
  // Pressures away from the interface.
  double gas = 0.0, liquid_pressure = 0.0;
  int gas_cells = 0, liquid_cells = 0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[n] > 0.0)) {
          continue;
        }
        const double distance = (grid.cell_centre(i, j, k) - fit.centre).norm() - fit.radius;
        if (distance > 2.0 * h && state.volume_fraction[n] > 1.0 - 1e-9) {
          liquid_pressure += state.pressure[n];
          ++liquid_cells;
        } else if (distance < -2.0 * h && state.volume_fraction[n] < 1e-9) {
          gas += state.pressure[n];
          ++gas_cells;
        }
      }
    }
  }
  const double jump = gas / gas_cells - liquid_pressure / liquid_cells;
  const double exact_jump = 2.0 * fluids.surface_tension * std::cos(theta) / radius;
  const double radius_error = std::abs(fit.radius / meniscus_radius - 1.0);
  const double jump_error = std::abs(jump / exact_jump - 1.0);
  std::printf("zero-g meniscus R = 45 mm, %s start, %.0f deg imposed, R/h = %d (grid %dx%dx%d): %d "
              "steps to t = %.2f s (%.1f s: vof %.1f, momentum %.1f, poisson %.1f, rest %.1f)\n",
              start_flat ? "flat" : "40 deg cap", imposed * 180 / pi, cells_per_radius,
              grid.cells.x(), grid.cells.y(), grid.cells.z(), run.steps, state.time,
              run.seconds.total, run.seconds.vof, run.seconds.momentum, run.seconds.poisson,
              run.seconds.properties);
  std::printf("  kinetic energy peak %.3e J, end %.3e J; max|u| at the end %.3e m/s; volume drift "
              "%.1e\n",
              run.kinetic_energy_peak, run.kinetic_energy_end, run.max_velocity_end,
              run.volume_drift);
  std::printf("  sphere fit to %d PLIC centroids: centre (%.2e, %.2e, %.4f) m, max deviation %.2f "
              "cells\n",
              fit.points, fit.centre.x(), fit.centre.y(), fit.centre.z(), fit.max_deviation / h);
  std::printf("  cap radius %.3f mm vs R/cos(theta) = %.3f mm: relative error %.3e\n",
              1e3 * fit.radius, 1e3 * meniscus_radius, radius_error);
  std::printf("  pressure jump %.4f Pa vs 2 sigma cos(theta)/R = %.4f Pa: relative error %.3e\n",
              jump, exact_jump, jump_error);
  EXPECT_LT(run.volume_drift, 1e-10);
  return {radius_error, jump_error};
}

void check_meniscus(int cells_per_radius, double end_time, bool start_flat, double viscosity,
                    double radius_tolerance, double jump_tolerance,
                    WallCondition wall = WallCondition::no_slip) {
  const MeniscusResult r =
      run_meniscus(cells_per_radius, end_time, start_flat, 40.0 * pi / 180, viscosity, wall);
  std::printf("  cap radius: relative error measured %.3e, tolerance %.3e\n", r.radius_error,
              radius_tolerance);
  std::printf("  pressure jump: relative error measured %.3e, tolerance %.3e\n", r.jump_error,
              jump_tolerance);
  EXPECT_LT(r.radius_error, radius_tolerance);
  EXPECT_LT(r.jump_error, jump_tolerance);
}

#ifndef SLOSHKIT_ST_LONG
// From the exact cap with water over 0.5 s (0.45 capillary times): the cap must stay the cap.
// Measured (docs/contact_angle.md): radius / jump errors 2.13e-2 / 1.14e-2 at R/h = 12
// (before the cut-cell completion: 1.50e-1 / 9.1e-2), 1.31e-2 / 1.07e-2 at 16,
// 6.17e-3 / 3.46e-3 at 18, 2.23e-3 / 1.60e-3 at 20, 6.73e-3 / 8.35e-3 at 24 (the cap still
// oscillates at 0.5 s; the long tests relax it). R/h = 12 holds 4 % and 2 %; R/h = 18 the
// required 1 % and 2 %. The control shows that a wrong angle (60 deg) fails by far (1.03 / 0.39).
TEST(Meniscus, ZeroGFortyDegreesInACylinderKeepsTheSphericalCap) {
  check_meniscus(12, 0.5, false, 1.002e-3, 0.04, 0.02);
}
TEST(Meniscus, ZeroGFortyDegreesKeepsTheCapWithinOnePercentAtRh18) {
  check_meniscus(18, 0.5, false, 1.002e-3, 0.01, 0.02);
}
TEST(Meniscus, ControlAWrongImposedAngleMovesTheCap) {
  const MeniscusResult r = run_meniscus(12, 0.5, false, 60.0 * pi / 180, 1.002e-3);
  std::printf("  control, 60 deg imposed on the 40 deg cap: radius error measured %.3e, jump "
              "error %.3e, must exceed 0.4 and 0.3\n",
              r.radius_error, r.jump_error);
  EXPECT_TRUE(r.radius_error > 0.4 && r.jump_error > 0.3);
}
#else
// Relaxation to the numerical equilibrium from the exact cap, the liquid viscosity raised to 0.05
// Pa s (the equilibrium does not depend on it), 2.5 s. Measured: R/h = 12, 1753
// steps: radius 2.04e-2, jump 1.84e-2 (held at 2.5 % and 2 %); R/h = 18, 3639 steps, kinetic
// energy 7.1e-8 J (peak) -> 1.5e-9 J: radius 3.65e-3, jump 3.34e-3 (held at the required 1 % and
// 2 %); by hand at R/h = 24 (8602 steps, too long for the suite): 3.81e-3, 3.83e-3. (A start
// from the flat surface with 0.25 Pa s takes ~9000 steps at R/h = 12, the explicit
// viscous limit in the small cut cells.)
TEST(Meniscus, ZeroGFortyDegreesRelaxesToTheSphericalCap) {
  check_meniscus(12, 2.5, false, 0.05, 2.5e-2, 2e-2);
}
TEST(Meniscus, ZeroGFortyDegreesRelaxesToTheCapWithinOnePercentAtRh18) {
  check_meniscus(18, 2.5, false, 0.05, 1e-2, 2e-2);
}
// Formation from the flat surface, to the required 1 % (radius) and 2 % (jump). Free-slip walls let
// the contact line climb (with no slip it moves only by the velocity half a cell off the wall:
// 0.3 Pa s, 1.5 s at R/h = 12 left the radius 23 % off); neither the wall condition nor the
// viscosity changes the equilibrium. 0.5 Pa s (Ohnesorge number mu / sqrt(rho sigma R) = 0.28)
// settles it in a few capillary times (1.1 s); 5 s. The explicit viscous limit in the small cut
// cells sets dt: at R/h = 12 it takes 21026 steps (398 s on one loaded core) and reaches the
// R/h-12 equilibrium of the relaxation above (radius 2.46e-2, jump 2.53e-2, kinetic energy
// 3.6e-6 -> 2.7e-10 J), so the cap is reached; R/h = 12 is too coarse for 1 % (the cap relaxed
// from itself gives 2.04e-2 there), hence 18 and 24. Steps grow as (R/h)^2 and each step as
// (R/h)^3: about 50 min of one core at 18 and 3.5 h at 24 (estimated from R/h = 12, not run).
TEST(Meniscus, ZeroGFortyDegreesFormsTheCapFromAFlatSurfaceAtRh18) {
  check_meniscus(18, 5.0, true, 0.5, 1e-2, 2e-2, WallCondition::free_slip);
}
TEST(Meniscus, ZeroGFortyDegreesFormsTheCapFromAFlatSurfaceAtRh24) {
  check_meniscus(24, 5.0, true, 0.5, 1e-2, 2e-2, WallCondition::free_slip);
}
#endif

} // namespace
} // namespace sloshkit::vof
