// The viscous and capillary time-step limits against their closed forms (time_step_control.cpp).
// A closed box full of water at rest: every face carries M_f = rho h^3, so the scaled row sum of
// the explicit viscous operator (viscous_stress.hpp) is R_f = sum_j |C_fj| / (rho h^3). An
// interior face, all of whose neighbours are open, has C_ff = -8 mu h (2 mu + 2 mu and four edges)
// and sixteen neighbours: two normal ones of 2 mu h, four tangential ones of mu h and the eight
// cross-face velocities of the four edge stresses, mu h each: R_f = 24 mu / (rho h^2), with either
// wall condition (a face on a wall loses neighbours: 20 mu / (rho h^2) at most with no slip). So
// dt_viscous = safety 2 / (24 mu / (rho h^2)). 24 mu / (rho h^2) is also the exact spectral radius
// of the uniform-grid operator (the checkerboard gradient mode: 2 mu lap grad phi, lap -> -12/h^2).
// The capillary bound is sqrt((rho_l + rho_g) h^3 / (2 pi sigma)) (Brackbill et al. 1992).

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

StepReport first_step_of_full_box(WallCondition wall, const Fluids& fluids) {
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(6, 5, 7), 0.002);
  SolverOptions options;
  options.wall = wall;
  FlowSolver solver(grid, fluids, options);
  FluidState state = solver.make_state(std::vector<double>(grid.cell_count(), 1.0));
  return solver.step(state, FrameMotion{}, 1.0);
}

double limit(const StepReport& report, TimeStepLimit which) {
  return report.limit_dt[static_cast<std::size_t>(which)];
}

TEST(NsTimeStep, ViscousLimitIsTheScaledRowSumBound) {
  Fluids fluids;
  fluids.liquid_viscosity = 0.05; // so the viscous limit is the active one
  const double h = 0.002;
  const double safety = SolverOptions{}.viscous_safety;
  const double rate_unit = fluids.liquid_viscosity / (fluids.liquid_density * h * h);
  for (const WallCondition wall : {WallCondition::free_slip, WallCondition::no_slip}) {
    const StepReport report = first_step_of_full_box(wall, fluids);
    const double largest_row_sum = 24.0 * rate_unit;
    const double expected = safety * 2.0 / largest_row_sum;
    const double error = std::abs(limit(report, TimeStepLimit::viscous) / expected - 1.0);
    std::printf("%s: viscous dt %.9e s vs safety 2 / max R = %.9e s: relative error measured "
                "%.2e, tolerance 1e-12\n",
                wall == WallCondition::free_slip ? "free slip" : "no slip",
                limit(report, TimeStepLimit::viscous), expected, error);
    EXPECT_LT(error, 1e-12);
    EXPECT_EQ(report.active_limit, TimeStepLimit::viscous);
    EXPECT_DOUBLE_EQ(report.dt, limit(report, TimeStepLimit::viscous));
  }
}

TEST(NsTimeStep, CapillaryLimitIsBrackbillsBound) {
  Fluids fluids;
  fluids.surface_tension = 0.0728;
  const double h = 0.002;
  const StepReport report = first_step_of_full_box(WallCondition::no_slip, fluids);
  const double expected = std::sqrt((fluids.liquid_density + fluids.gas_density) * h * h * h /
                                    (2.0 * 3.14159265358979323846 * fluids.surface_tension));
  const double error = std::abs(limit(report, TimeStepLimit::capillary) / expected - 1.0);
  std::printf("capillary dt %.9e s vs sqrt((rho_l + rho_g) h^3 / (2 pi sigma)) = %.9e s: "
              "relative error measured %.2e, tolerance 1e-12\n",
              limit(report, TimeStepLimit::capillary), expected, error);
  EXPECT_LT(error, 1e-12);
}

} // namespace
} // namespace sloshkit::vof
