// Oscillating drop, 3-D, mode l = 2 (docs/benchmarks.md 3.c): Shin & Juric 2002
// (JCP 180:427) setup, R = 1, rho_i = 10, rho_o = 0.1, mu_i = 5e-2, mu_o = 5e-4, sigma = 10, zero
// gravity, r(theta) = R (1 + 0.05 P2(cos theta)). Reference: Lamb, Hydrodynamics sec. 275, with
// both densities,
//   omega_l^2 = l (l - 1) (l + 1) (l + 2) sigma / (R^3 [(l + 1) rho_i + l rho_o])
// (l = 2: 24 sigma / (R^3 (3 rho_i + 2 rho_o)), omega = 2.8190 for R = 1). Viscosity damps the
// mode on tau = R^2 / (5 nu_i) = 40, which shifts the frequency by 1 - sqrt(1 - 1/(omega tau)^2)
// = 4e-5, and the amplitude 0.05 R shifts it by O(0.05^2); both are far below the tolerances.
//
// Domain: the octant x, y, z in [0, 2] of the drop centred on the box corner (free-slip walls =
// the symmetry planes of the axisymmetric P2 mode; height functions mirror across box walls).
// Signal: Q(t) = int_liquid (z^2 - (x^2 + y^2) / 2) dV, proportional to the P2 amplitude and zero
// for a sphere; the period is the time between its first and third zero crossing (linear
// interpolation between steps), unaffected by the exponential damping. R is the equivalent
// radius of the discrete initial volume.

#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

struct OscillationResult {
  double omega = 0.0;      // measured, rad/s
  double omega_lamb = 0.0; // Lamb's, for the equivalent radius
  int crossings = 0;
  int steps = 0;
  double volume_change = 0.0; // |V_end / V_0 - 1|
};

OscillationResult run_oscillating_drop(int cells_per_diameter) {
  const double radius = 1.0;
  const double h = 2.0 * radius / cells_per_diameter;
  const mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i::Constant(cells_per_diameter), h);
  Fluids fluids;
  fluids.liquid_density = 10.0;
  fluids.gas_density = 0.1;
  fluids.liquid_viscosity = 5e-2;
  fluids.gas_viscosity = 5e-4;
  fluids.surface_tension = 10.0;
  SolverOptions options;
  options.wall = WallCondition::free_slip;
  FlowSolver solver(grid, fluids, options);

  const double epsilon = 0.05;
  // Distance-like level set of r = R (1 + epsilon P2(cos theta)) (|grad| = 1 + O(epsilon)).
  const std::vector<double> c = volume_fraction_from_level_set(
      grid,
      [&](const Eigen::Vector3d& x) {
        const double r = x.norm();
        const double mu = r > 0.0 ? x.z() / r : 1.0;
        return r - radius * (1.0 + epsilon * 0.5 * (3.0 * mu * mu - 1.0));
      },
      4);
  FluidState state = solver.make_state(c);
  const double volume0 = solver.liquid_volume(state);
  OscillationResult result;
  const double equivalent_radius = std::cbrt(3.0 * 8.0 * volume0 / (4.0 * pi));
  const double l = 2.0;
  result.omega_lamb = std::sqrt(l * (l - 1.0) * (l + 1.0) * (l + 2.0) * fluids.surface_tension /
                                (std::pow(equivalent_radius, 3) *
                                 ((l + 1.0) * fluids.liquid_density + l * fluids.gas_density)));

  auto quadrupole = [&](const std::vector<double>& volume_fraction) {
    double q = 0.0;
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const Eigen::Vector3d x = grid.cell_centre(i, j, k);
          q += volume_fraction[grid.cell_index(i, j, k)] *
               (x.z() * x.z() - 0.5 * (x.x() * x.x() + x.y() * x.y()));
        }
      }
    }
    return q * h * h * h;
  };

  const double period = 2.0 * pi / result.omega_lamb;
  const double end_time = 1.35 * period; // past the third zero crossing at 1.25 periods
  const FrameMotion zero_g;
  double previous_time = 0.0;
  double previous_q = quadrupole(state.volume_fraction);
  std::vector<double> crossing_times;
  while (state.time < end_time && crossing_times.size() < 3) {
    solver.step(state, zero_g, end_time - state.time);
    ++result.steps;
    const double q = quadrupole(state.volume_fraction);
    if ((q > 0.0) != (previous_q > 0.0)) {
      crossing_times.push_back(previous_time +
                               (state.time - previous_time) * previous_q / (previous_q - q));
    }
    previous_time = state.time;
    previous_q = q;
  }
  result.crossings = static_cast<int>(crossing_times.size());
  if (result.crossings == 3) {
    result.omega = 2.0 * pi / (crossing_times[2] - crossing_times[0]);
  }
  result.volume_change = std::abs(solver.liquid_volume(state) / volume0 - 1.0);
  return result;
}

void check_oscillation(int cells_per_diameter, double tolerance) {
  const OscillationResult r = run_oscillating_drop(cells_per_diameter);
  const double error = std::abs(r.omega / r.omega_lamb - 1.0);
  std::printf("oscillating drop l = 2, D/h = %d: %d steps, %d zero crossings; omega measured "
              "%.5f vs Lamb %.5f: relative error measured %.3e, tolerance %.3g; volume change "
              "%.2e\n",
              cells_per_diameter, r.steps, r.crossings, r.omega, r.omega_lamb, error, tolerance,
              r.volume_change);
  ASSERT_EQ(r.crossings, 3);
  EXPECT_LT(error, tolerance);
  EXPECT_LT(r.volume_change, 1e-10);
}

#ifndef SLOSHKIT_ST_LONG
// Coarse: D/h = 12 (R/h = 6), where the curvature error is a few per cent (curvature_sphere_test:
// rms 5 % at R/h = 5) and the frequency goes with sqrt(kappa): tolerance 3 %.
TEST(OscillatingDrop, RayleighLambFrequencyAtDOverH12) {
  check_oscillation(12, 3e-2);
}

// The demand of docs/benchmarks.md 3.c: within 2 % at D/h >= 25 (330 steps on 26^3 cells).
TEST(OscillatingDrop, RayleighLambFrequencyAtDOverH26) {
  check_oscillation(26, 2e-2);
}
#else
// Convergence check at twice the resolution (52^3 cells, ~930 steps).
TEST(OscillatingDrop, RayleighLambFrequencyAtDOverH52) {
  check_oscillation(52, 1e-2);
}
#endif

} // namespace
} // namespace sloshkit::vof
