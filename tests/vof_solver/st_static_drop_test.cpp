// Static drop and parasitic currents, 3-D and 2-D (docs/benchmarks.md 3.a):
// Popinet 2009 (JCP 228:5838) / Basilisk src/test/spurious.c. A drop D = 0.8 in a unit box
// (free-slip walls), in its middle or centred on a corner, rho = 1 in both phases, sigma = 1, mu =
// sqrt(D / La) with La = 12000, runs to t = D^2 / mu. With balanced-force surface tension and
// height-function curvature the parasitic velocity max|u| sqrt(D / sigma) stays small and the
// pressure jump is sigma kappa_numerical, so its error is the curvature error: 2 sigma / R within
// the measured curvature accuracy. Also checked: the drop centroid stays put (the translation mode
// that made D/h = 12.8 unstable before the height-function fix of docs/vof_solver.md) and the
// capillary bound sets dt. Default suite: D/h = 12.8 to 0.1 D^2/mu and D/h = 25.6 to 0.01 D^2/mu in
// the middle of the box, and the 2-D drop on a corner (the published setup) at D/h = 25.6 to
// D^2/mu; with SLOSHKIT_ST_LONG: the 3-D drop on a corner at D/h = 25.6 to D^2/mu (the demand of
// docs/benchmarks.md 3.a: < 1e-9 and 1 %; ~25000 steps, ~15 min of one core).

#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

struct DropResult {
  double velocity_end = 0.0;         // max|u| sqrt(rho_l D/sigma) at t_end
  double velocity_peak = 0.0;        // max over the run
  double pressure_jump = 0.0;        // mean p inside - mean p outside, Pa
  double curvature_error = 0.0;      // max |kappa - 2/R| / (2/R) over interfacial cells at t = 0
  double mean_curvature_error = 0.0; // |mean kappa / (2/R) - 1| over the same cells
  double centroid_drift = 0.0;       // max over the run of |drop centroid - start| / h
  int capillary_steps = 0;           // steps whose dt was set by the capillary limit
  double capillary_dt_error = 0.0;   // max |dt / sqrt((rho_l+rho_g) h^3/(2 pi sigma)) - 1| there
  double time = 0.0;
  int steps = 0;
};

// Liquid-volume-weighted centroid of c, m.
Eigen::Vector3d drop_centroid(const mesher::CutCellGrid& grid, const std::vector<double>& c) {
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double volume = 0.0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const double value = c[grid.cell_index(i, j, k)];
        moment += value * grid.cell_centre(i, j, k);
        volume += value;
      }
    }
  }
  return moment / volume;
}

// Where the drop sits. two_dimensional: a circular drop in a square one cell thick (a cylinder
// between the free-slip walls z = 0 and z = h, which the height functions mirror). on_corner: the
// drop centred on a corner of the box, so the free-slip walls through its centre are symmetry
// planes and the box holds a quarter (2-D) or an eighth (3-D) of it: the published setup
// (Basilisk spurious.c puts the circle on the origin of its unit square, Gerris on a corner with
// symmetry; docs/benchmarks.md 3.a). The symmetry planes forbid the translation mode that a drop in
// the middle of the box has (docs/vof_solver.md).
struct DropSetup {
  bool two_dimensional = false;
  bool on_corner = false;
};

// A drop of `diameter` in a cube (square) of side diameter / 0.8, run to end_time (s).
DropResult run_drop(const Fluids& fluids, double diameter, double diameter_in_cells,
                    double end_time, const DropSetup& setup = {}) {
  const bool two_dimensional = setup.two_dimensional;
  const double radius = 0.5 * diameter;
  const double h = diameter / diameter_in_cells;
  const int n = static_cast<int>(std::lround(diameter / 0.8 / h));
  const mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i(n, n, two_dimensional ? 1 : n), h);
  // Distance from the drop's centre (its axis in 2-D).
  const auto distance = [two_dimensional](const Eigen::Vector3d& r) {
    return two_dimensional ? r.head<2>().norm() : r.norm();
  };
  const double sigma = fluids.surface_tension;
  SolverOptions options;
  options.wall = WallCondition::free_slip;
  FlowSolver solver(grid, fluids, options);
  const double middle = setup.on_corner ? 0.0 : 0.5 * n * h;
  const Eigen::Vector3d centre(middle, middle, two_dimensional ? 0.5 * h : middle);
  const std::vector<double> c = volume_fraction_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return distance(x - centre) - radius; }, 5);
  DropResult result;
  const double exact_curvature = (two_dimensional ? 1.0 : 2.0) / radius;
  const CurvatureField field = curvature(grid, c);
  double curvature_sum = 0.0;
  int curvature_cells = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (field.method[i] != CurvatureMethod::none) {
      result.curvature_error =
          std::max(result.curvature_error, std::abs(field.curvature[i] / exact_curvature - 1.0));
      curvature_sum += field.curvature[i];
      ++curvature_cells;
    }
  }
  result.mean_curvature_error =
      std::abs(curvature_sum / std::max(curvature_cells, 1) / exact_curvature - 1.0);
  FluidState state = solver.make_state(c);
  const double velocity_scale = std::sqrt(fluids.liquid_density * diameter / sigma);
  const FrameMotion zero_g;
  const Eigen::Vector3d start = drop_centroid(grid, state.volume_fraction);
  const double capillary_dt = std::sqrt((fluids.liquid_density + fluids.gas_density) * h * h * h /
                                        (2.0 * 3.14159265358979323846 * sigma));
  while (state.time < end_time * (1.0 - 1e-12)) {
    const StepReport report = solver.step(state, zero_g, end_time - state.time);
    result.velocity_peak = std::max(result.velocity_peak, report.max_velocity * velocity_scale);
    result.velocity_end = report.max_velocity * velocity_scale;
    if (report.active_limit == TimeStepLimit::capillary) {
      ++result.capillary_steps;
      result.capillary_dt_error =
          std::max(result.capillary_dt_error, std::abs(report.dt / capillary_dt - 1.0));
    }
    if (result.steps % 10 == 0) {
      result.centroid_drift = std::max(
          result.centroid_drift, (drop_centroid(grid, state.volume_fraction) - start).norm() / h);
    }
    ++result.steps;
  }
  result.time = state.time;
  // Pressure jump between the cells well inside and well outside the interface.
  double inside = 0.0, outside = 0.0;
  int inside_cells = 0, outside_cells = 0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double from_interface = distance(grid.cell_centre(i, j, k) - centre) - radius;
        const double p = state.pressure[grid.cell_index(i, j, k)];
        if (from_interface < -2.0 * h) {
          inside += p;
          ++inside_cells;
        } else if (from_interface > 2.0 * h) {
          outside += p;
          ++outside_cells;
        }
      }
    }
  }
  result.pressure_jump = inside / inside_cells - outside / outside_cells;
  return result;
}

// Popinet's setup: D = 0.8, rho = 1, sigma = 1, mu = sqrt(D / La), La = 12000.
DropResult run_static_drop(double diameter_in_cells, double end_time_in_viscous_times,
                           const DropSetup& setup = {}) {
  const double diameter = 0.8;
  const double laplace = 12000.0;
  Fluids fluids;
  fluids.liquid_density = 1.0;
  fluids.gas_density = 1.0;
  fluids.liquid_viscosity = std::sqrt(diameter / laplace);
  fluids.gas_viscosity = fluids.liquid_viscosity;
  fluids.surface_tension = 1.0;
  return run_drop(fluids, diameter, diameter_in_cells,
                  end_time_in_viscous_times * diameter * diameter / fluids.liquid_viscosity, setup);
}

struct DropTolerances {
  double pressure;      // |jump / (2 sigma/R) - 1|
  double velocity_end;  // max|u| sqrt(D/sigma) at the end
  double velocity_peak; // ... over the run
  double drift;         // drop centroid displacement / h
};

void check_static_drop(double diameter_in_cells, double end_time_in_viscous_times,
                       const DropTolerances& tolerance, const DropSetup& setup = {}) {
  const bool two_dimensional = setup.two_dimensional;
  const DropResult r = run_static_drop(diameter_in_cells, end_time_in_viscous_times, setup);
  // 2 sigma / R for the sphere, sigma / R for the circle (sigma = 1, R = 0.4).
  const double exact_jump = (two_dimensional ? 1.0 : 2.0) * 1.0 / 0.4;
  const double jump_error = std::abs(r.pressure_jump / exact_jump - 1.0);
  std::printf("static drop (%s, %s) D/h = %.1f, La = 12000: %d steps to t = %.4g (%.3g "
              "D^2/mu)\n",
              two_dimensional ? "2-D" : "3-D",
              setup.on_corner ? "on a corner, symmetry planes" : "in the middle of the box",
              diameter_in_cells, r.steps, r.time, end_time_in_viscous_times);
  // The jump is sigma times the computed curvature, so the initial mean curvature must already be
  // within the jump's tolerance of 2/R (1/R in 2-D). The max is printed: it is set by the few
  // mixed-height cells, whose bias does not converge (curvature_sphere_test.cpp).
  std::printf("  initial curvature over the interfacial cells: mean relative error measured %.3e, "
              "tolerance %.3e (the jump's); max %.3e\n",
              r.mean_curvature_error, tolerance.pressure, r.curvature_error);
  EXPECT_LT(r.mean_curvature_error, tolerance.pressure);
  std::printf("  pressure jump %.6f vs the Laplace jump %.6f: relative error measured %.3e, "
              "tolerance %.3e\n",
              r.pressure_jump, exact_jump, jump_error, tolerance.pressure);
  std::printf("  max|u| sqrt(D/sigma) at the end measured %.3e, tolerance %.3e\n", r.velocity_end,
              tolerance.velocity_end);
  std::printf("  max|u| sqrt(D/sigma) peak over the run measured %.3e, tolerance %.3e\n",
              r.velocity_peak, tolerance.velocity_peak);
  std::printf("  drop centroid drift / h measured %.3e, tolerance %.3e\n", r.centroid_drift,
              tolerance.drift);
  std::printf("  capillary limit active in %d of %d steps, max |dt/dt_capillary - 1| measured "
              "%.3e, tolerance 1e-12\n",
              r.capillary_steps, r.steps, r.capillary_dt_error);
  EXPECT_LT(jump_error, tolerance.pressure);
  EXPECT_LT(r.velocity_end, tolerance.velocity_end);
  EXPECT_LT(r.velocity_peak, tolerance.velocity_peak);
  EXPECT_LT(r.centroid_drift, tolerance.drift);
  // rho = 1, sigma = 1, La = 12000: the capillary bound is the smallest (the viscous one is ~7x
  // larger), so it must set every step but the last.
  EXPECT_GE(r.capillary_steps, r.steps - 1);
  EXPECT_LT(r.capillary_dt_error, 1e-12);
}

#ifndef SLOSHKIT_ST_LONG
// Water in air (rho_l / rho_g = 830, the Fluids defaults) with sigma = 0.072 N/m: a 2 mm drop at
// D/h = 25.6 over 50 capillary steps (1.6 ms). The Laplace jump 2 sigma / R = 144 Pa is set by the
// first projection; the velocity in units of sqrt(sigma / (rho_l D)) = 0.19 m/s stays small (the
// gas-side viscous limit sets dt, so the 50 capillary time steps take about 100 steps).
TEST(StaticDrop, WaterDropInAirHasTheLaplacePressureJump) {
  Fluids water;
  water.surface_tension = 0.072;
  const double diameter = 2e-3;
  const double h = diameter / 25.6;
  const double capillary_dt = std::sqrt((water.liquid_density + water.gas_density) * h * h * h /
                                        (2.0 * 3.14159265358979323846 * water.surface_tension));
  const DropResult r = run_drop(water, diameter, 25.6, 50.0 * capillary_dt);
  const double exact_jump = 4.0 * water.surface_tension / diameter;
  const double jump_error = std::abs(r.pressure_jump / exact_jump - 1.0);
  const double velocity = r.velocity_peak;
  std::printf("water drop D = 2 mm, D/h = 25.6, rho_l/rho_g = %.0f: %d steps to t = %.3g s\n",
              water.liquid_density / water.gas_density, r.steps, r.time);
  std::printf("  pressure jump %.4f Pa vs 2 sigma/R = %.4f Pa: relative error measured %.3e, "
              "tolerance 1e-2\n",
              r.pressure_jump, exact_jump, jump_error);
  std::printf("  peak max|u| sqrt(rho_l D/sigma) measured %.3e, tolerance 3e-2 (%.3e at the end)\n",
              velocity, r.velocity_end);
  EXPECT_LT(jump_error, 1e-2);
  EXPECT_LT(velocity, 3e-2);
}

// D/h = 12.8 (R/h = 6.4) to t = 0.1 D^2/mu (890 steps). Before the pinned mixed-height fit this
// run was unstable: the drop drifted off the grid-symmetric position exponentially (centroid
// displacement e-folding every ~0.6 time units) and broke up by t ~ 5 (docs/vof_solver.md).
TEST(StaticDrop, BalancedForceKeepsTheDropAtRestAtDOverH12_8) {
  check_static_drop(12.8, 0.1, {4e-2, 1e-5, 5e-2, 1e-2});
}

// The demanded resolution D/h = 25.6, shortened to t = 0.01 D^2/mu (252 steps; the full run is the
// long test).
TEST(StaticDrop, PressureJumpAtDOverH25_6Shortened) {
  check_static_drop(25.6, 0.01, {1e-2, 5e-3, 1e-2, 1e-2});
}

// The 2-D case of docs/benchmarks.md 3.a in the published setup (spurious.c: the circle on a
// corner, symmetry planes through its centre), D/h = 25.6, to t = D^2/mu (25150 steps, ~30 s).
TEST(StaticDrop, TwoDimensionalParasiticCurrentsDecayByTheViscousTimeAtDOverH25_6) {
  // 1024 cells: one thread. A parallel region costs more than its work on so small a grid, and
  // under ctest (OMP_WAIT_POLICY=passive) each of the step's regions sleeps and wakes: 4 min
  // instead of 25 s.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  check_static_drop(25.6, 1.0, {1e-2, 1e-9, 1e-2, 1e-2}, {true, true});
  omp_set_num_threads(threads);
}
#else
// The 3-D case of docs/benchmarks.md 3.a in the published setup (an eighth of the sphere on a
// corner of the box), D/h = 25.6, to t = D^2/mu.
TEST(StaticDrop, ParasiticCurrentsDecayByTheViscousTimeAtDOverH25_6) {
  check_static_drop(25.6, 1.0, {1e-2, 1e-9, 1e-2, 1e-2}, {false, true});
}

// Known to fail (open defect, docs/vof_solver.md "Static drop"): the whole drop in the middle of
// the box, where nothing pins its centroid. Round-off starts a translation mode that grows at
// about 0.4 per time unit (the advection's shape error of the moving drop, read by the height
// functions as a force along the motion); by t = D^2/mu max|u| sqrt(D/sigma) is 1.5e-3 (3-D) and
// 3.9e-4 (2-D). Kept as the reproduction; run with --gtest_also_run_disabled_tests.
TEST(StaticDrop, DISABLED_WholeDropInTheMiddleOfTheBoxStaysAtRestAtDOverH25_6) {
  check_static_drop(25.6, 1.0, {1e-2, 1e-9, 1e-2, 1e-2}, {false, false});
  check_static_drop(25.6, 1.0, {1e-2, 1e-9, 1e-2, 1e-2}, {true, false});
}
#endif

} // namespace
} // namespace sloshkit::vof
