// The SPICEsat tank in zero g from the "both ends" state (issue 4 validation 6): 70 % water, the
// gas as a slab across the middle of the straight part, static contact angle 40 deg on the cut
// walls, sigma = 0.0728 N/m, no-slip walls. There is no analytic end state (the equilibrium
// position of the bubble is not unique, VALIDATION.md 2.3); the checks are those of a robust run:
//   - no blow-up (FlowSolver::step throws SolverError on non-finite or runaway values),
//   - liquid volume kept to 1e-12 relative over the run,
//   - kinetic energy decaying: the mean over the last fifth of the run below half its peak,
//   - no flotsam: liquid (c > 1e-3) in face-connected pieces smaller than 1 % of the liquid
//     volume holds less than 1e-3 of it.
// Long suite only. ST_SPICESAT_SPACING (m, default 6e-3) and ST_SPICESAT_END (s, default 20) set
// the grid and the run length.

#include "st_contact_fit.hpp"

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/fill.hpp"
#include "sloshkit/mesher/tank.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace sloshkit::vof {
namespace {

double env_or(const char* name, double fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::atof(value) : fallback;
}

// Volume fraction of the liquid held in face-connected pieces (cells with c > 1e-3) smaller than
// 1 % of the liquid volume.
double flotsam_fraction(const mesher::CutCellGrid& grid, const std::vector<double>& c) {
  const std::size_t count = grid.cell_count();
  std::vector<int> label(count, -1);
  std::vector<double> piece_volume;
  double total = 0.0;
  std::vector<Eigen::Vector3i> stack;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t start = grid.cell_index(i, j, k);
        if (label[start] >= 0 || !(c[start] > 1e-3)) {
          continue;
        }
        const int id = static_cast<int>(piece_volume.size());
        piece_volume.push_back(0.0);
        label[start] = id;
        stack.assign(1, Eigen::Vector3i(i, j, k));
        while (!stack.empty()) {
          const Eigen::Vector3i p = stack.back();
          stack.pop_back();
          const std::size_t n = grid.cell_index(p.x(), p.y(), p.z());
          const double v = c[n] * grid.open_volume_fraction[n] * grid.cell_volume();
          piece_volume[static_cast<std::size_t>(id)] += v;
          total += v;
          for (int d = 0; d < 3; ++d) {
            for (const int side : {-1, 1}) {
              Eigen::Vector3i q = p;
              q[d] += side;
              if ((q.array() < 0).any() || (q.array() >= grid.cells.array()).any()) {
                continue;
              }
              const std::size_t m = grid.cell_index(q.x(), q.y(), q.z());
              if (label[m] < 0 && c[m] > 1e-3) {
                label[m] = id;
                stack.push_back(q);
              }
            }
          }
        }
      }
    }
  }
  double small = 0.0;
  for (const double v : piece_volume) {
    if (v < 0.01 * total) {
      small += v;
    }
  }
  return total > 0.0 ? small / total : 0.0;
}

TEST(SpicesatZeroG, BothEndsRelaxationIsRobust) {
  const double spacing = env_or("ST_SPICESAT_SPACING", 6e-3);
  const double end_time = env_or("ST_SPICESAT_END", 20.0);
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.1295;
  spec.axis = mesher::TankAxis::x;
  const mesher::Tank tank(spec);
  const mesher::CutCellGrid grid = mesher::build_cut_cell_grid(tank, spacing);
  Fluids fluids; // water and air at 20 C
  fluids.surface_tension = 0.0728;
  fluids.contact_angle = 40.0 * 3.14159265358979323846 / 180.0;
  FlowSolver solver(grid, fluids, SolverOptions{});
  FluidState state = solver.make_state(
      mesher::initial_liquid_fraction(tank, grid, mesher::both_ends_liquid(tank, 0.7)));
  const double volume0 = solver.liquid_volume(state);
  const FrameMotion zero_g;
  const auto start = std::chrono::steady_clock::now();
  double peak = 0.0, volume_drift = 0.0, tail_sum = 0.0;
  int steps = 0, tail_steps = 0;
  double next_print = 0.0;
  std::array<int, 5> limit_count{};
  while (state.time < end_time * (1.0 - 1e-12)) {
    const StepReport report = solver.step(state, zero_g, end_time - state.time);
    ++steps;
    ++limit_count[static_cast<std::size_t>(report.active_limit)];
    peak = std::max(peak, report.kinetic_energy);
    volume_drift = std::max(volume_drift, std::abs(report.liquid_volume / volume0 - 1.0));
    if (state.time > 0.8 * end_time) {
      tail_sum += report.kinetic_energy;
      ++tail_steps;
    }
    if (state.time >= next_print) {
      std::printf("  t = %6.3f s  dt = %.3e s (%s)  KE = %.3e J  max|u| = %.3e m/s  wall %.0f s\n",
                  state.time, report.dt, to_string(report.active_limit), report.kinetic_energy,
                  report.max_velocity,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      std::fflush(stdout);
      next_print += 0.05 * end_time;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double tail = tail_sum / std::max(tail_steps, 1);
  const double flotsam = flotsam_fraction(grid, state.volume_fraction);
  std::printf("SPICEsat zero g, both ends 70 %%, 40 deg, h = %.1f mm (grid %dx%dx%d): %d steps to "
              "t = %.2f s in %.0f s wall (capillary limit %d steps, advective %d, viscous %d)\n",
              1e3 * spacing, grid.cells.x(), grid.cells.y(), grid.cells.z(), steps, state.time,
              wall, limit_count[static_cast<std::size_t>(TimeStepLimit::capillary)],
              limit_count[static_cast<std::size_t>(TimeStepLimit::advective)],
              limit_count[static_cast<std::size_t>(TimeStepLimit::viscous)]);
  std::printf("  liquid volume drift measured %.2e, tolerance 1e-12\n", volume_drift);
  std::printf("  kinetic energy: peak %.3e J, mean over the last fifth %.3e J: ratio measured "
              "%.3e, tolerance 0.5\n",
              peak, tail, tail / peak);
  std::printf("  flotsam (pieces < 1 %% of the liquid) measured %.2e of the liquid, tolerance "
              "1e-3\n",
              flotsam);
  EXPECT_LT(volume_drift, 1e-12);
  EXPECT_LT(tail, 0.5 * peak);
  EXPECT_LT(flotsam, 1e-3);
}

} // namespace
} // namespace sloshkit::vof
