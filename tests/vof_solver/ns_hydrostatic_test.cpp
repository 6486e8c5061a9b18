// Hydrostatics: a partly filled tank at rest under 9.81 m/s^2 stays at rest and the
// wall force equals the weight of the fluid (liquid plus gas).
// Balanced force: rho_f g on each face beside (1/rho_f) grad p with the same rho_f, so the discrete
// hydrostatic pressure is an exact equilibrium; the warm-started pressure solve keeps it.

#include "ns_test_grids.hpp"

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace sloshkit::vof {
namespace {

struct RestResult {
  double max_velocity = 0.0;
  double force_error = 0.0;    // |F_wall - W| / |W|
  double momentum_error = 0.0; // |F_momentum_balance - W| / |W|
  int steps = 0;
};

RestResult run_at_rest(const mesher::CutCellGrid& grid, double interface_height, int steps) {
  FlowSolver solver(grid, Fluids{}, test::test_options());
  FluidState state = solver.make_state(test::liquid_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return x.z() - interface_height; }));
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  const Eigen::Vector3d weight = solver.fluid_mass(state) * frame.gravity;
  RestResult result;
  for (int n = 0; n < steps; ++n) {
    const StepReport report = solver.step(state, frame, 0.01);
    result.max_velocity = std::max(result.max_velocity, report.max_velocity);
    result.force_error =
        std::max(result.force_error, (report.wall_loads.force - weight).norm() / weight.norm());
    result.momentum_error = std::max(
        result.momentum_error, (report.momentum_balance_force - weight).norm() / weight.norm());
  }
  result.steps = steps;
  return result;
}

void expect_rest(const RestResult& r, const char* name) {
  std::printf("%s: max|u| over %d steps measured %.3e m/s, tolerance 1e-8\n", name, r.steps,
              r.max_velocity);
  std::printf("%s: wall force vs weight measured %.3e relative, tolerance 1e-6\n", name,
              r.force_error);
  std::printf("%s: momentum-balance force vs weight measured %.3e relative, tolerance 1e-6\n", name,
              r.momentum_error);
  EXPECT_LT(r.max_velocity, 1e-8);
  EXPECT_LT(r.force_error, 1e-6);
  EXPECT_LT(r.momentum_error, 1e-6);
}

TEST(NsHydrostatic, BoxStaysAtRestAndCarriesTheWeight) {
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(6, 6, 10), 0.005);
  expect_rest(run_at_rest(grid, 0.0213, 1000), "box 6x6x10");
}

TEST(NsHydrostatic, UprightCylinderStaysAtRestAndCarriesTheWeight) {
  const mesher::CutCellGrid grid = test::make_upright_cylinder_grid(0.045, 0.07, 6);
  expect_rest(run_at_rest(grid, 0.0401, 1000), "cylinder R=45mm, 6 cells/R");
}

TEST(NsHydrostatic, SpicesatTankStaysAtRestAndCarriesTheWeight) {
  // The SPICEsat tank (D = 90 mm, straight 129.5 mm, ASME F&D heads, axis x) from the mesher's
  // cut-cell builder at 6 mm cells, the interface on the grid plane 12 mm above the axis (about 70
  // % full). On a grid plane c is exactly 0 or 1 in every cell; an interface crossing curved cut
  // cells has c = liquid / open volume different from its interior neighbours at the same height,
  // and that layer has no exact discrete equilibrium (see docs/vof_solver.md).
  expect_rest(run_at_rest(test::make_spicesat_flow_grid(0.006), 0.012, 1000),
              "SPICEsat tank, 6 mm");
}

} // namespace
} // namespace sloshkit::vof
