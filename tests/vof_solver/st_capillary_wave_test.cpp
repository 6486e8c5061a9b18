// Capillary wave against Prosperetti's initial-value solution (docs/benchmarks.md
// 3.b; Popinet & Zaleski 1999, Popinet 2009, Basilisk src/test/capwave.c): wavelength 1, initial
// interface y = 1 + 0.01 cos(2 pi x), rho1 = rho2 = 1, sigma = 1, mu1 = mu2 = 0.0182571749236
// (La = 3000), zero gravity, run to t = 2.2426211256 (omega0 t = 24.98). Error: the RMS over all
// steps of (a - a_Prosperetti) / a0.
//
// Domain: the solver has no periodic boundaries, so this is the half wavelength x in [0, 1/2]
// between free-slip walls, the crest on the wall x = 0 and the trough on x = 1/2 (the walls are
// the symmetry planes of the periodic wave; the height functions mirror across box walls), fluid
// depth 1 above and below (tanh(k) = 1 - 7e-6), one cell thick in z (2-D). a(t) is the amplitude
// of the cos(k x) mode of the column heights H_i = h sum_j c_ij, divided by the column average
// of cos over a cell, sin(k h/2) / (k h/2), so a pure mode is measured exactly.

#include "st_prosperetti.hpp"

#include "sloshkit/vof_solver/flow_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double amplitude0 = 0.01;
constexpr double viscosity = 0.0182571749236;
constexpr double end_time = 2.2426211256;

struct WaveResult {
  double rms_error = 0.0; // RMS of (a - a_exact) / a0 over the steps
  double max_error = 0.0;
  int steps = 0;
  int capillary_steps = 0;
};

WaveResult run_capillary_wave(int points_per_wavelength) {
  const double h = 1.0 / points_per_wavelength;
  const Eigen::Vector3i cells(points_per_wavelength / 2, 2 * points_per_wavelength, 1);
  const mesher::CutCellGrid grid = mesher::make_box_grid(cells, h);
  const double k = 2.0 * pi;
  Fluids fluids;
  fluids.liquid_density = 1.0;
  fluids.gas_density = 1.0;
  fluids.liquid_viscosity = viscosity;
  fluids.gas_viscosity = viscosity;
  fluids.surface_tension = 1.0;
  SolverOptions options;
  options.wall = WallCondition::free_slip;
  FlowSolver solver(grid, fluids, options);

  // c of each cell: the x-average over the cell of the liquid depth of y < 1 + a0 cos(k x) in
  // it (midpoint rule on 256 sub-columns; the interface is single-valued).
  std::vector<double> c(grid.cell_count(), 0.0);
  constexpr int sub_columns = 256;
  for (int j = 0; j < cells.y(); ++j) {
    for (int i = 0; i < cells.x(); ++i) {
      double sum = 0.0;
      for (int s = 0; s < sub_columns; ++s) {
        const double x = (i + (s + 0.5) / sub_columns) * h;
        const double surface = 1.0 + amplitude0 * std::cos(k * x);
        sum += std::clamp((surface - j * h) / h, 0.0, 1.0);
      }
      c[grid.cell_index(i, j, 0)] = sum / sub_columns;
    }
  }
  FluidState state = solver.make_state(c);

  const test::ProsperettiWave exact(k, viscosity / fluids.liquid_density, fluids.liquid_density,
                                    fluids.gas_density, fluids.surface_tension);
  const double cell_average = std::sin(0.5 * k * h) / (0.5 * k * h);
  auto amplitude = [&](const std::vector<double>& volume_fraction) {
    std::vector<double> height(static_cast<std::size_t>(cells.x()), 0.0);
    double mean = 0.0;
    for (int i = 0; i < cells.x(); ++i) {
      for (int j = 0; j < cells.y(); ++j) {
        height[static_cast<std::size_t>(i)] += h * volume_fraction[grid.cell_index(i, j, 0)];
      }
      mean += height[static_cast<std::size_t>(i)] / cells.x();
    }
    double projection = 0.0;
    for (int i = 0; i < cells.x(); ++i) {
      projection += (height[static_cast<std::size_t>(i)] - mean) * std::cos(k * (i + 0.5) * h);
    }
    return 2.0 * projection / cells.x() / cell_average;
  };

  WaveResult result;
  const FrameMotion zero_g;
  double sum_squared = 0.0;
  while (state.time < end_time * (1.0 - 1e-12)) {
    const StepReport report = solver.step(state, zero_g, end_time - state.time);
    if (report.active_limit == TimeStepLimit::capillary) {
      ++result.capillary_steps;
    }
    const double error =
        amplitude(state.volume_fraction) / amplitude0 - exact.amplitude(state.time);
    sum_squared += error * error;
    result.max_error = std::max(result.max_error, std::abs(error));
    ++result.steps;
  }
  result.rms_error = std::sqrt(sum_squared / result.steps);
  return result;
}

#ifndef SLOSHKIT_ST_LONG
// The reference itself against the Gerris table test/capwave/prosperetti (docs/benchmarks.md 3.b):
// |a|/a0 at omega0 t = 3.38877, 6.84533, ... (alternating sign, starting negative).
TEST(CapillaryWave, ProsperettiReferenceMatchesTheGerrisTable) {
  const test::ProsperettiWave exact(2.0 * pi, viscosity, 1.0, 1.0, 1.0);
  const double tau[7] = {3.38877, 6.84533, 10.3019, 13.7584, 17.215, 20.6715, 24.1281};
  const double table[7] = {0.729933, 0.499523, 0.348956, 0.240710, 0.167613, 0.115810, 0.080564};
  double worst = 0.0;
  for (int n = 0; n < 7; ++n) {
    const double a = exact.amplitude(tau[n] / exact.omega0());
    const double sign = n % 2 == 0 ? -1.0 : 1.0;
    worst = std::max(worst, std::abs(a - sign * table[n]));
  }
  std::printf("Prosperetti reference: omega0 = %.10f (published 11.1366559937), a(0)/a0 = "
              "%.12f; max deviation from the Gerris table measured %.3e, tolerance 2e-6\n",
              exact.omega0(), exact.amplitude(0.0), worst);
  EXPECT_NEAR(exact.omega0(), 11.1366559937, 1e-9);
  EXPECT_NEAR(exact.amplitude(0.0), 1.0, 1e-8);
  EXPECT_LT(worst, 2e-6); // the table has six decimals
}

void check_wave(int points_per_wavelength, double tolerance) {
  const WaveResult r = run_capillary_wave(points_per_wavelength);
  std::printf("capillary wave, %d points per wavelength: %d steps (%d capillary-limited); RMS "
              "error / a0 measured %.4e, tolerance %.3g (max %.3e)\n",
              points_per_wavelength, r.steps, r.capillary_steps, r.rms_error, tolerance,
              r.max_error);
  EXPECT_LT(r.rms_error, tolerance);
}

TEST(CapillaryWave, MatchesProsperettiAt16PointsPerWavelength) {
  check_wave(16, 0.03);
}

TEST(CapillaryWave, MatchesProsperettiAt32PointsPerWavelength) {
  check_wave(32, 0.01);
}
#else
// The further demand of docs/benchmarks.md 3.b: <= 0.004 at 64 points per wavelength, observed
// order >= 1.5.
TEST(CapillaryWave, ConvergesAt64PointsPerWavelength) {
  const WaveResult coarse = run_capillary_wave(32);
  const WaveResult fine = run_capillary_wave(64);
  const double order = std::log2(coarse.rms_error / fine.rms_error);
  std::printf("capillary wave: RMS error / a0 at 32 points %.4e, at 64 points measured %.4e, "
              "tolerance 0.004; observed order measured %.3f, tolerance >= 1.5\n",
              coarse.rms_error, fine.rms_error, order);
  EXPECT_LT(fine.rms_error, 0.004);
  EXPECT_GE(order, 1.5);
}
#endif

} // namespace
} // namespace sloshkit::vof
