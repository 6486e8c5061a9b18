// Diagnostic for the advective time-step limit (not a test): runs the vof_step_bench case (SPICEsat
// tank, 70 % water, 1-g lateral slosh) for a number of steps and prints the cells that set the
// per-sweep Courant bound max(Q_in, Q_out) / V_open (vof_advection.hpp), with their open-volume
// fraction and the apertures and velocities of their two faces along the sweep direction, and the
// bound an uncut grid would give (cfl h / max |u|).
// Usage: vof_step_bench_limits [spacing in mm, default 3] [simulated time in s, default 0.03]
//        [rows, default 10] [small_cell_merge_fraction, default the solver's]

#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"
#include "spicesat_bench_case.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

struct Row {
  double rate = 0.0; // max(Q_in, Q_out) / V_open per second
  int i = 0, j = 0, k = 0, d = 0;
  double open_fraction = 0.0, aperture_low = 0.0, aperture_high = 0.0;
  double u_low = 0.0, u_high = 0.0, c = 0.0;
  int members = 1;             // cells in the merged group (1: not merged)
  double group_fraction = 0.0; // V_G / h^3
};

} // namespace

int main(int argc, char** argv) {
  using namespace sloshkit;
  const double spacing_mm = argc > 1 ? std::atof(argv[1]) : 3.0;
  const double end_time = argc > 2 ? std::atof(argv[2]) : 0.03;
  const int rows = argc > 3 ? std::atoi(argv[3]) : 10;
  vof::SolverOptions options;
  if (argc > 4) {
    options.small_cell_merge_fraction = std::atof(argv[4]);
  }
  const mesher::CutCellGrid grid = sloshkit::bench::spicesat_bench_grid(1e-3 * spacing_mm);
  vof::FlowSolver solver(grid, vof::Fluids{}, options);
  vof::FluidState state = solver.make_state(sloshkit::bench::settled_fill(grid, 0.7));
  vof::FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  frame.origin_acceleration = Eigen::Vector3d(0.0, -9.81, 0.0);
  vof::StepReport report;
  int steps = 0;
  while (state.time < end_time) {
    report = solver.step(state, frame, 0.005);
    ++steps;
  }
  const double h = grid.spacing;
  std::vector<Row> all;
  double max_u = 0.0;
  for (const std::vector<double>& u : state.face_velocity) {
    for (double value : u) {
      max_u = std::max(max_u, std::abs(value));
    }
  }
  // The groups the solver forms this step (small cells merged along each sweep direction).
  vof::SweepMerging merging =
      vof::make_sweep_merging(grid, solver.options().small_cell_merge_fraction);
  std::vector<double> indicator = vof::cell_centred_indicator(state.volume_fraction);
  vof::update_sweep_merging(grid, indicator, merging);
  for (int d = 0; d < 3; ++d) {
    const auto ud = static_cast<std::size_t>(d);
    const std::vector<std::int32_t>& group_of_cell = merging.group_of_cell[ud];
    const std::size_t stride = d == 0   ? 1
                               : d == 1 ? static_cast<std::size_t>(grid.cells.x())
                                        : static_cast<std::size_t>(grid.cells.x()) *
                                              static_cast<std::size_t>(grid.cells.y());
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const std::size_t n = grid.cell_index(i, j, k);
          const double a_v = grid.open_volume_fraction[n];
          if (!(a_v > 0.0)) {
            continue;
          }
          Eigen::Vector3i up(i, j, k);
          up[d] += 1;
          std::size_t lo = grid.face_index(d, i, j, k);
          std::size_t hi = grid.face_index(d, up.x(), up.y(), up.z());
          double volume = a_v;
          int members = 1;
          if (!group_of_cell.empty() && group_of_cell[n] >= 0) {
            const vof::SweepMerging::Group& group =
                merging.groups[ud][static_cast<std::size_t>(group_of_cell[n])];
            if (group.first != n) {
              continue; // one row per group
            }
            lo = group.lower_face;
            hi = lo + static_cast<std::size_t>(group.count) * stride;
            volume = group.open_volume / grid.cell_volume();
            members = group.count;
          }
          const double q_lo = grid.open_area_fraction[ud][lo] * state.face_velocity[ud][lo];
          const double q_hi = grid.open_area_fraction[ud][hi] * state.face_velocity[ud][hi];
          const double q_in = std::max(q_lo, 0.0) + std::max(-q_hi, 0.0);
          const double q_out = std::max(-q_lo, 0.0) + std::max(q_hi, 0.0);
          Row row;
          row.rate = std::max(q_in, q_out) / (volume * h);
          row.members = members;
          row.group_fraction = volume;
          row.i = i;
          row.j = j;
          row.k = k;
          row.d = d;
          row.open_fraction = a_v;
          row.aperture_low = grid.open_area_fraction[ud][lo];
          row.aperture_high = grid.open_area_fraction[ud][hi];
          row.u_low = state.face_velocity[ud][lo];
          row.u_high = state.face_velocity[ud][hi];
          row.c = state.volume_fraction[n];
          all.push_back(row);
        }
      }
    }
  }
  std::sort(all.begin(), all.end(), [](const Row& a, const Row& b) { return a.rate > b.rate; });
  const double cfl = solver.options().advective_cfl;
  std::printf(
      "spacing %.2f mm after %d steps (t = %.4f s): dt %.4e s (%s), advective bound %.4e s, uncut "
      "bound cfl h / max|u| = %.4e s (max |u| %.4f m/s)\n",
      spacing_mm, steps, state.time, report.dt, vof::to_string(report.active_limit),
      cfl / all.front().rate, cfl * h / max_u, max_u);
  std::printf("rank,i,j,k,sweep,dt_bound_s,open_volume_fraction,members,group_volume_fraction,"
              "aperture_low,aperture_high,u_low_m_s,u_high_m_s,c\n");
  for (int r = 0; r < rows && r < static_cast<int>(all.size()); ++r) {
    const Row& row = all[static_cast<std::size_t>(r)];
    std::printf("%d,%d,%d,%d,%d,%.4e,%.4f,%d,%.4f,%.4f,%.4f,%+.4e,%+.4e,%.3f\n", r + 1, row.i,
                row.j, row.k, row.d, cfl / row.rate, row.open_fraction, row.members,
                row.group_fraction, row.aperture_low, row.aperture_high, row.u_low, row.u_high,
                row.c);
  }
  // The fastest faces: where max |u| (the uncut bound) comes from.
  struct Fast {
    double u;
    int d, i, j, k;
  };
  std::vector<Fast> fast;
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3i n = grid.face_extent(d);
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const double u =
              state.face_velocity[static_cast<std::size_t>(d)][grid.face_index(d, i, j, k)];
          if (u != 0.0) {
            fast.push_back({u, d, i, j, k});
          }
        }
      }
    }
  }
  std::sort(fast.begin(), fast.end(),
            [](const Fast& a, const Fast& b) { return std::abs(a.u) > std::abs(b.u); });
  std::printf("fastest faces: rank,d,i,j,k,u_m_s,aperture,open_fraction_left,open_fraction_right,"
              "c_left,c_right\n");
  for (int r = 0; r < rows && r < static_cast<int>(fast.size()); ++r) {
    const Fast& f = fast[static_cast<std::size_t>(r)];
    Eigen::Vector3i left(f.i, f.j, f.k);
    left[f.d] -= 1;
    const std::size_t nl = grid.cell_index(left.x(), left.y(), left.z());
    const std::size_t nr = grid.cell_index(f.i, f.j, f.k);
    std::printf(
        "%d,%d,%d,%d,%d,%+.4e,%.4f,%.4f,%.4f,%.3f,%.3f\n", r + 1, f.d, f.i, f.j, f.k, f.u,
        grid.open_area_fraction[static_cast<std::size_t>(f.d)][grid.face_index(f.d, f.i, f.j, f.k)],
        grid.open_volume_fraction[nl], grid.open_volume_fraction[nr], state.volume_fraction[nl],
        state.volume_fraction[nr]);
  }
  return 0;
}
