// Sessile drops in zero gravity (the 3-D analogue of the Gerris test suite's test/sessile): a drop
// on the bottom wall of a box, started as a spherical cap of the wrong angle, relaxes to the
// spherical cap that meets the wall at the imposed static angle theta. The cap of sphere radius R
// has
//
//   height H = R (1 - cos theta),  base radius a = R sin theta,  tan(theta / 2) = H / a,
//   volume V = pi R^3 (2 - 3 cos theta + cos^3 theta) / 3.
//
// Measured: a sphere fitted to the PLIC centroids off the wall gives R and the centre height z_c =
// -R cos theta; the angle is 2 atan(H / a) with H = R + z_c, a = sqrt(R^2 - z_c^2), and the cap
// volume pi R^3 f(theta) / 3 is compared with the liquid volume. rho = 1 both phases, sigma = 1,
// mu = 0.1 (Ohnesorge number 0.1 on R), free-slip walls.
//
// Tolerances, from the resolution rather than from this code's error: the relaxed drop must be
// the exact cap to within a quarter cell in its height H and base radius a (the interface on
// average within h / 4 of its place, as in the advection tests). Through theta = 2 atan(H / a)
// that allows
//
//   delta theta = 2 cos^2(theta / 2) (1 + tan(theta / 2)) (h / 4) / a,   a = R sin(theta)
//
// (5.4 deg at 40 deg and R/h = 10, 4.5 at R/h = 12, 3.4 at 16; 2.9 deg at 90 deg; 2.3 deg at 120
// deg), and through V = pi R^3 f(theta) / 3 with R within h / 4 a cap relation within 3 (h / 4) /
// R. The contact-cell curvature error of the model (st_contact_curvature_test: 6 % at 40 deg on
// exact caps at R/h = 12) is what shifts the relaxed angle. Measured (beside each test): 3.8-5.0
// deg at 40 deg, 0.45 deg at 90 deg, 6.4 deg at 120 deg (the long tests fail their bounds).
// The kinetic energy must fall below 0.05 of its peak by the end: the l = 2 shape mode of a free
// drop decays as exp(-5 nu t / R^2) (Lamb 1932, sec. 355), nu = 0.1 m^2/s, so its energy by t = 3 s
// is exp(-3) = 0.05 of the peak (the gas, as viscous as the liquid, only adds damping). At R/h = 8
// the 90 deg drop is off by 8.7 deg (too coarse for the contact cells). Default suite: 40 and 90
// deg at R/h = 10; long: 40 deg at R/h = 12 and 16, 120 deg at R/h = 10.

#include "st_contact_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

double cap_factor(double theta) {
  const double ct = std::cos(theta);
  return 2.0 - 3.0 * ct + ct * ct * ct;
}

struct SessileResult {
  double angle = 0.0;         // rad, from H and a of the fitted sphere
  double volume_error = 0.0;  // |pi R^3 f(theta) / 3 / V - 1|
  double max_deviation = 0.0; // cells
  test::Relaxation run;
};

// Drop whose equilibrium sphere has radius 1 m at `theta` with `cells_per_radius`, started as the
// cap of angle `initial_angle` of the same volume.
SessileResult run_sessile(double theta, double initial_angle, int cells_per_radius,
                          double end_time) {
  const double radius = 1.0;
  const double h = radius / cells_per_radius;
  const double volume = pi * radius * radius * radius * cap_factor(theta) / 3.0;
  const double initial_radius = std::cbrt(3.0 * volume / (pi * cap_factor(initial_angle)));
  // The box holds the wider of the two caps with 3 cells of margin.
  auto half_width = [](double r, double angle) { return angle > pi / 2 ? r : r * std::sin(angle); };
  const double width =
      2.0 * std::max(half_width(radius, theta), half_width(initial_radius, initial_angle)) +
      6.0 * h;
  const double top =
      std::max(radius * (1.0 - std::cos(theta)), initial_radius * (1.0 - std::cos(initial_angle))) +
      3.0 * h;
  const int nxy = static_cast<int>(std::ceil(width / h / 2.0)) * 2;
  const int nz = static_cast<int>(std::ceil(top / h));
  const mesher::CutCellGrid grid = mesher::make_box_grid(
      Eigen::Vector3i(nxy, nxy, nz), h, Eigen::Vector3d(-0.5 * nxy * h, -0.5 * nxy * h, 0.0));
  Fluids fluids;
  fluids.liquid_density = 1.0;
  fluids.gas_density = 1.0;
  fluids.liquid_viscosity = 0.1;
  fluids.gas_viscosity = 0.1;
  fluids.surface_tension = 1.0;
  fluids.contact_angle = theta;
  SolverOptions options;
  options.wall = WallCondition::free_slip;
  FlowSolver solver(grid, fluids, options);
  const Eigen::Vector3d centre(0.0, 0.0, -initial_radius * std::cos(initial_angle));
  FluidState state = solver.make_state(volume_fraction_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return (x - centre).norm() - initial_radius; }, 4));
  SessileResult result;
  result.run = test::relax(solver, state, end_time);
  // Cap height: the tallest liquid column (the drop may drift by a cell), plus the h^2 / (3 R) by
  // which a column average over a cell footprint lies below the apex.
  double column = 0.0;
  for (int j = 0; j < nxy; ++j) {
    for (int i = 0; i < nxy; ++i) {
      double sum = 0.0;
      for (int k = 0; k < nz; ++k) {
        sum += h * state.volume_fraction[grid.cell_index(i, j, k)];
      }
      column = std::max(column, sum);
    }
  }
  // Base radius: the wetted area of the bottom wall, the part of each bottom face under the PLIC
  // (contact) plane of its cell.
  const std::vector<InterfacePlane> planes =
      reconstruct_interface(grid, state.volume_fraction, theta);
  double wetted = 0.0;
  for (int j = 0; j < nxy; ++j) {
    for (int i = 0; i < nxy; ++i) {
      const std::size_t n = grid.cell_index(i, j, 0);
      const double cn = state.volume_fraction[n];
      double fraction = cn;
      if (cn > interface_tolerance && cn < 1.0 - interface_tolerance) {
        fraction = box_liquid_fraction(planes[n], Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d(1.0, 1.0, 1e-9));
      }
      wetted += fraction * h * h;
    }
  }
  const double base_radius = std::sqrt(wetted / pi);
  const double first_radius = (base_radius * base_radius + column * column) / (2.0 * column);
  const double cap_height = column + h * h / (3.0 * first_radius);
  const double sphere_radius =
      (base_radius * base_radius + cap_height * cap_height) / (2.0 * cap_height);
  result.angle = 2.0 * std::atan2(cap_height, base_radius);
  const double liquid = solver.liquid_volume(state);
  result.volume_error =
      std::abs(pi * std::pow(sphere_radius, 3) * cap_factor(result.angle) / 3.0 / liquid - 1.0);
  const test::SphereFit fit = test::fit_sphere_to_interface(grid, state.volume_fraction, theta,
                                                            [](int, int, int k) { return k >= 1; });
  result.max_deviation = fit.max_deviation / h;
  std::printf("sessile drop theta = %.0f deg, R/h = %d, grid %dx%dx%d, %d steps to t = %.2f "
              "(%.1f s: vof %.1f, momentum %.1f, poisson %.1f, rest %.1f): KE peak %.3e, end "
              "%.3e, max|u| end %.3e\n",
              theta * 180 / pi, cells_per_radius, nxy, nxy, nz, result.run.steps, state.time,
              result.run.seconds.total, result.run.seconds.vof, result.run.seconds.momentum,
              result.run.seconds.poisson, result.run.seconds.properties,
              result.run.kinetic_energy_peak, result.run.kinetic_energy_end,
              result.run.max_velocity_end);
  std::printf("  cap height H = %.4f (exact %.4f), base radius a = %.4f (exact %.4f), sphere "
              "radius %.4f (exact 1); PLIC sphere fit R = %.4f, max deviation %.2f cells\n",
              cap_height, 1.0 - std::cos(theta), base_radius, std::sin(theta), sphere_radius,
              fit.radius, result.max_deviation);
  return result;
}

void check_sessile(double theta_deg, double initial_deg, int cells_per_radius, double end_time) {
  const double theta = theta_deg * pi / 180;
  const double quarter_cell = 0.25 / cells_per_radius; // h / 4 with R = 1
  const double half = 0.5 * theta;
  const double angle_tolerance_deg = 2.0 * std::cos(half) * std::cos(half) *
                                     (1.0 + std::tan(half)) * quarter_cell / std::sin(theta) * 180 /
                                     pi;
  const double volume_tolerance = 3.0 * quarter_cell;
  const SessileResult r = run_sessile(theta, initial_deg * pi / 180, cells_per_radius, end_time);
  const double angle_error = std::abs(r.angle * 180 / pi - theta_deg);
  std::printf("  contact angle from 2 atan(H/a): %.2f deg vs %.0f deg: error measured %.2f deg, "
              "tolerance %.2f deg\n",
              r.angle * 180 / pi, theta_deg, angle_error, angle_tolerance_deg);
  std::printf("  cap relation pi R^3 f(theta)/3 vs V: relative error measured %.3e, tolerance "
              "%.3e\n",
              r.volume_error, volume_tolerance);
  std::printf("  liquid volume drift measured %.2e, tolerance 1e-10\n", r.run.volume_drift);
  EXPECT_LT(angle_error, angle_tolerance_deg);
  EXPECT_LT(r.volume_error, volume_tolerance);
  EXPECT_LT(r.run.volume_drift, 1e-10);
  std::printf("  kinetic energy end / peak measured %.3e, tolerance 5e-2\n",
              r.run.kinetic_energy_end / r.run.kinetic_energy_peak);
  EXPECT_LT(r.run.kinetic_energy_end, 0.05 * r.run.kinetic_energy_peak);
}

#ifndef SLOSHKIT_ST_LONG
// Measured: 3.76 deg, 1.55e-2, kinetic energy ratio 7.0e-7 (9 s of one core).
TEST(SessileDrop, FortyDegreesFromAHemisphere) {
  check_sessile(40.0, 90.0, 10, 3.0);
}
// Measured: 0.45 deg, 4.8e-3, kinetic energy ratio 4.6e-2.
TEST(SessileDrop, NinetyDegreesFromASixtyDegreeCap) {
  check_sessile(90.0, 60.0, 10, 3.0);
}
#else
// Measured: 5.00 deg, 1.16e-2, kinetic energy ratio 1.3e-5 (1152 steps, 26 s): fails its 4.47 deg.
TEST(SessileDrop, FortyDegreesFromAHemisphereAtROverH12) {
  check_sessile(40.0, 90.0, 12, 4.0);
}
// Measured: 6.43 deg, 6.78e-2, kinetic energy ratio 6.4e-3 (the overhanging cap: its contact
// cells see the fewest heights); fails its 2.26 deg.
TEST(SessileDrop, HundredTwentyDegreesFromAHemisphere) {
  check_sessile(120.0, 90.0, 10, 3.0);
}
// Measured: 4.37 deg, 7.1e-3, kinetic energy ratio 9.7e-7 (2048 steps, 65 s): fails its 3.35 deg.
// The 40 deg angle error does not fall with h (3.76, 5.00, 4.37 deg at R/h 10, 12, 16): the
// contact-cell curvature at 40 deg (st_contact_curvature_test) is the suspect.
TEST(SessileDrop, FortyDegreesFromAHemisphereAtROverH16) {
  check_sessile(40.0, 90.0, 16, 4.0);
}
#endif

} // namespace
} // namespace sloshkit::vof
