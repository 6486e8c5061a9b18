// Capillary slosh of a flat meniscus in zero g (docs/benchmarks.md 2.1): a
// circular cylinder R = 45 mm filled with water to h = 2 R under air, contact angle 90 deg,
// free-slip walls. With theta = 90 deg the equilibrium surface is flat and, with a freely sliding
// contact line (d eta / dr = 0 at the wall), the modes are Bessel modes; at Bo = 0 the first
// antisymmetric one has
//
//   omega_1^2 = sigma xi^3 / (rho R^3) tanh(xi h / R),  xi = 1.8412 (J1'(xi) = 0),
//   f_1 = 0.3536 Hz for sigma = 0.072 N/m (0.3555 Hz for the 0.0728 N/m of docs/benchmarks.md).
//
// Started from eta = a J1(xi r / R) cos(phi), a = 0.1 R, the liquid centroid x_c(t) follows
// a cos(omega t); the period is the time between its first and third zero crossings. The 90 deg
// mirror ghost heights on the cut wall give the free contact line the theory assumes. Tolerance 3 %
// (docs/contact_angle.md); the discrete mode is slower by the O(h^2) curvature error and the
// inertia of the air (0.1 %). Default suite R/h = 8; SLOSHKIT_ST_LONG R/h = 16.

#include "ns_test_grids.hpp"
#include "st_contact_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

void check_capillary_slosh(int cells_per_radius, double frequency_tolerance) {
  const double radius = 0.045;
  const double depth = 2.0 * radius;
  const double xi = 1.8411837813406593;
  const mesher::CutCellGrid grid =
      test::make_upright_cylinder_grid(radius, 2.5 * radius, cells_per_radius);
  Fluids fluids; // water and air at 20 C
  fluids.surface_tension = 0.072;
  fluids.contact_angle = 0.5 * pi;
  FlowSolver solver(grid, fluids, test::test_options(WallCondition::free_slip));
  const double amplitude = 0.1 * radius;
  FluidState state =
      solver.make_state(test::liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) {
        const double r = std::hypot(x.x(), x.y());
        const double eta =
            r > 0.0 ? amplitude * std::cyl_bessel_j(1.0, xi * r / radius) * x.x() / r : 0.0;
        return x.z() - depth - eta;
      }));
  const double omega = std::sqrt(fluids.surface_tension * xi * xi * xi /
                                 (fluids.liquid_density * radius * radius * radius) *
                                 std::tanh(xi * depth / radius));
  const double period = 2.0 * pi / omega;
  auto centroid_x = [&](const std::vector<double>& c) {
    double moment = 0.0, volume = 0.0;
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const std::size_t n = grid.cell_index(i, j, k);
          const double v = c[n] * grid.open_volume_fraction[n];
          moment += v * grid.cell_centre(i, j, k).x();
          volume += v;
        }
      }
    }
    return moment / volume;
  };
  std::vector<double> crossings;
  double previous = centroid_x(state.volume_fraction);
  const double swing = std::abs(previous) / 3.0;
  bool armed = true;
  double previous_time = 0.0;
  const double volume0 = solver.liquid_volume(state);
  double volume_drift = 0.0;
  int steps = 0;
  const FrameMotion zero_g;
  while (crossings.size() < 3 && state.time < 2.0 * period) {
    const StepReport report = solver.step(state, zero_g, 2.0 * period);
    ++steps;
    volume_drift = std::max(volume_drift, std::abs(report.liquid_volume / volume0 - 1.0));
    const double x = centroid_x(state.volume_fraction);
    // A crossing counts once the centroid has swung out to a third of its initial offset since
    // the previous one (hysteresis against jitter of the centroid near zero).
    armed = armed || std::abs(x) > swing;
    if (armed && (x < 0.0) != (previous < 0.0)) {
      crossings.push_back(previous_time + (state.time - previous_time) * previous / (previous - x));
      armed = false;
    }
    previous = x;
    previous_time = state.time;
  }
  ASSERT_EQ(crossings.size(), 3u) << "fewer than three zero crossings in two periods";
  const double measured = 1.0 / (crossings[2] - crossings[0]);
  const double exact = omega / (2.0 * pi);
  const double error = std::abs(measured / exact - 1.0);
  std::printf("capillary slosh theta = 90 deg, R = 45 mm, h/R = 2, R/h_cell = %d (grid %dx%dx%d): "
              "%d steps to t = %.3f s, zero crossings %.4f %.4f %.4f s, volume drift %.1e\n",
              cells_per_radius, grid.cells.x(), grid.cells.y(), grid.cells.z(), steps, state.time,
              crossings[0], crossings[1], crossings[2], volume_drift);
  std::printf("  first-mode frequency %.4f Hz vs %.4f Hz: relative error measured %.3e, tolerance "
              "%.3e\n",
              measured, exact, error, frequency_tolerance);
  EXPECT_LT(error, frequency_tolerance);
  EXPECT_LT(volume_drift, 1e-10);
}

#ifndef SLOSHKIT_ST_LONG
TEST(CapillarySlosh, FlatMeniscusFirstModeFrequencyAtROverH8) {
  check_capillary_slosh(8, 3e-2);
}
#else
TEST(CapillarySlosh, FlatMeniscusFirstModeFrequencyAtROverH16) {
  check_capillary_slosh(16, 3e-2);
}
#endif

} // namespace
} // namespace sloshkit::vof
