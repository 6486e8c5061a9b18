// Conservation of liquid volume and the bounds of the volume fraction (docs/benchmarks.md 3.d).
// 1. Liquid volume under sloshing driven by a lateral acceleration, in an upright cylinder and in
//    the SPICEsat tank: the split VOF sweeps conserve the liquid to round-off when the face
//    velocity is discretely divergence free.
// 2. Density-ratio stress (830): a water blob thrown through air in a closed box under gravity
//    stays bounded, and the fluid's total momentum obeys
//      P(t) - P(0) = sum over steps of (F_body - F_wall) dt
//    (F_wall = the load on the walls) to 1e-10 relative: the consistent transport neither creates
//    nor loses momentum, and the wall loads account for every exchange with the walls.

#include "ns_test_grids.hpp"

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

/// Liquid below z = level, gravity -z and the tank accelerating at 2 m/s^2 along `lateral`, 2000
/// steps; prints and checks the largest relative change of the liquid volume.
void expect_volume_kept_under_lateral_slosh(const mesher::CutCellGrid& grid, double level,
                                            const Eigen::Vector3d& lateral, const char* label) {
  FlowSolver solver(grid, Fluids{}, test::test_options());
  FluidState state = solver.make_state(
      test::liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) { return x.z() - level; }));
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  frame.origin_acceleration = 2.0 * lateral; // the tank accelerates along `lateral`
  const double initial = solver.liquid_volume(state);
  double drift = 0.0;
  double max_velocity = 0.0;
  const int steps = 2000;
  for (int n = 0; n < steps; ++n) {
    const StepReport report = solver.step(state, frame, 0.005);
    drift = std::max(drift, std::abs(report.liquid_volume / initial - 1.0));
    max_velocity = std::max(max_velocity, report.max_velocity);
  }
  std::printf("%s: lateral slosh, %d steps to t = %.2f s (max |u| %.3f m/s): liquid volume drift "
              "measured %.3e relative, tolerance 1e-12\n",
              label, steps, state.time, max_velocity, drift);
  EXPECT_GT(max_velocity, 0.01); // it really sloshed
  EXPECT_LT(drift, 1e-12);
}

TEST(NsConservation, LiquidVolumeUnderLateralSlosh) {
  expect_volume_kept_under_lateral_slosh(test::make_upright_cylinder_grid(0.045, 0.07, 6), 0.04,
                                         Eigen::Vector3d::UnitX(), "cylinder, 6 cells/R");
}

TEST(NsConservation, LiquidVolumeUnderLateralSloshInTheSpicesatTank) {
  // The SPICEsat tank (axis x) at 6 mm cells, liquid below z = 14.4 mm (70 % of the cylinder's
  // cross-section), driven across its axis.
  expect_volume_kept_under_lateral_slosh(test::make_spicesat_flow_grid(0.006), 0.0144,
                                         Eigen::Vector3d::UnitY(), "SPICEsat tank, 6 mm");
}

TEST(NsConservation, DenseBlobThroughAirKeepsMomentumBalance) {
  const double h = 1e-3;
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(16, 16, 16), h);
  FlowSolver solver(grid, Fluids{}, test::test_options());
  const Eigen::Vector3d centre(0.006, 0.008, 0.010);
  FluidState state = solver.make_state(test::liquid_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return (x - centre).norm() - 0.004; }));
  // The blob moves at 1 m/s along x through air at rest (the first projection makes it solenoidal).
  const Eigen::Vector3i n = grid.face_extent(0);
  for (int k = 0; k < n.z(); ++k) {
    for (int j = 0; j < n.y(); ++j) {
      for (int i = 1; i < n.x() - 1; ++i) {
        const double c = 0.5 * (state.volume_fraction[grid.cell_index(i - 1, j, k)] +
                                state.volume_fraction[grid.cell_index(i, j, k)]);
        state.face_velocity[0][grid.face_index(0, i, j, k)] = c;
      }
    }
  }
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  const Eigen::Vector3d p0 = solver.fluid_momentum(state);
  // Energy bound: kinetic energy may not exceed its value after the impulsive start plus the work
  // of gravity since then. The split transport is not exactly energy conserving at the density
  // jump (measured growth about 0.1 %); an unstable or inconsistent transport grows by orders of
  // magnitude, which the 1 % bound catches.
  const Fluids fluids;
  auto potential_energy = [&](const FluidState& s) {
    double energy = 0.0;
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const double c = s.volume_fraction[grid.cell_index(i, j, k)];
          const double mass =
              (fluids.gas_density + (fluids.liquid_density - fluids.gas_density) * c) *
              grid.cell_volume();
          energy += mass * 9.81 * grid.cell_centre(i, j, k).z();
        }
      }
    }
    return energy;
  };
  double reference_energy = 0.0;
  double energy_excess = 0.0;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  double impulse_scale = p0.norm();
  double balance_mismatch = 0.0;
  double max_velocity = 0.0;
  const int steps = 300;
  for (int s = 0; s < steps; ++s) {
    const StepReport report = solver.step(state, frame, 1e-3);
    impulse += (report.body_force - report.wall_loads.force) * report.dt;
    impulse_scale += report.body_force.norm() * report.dt;
    balance_mismatch = std::max(balance_mismatch,
                                (report.momentum_balance_force - report.wall_loads.force).norm() /
                                    report.body_force.norm());
    max_velocity = std::max(max_velocity, report.max_velocity);
    const double total_energy = report.kinetic_energy + potential_energy(state);
    if (s == 0) {
      reference_energy = total_energy;
    }
    energy_excess = std::max(energy_excess, total_energy / reference_energy - 1.0);
  }
  const Eigen::Vector3d p1 = solver.fluid_momentum(state);
  const double error = (p1 - p0 - impulse).norm() / impulse_scale;
  double cmin = 1.0;
  double cmax = 0.0;
  for (double c : state.volume_fraction) {
    cmin = std::min(cmin, c);
    cmax = std::max(cmax, c);
  }
  std::printf("dense blob, %d steps to t = %.3f s: momentum balance error measured %.3e relative, "
              "tolerance 1e-10\n",
              steps, state.time, error);
  std::printf("dense blob: wall-load vs momentum-balance force measured %.3e of the weight, "
              "tolerance 1e-10\n",
              balance_mismatch);
  std::printf("dense blob: energy growth over its post-start value measured %.3e, tolerance 1e-2 "
              "(max |u| %.2f m/s); c in [%.3e, 1 + %.3e], tolerance 1e-12\n",
              energy_excess, max_velocity, cmin, cmax - 1.0);
  EXPECT_LT(error, 1e-10);
  EXPECT_LT(balance_mismatch, 1e-10);
  EXPECT_LT(energy_excess, 1e-2);
  EXPECT_GT(cmin, -1e-12);
  EXPECT_LT(cmax, 1.0 + 1e-12);
}

} // namespace
} // namespace sloshkit::vof
