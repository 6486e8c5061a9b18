// The SPICEsat tank in zero g from the "both ends" state: 70 % water, the
// gas as a slab across the middle of the straight part, static contact angle 40 deg on the cut
// walls, sigma = 0.0728 N/m, no-slip walls, 20 s of relaxation. There is no analytic end state (the
// equilibrium position of the bubble is not unique, docs/benchmarks.md 2.3); the checks are those
// of a robust run and of its energy budget (st_zero_g_energy_test.cpp for the definitions):
//   - no blow-up (FlowSolver::step throws SolverError on non-finite or runaway values),
//   - liquid volume kept to 1e-12 relative over the run,
//   - kinetic energy decaying: the mean over the last fifth of the run below half its peak,
//   - total energy E = K + sigma (A_lg - cos(theta) A_wet) never above E(0) + 15 % of
//     sigma A_lg(0) (twice the noise of the geometric measure, st_zero_g_energy_test.cpp),
//   - the cumulative capillary work W_sigma never above the most any interface could release,
//     E_sigma(0) + sigma cos(theta) A_wall (A_lg >= 0, A_wet <= A_wall): parasitic work grows
//     without bound (with small-cell merging at 5e-4 J/s); its excess over the geometric release
//     E_sigma(0) - E_sigma(t) is printed (not asserted over 20 s: the geometric measure's noise,
//     +-6e-5 J, is of the size of the 6 mm excess),
//   - max|u| <= 5 u_cap (all faces), u_cap = sqrt(sigma / (rho_l R)) = 0.040 m/s,
//   - no flotsam: liquid (c > 1e-3) in face-connected pieces smaller than 1 % of the liquid
//     volume holds less than 1e-3 of it.
// Long suite only. ST_SPICESAT_SPACING (m, default 6e-3; 3e-3 is the cases' grid),
// ST_SPICESAT_CLOSE (small-cell threshold, default 0; the cases use 0.01) and ST_SPICESAT_END (s,
// default 20) set the grid and the run length.

#include "st_zero_g_energy.hpp"

#include <gtest/gtest.h>

namespace sloshkit::vof {
namespace {

TEST(SpicesatZeroG, BothEndsRelaxationIsRobust) {
  test::ZeroGCase spec;
  spec.spacing = test::env_or("ST_SPICESAT_SPACING", 6e-3);
  spec.small_cell_threshold = test::env_or("ST_SPICESAT_CLOSE", 0.0);
  const double end_time = test::env_or("ST_SPICESAT_END", 20.0);
  const test::ZeroGRun run = test::run_zero_g(spec, end_time, end_time / 80.0, true);
  double peak = 0.0, tail_sum = 0.0, energy_excess = -1e300, max_velocity = 0.0;
  double work_excess = -1e300, max_work = 0.0;
  int tail_samples = 0;
  const double e0 = run.initial.surface_energy;
  for (const test::EnergySample& s : run.samples) {
    peak = std::max(peak, s.kinetic);
    energy_excess = std::max(energy_excess, s.kinetic + s.surface - e0);
    work_excess = std::max(work_excess, s.capillary_work - (e0 - s.surface));
    max_work = std::max(max_work, s.capillary_work);
    max_velocity = std::max(max_velocity, s.max_velocity);
    if (s.time > 0.8 * end_time) {
      tail_sum += s.kinetic;
      ++tail_samples;
    }
  }
  const double tail = tail_sum / std::max(tail_samples, 1);
  const double tolerance = 0.15 * spec.surface_tension * run.initial.interface_area;
  const double available =
      e0 + spec.surface_tension *
               std::cos(spec.contact_angle_deg * 3.14159265358979323846 / 180.0) *
               run.initial.total_wall_area;
  const double u_cap = std::sqrt(spec.surface_tension / (998.0 * 0.045));
  const mesher::CutCellGrid& grid = run.setup.grid;
  std::printf("SPICEsat zero g, both ends 70 %%, 40 deg, h = %.1f mm (grid %dx%dx%d): %d steps to "
              "t = %.2f s in %.0f s wall (capillary limit %d steps, advective %d, viscous %d)\n",
              1e3 * spec.spacing, grid.cells.x(), grid.cells.y(), grid.cells.z(), run.steps,
              run.samples.back().time, run.wall_seconds,
              run.limit_count[static_cast<std::size_t>(TimeStepLimit::capillary)],
              run.limit_count[static_cast<std::size_t>(TimeStepLimit::advective)],
              run.limit_count[static_cast<std::size_t>(TimeStepLimit::viscous)]);
  std::printf("  liquid volume drift measured %.2e, tolerance 1e-12\n", run.volume_drift);
  std::printf("  kinetic energy: peak %.3e J, mean over the last fifth %.3e J: ratio measured "
              "%.3e, tolerance 0.5\n",
              peak, tail, tail / peak);
  std::printf("  max_t E(t) - E(0) measured %.3e J, tolerance %.3e J\n", energy_excess, tolerance);
  std::printf("  max_t W_sigma(t) - (E_sigma(0) - E_sigma(t)) measured %.3e J (printed; 15 %% of "
              "sigma A_lg(0) = %.3e J)\n",
              work_excess, tolerance);
  std::printf("  max_t W_sigma(t) measured %.3e J, bound (largest possible release) %.3e J\n",
              max_work, available);
  std::printf("  max|u| / u_cap measured %.2f, tolerance 5\n", max_velocity / u_cap);
  std::printf("  flotsam (pieces < 1 %% of the liquid) measured %.2e of the liquid, tolerance "
              "1e-3\n",
              run.flotsam);
  EXPECT_LT(run.volume_drift, 1e-12);
  EXPECT_LT(tail, 0.5 * peak);
  EXPECT_LE(energy_excess, tolerance);
  EXPECT_LE(max_work, available);
  EXPECT_LE(max_velocity, 5.0 * u_cap);
  EXPECT_LT(run.flotsam, 1e-3);
}

} // namespace
} // namespace sloshkit::vof
