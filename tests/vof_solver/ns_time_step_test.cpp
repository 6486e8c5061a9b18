// The viscous and capillary time-step limits against their closed forms (time_step_control.cpp).
// A closed box full of water at rest: every face carries M_f = rho h^3, and the diagonal of the
// explicit viscous operator is D_f = (2 mu + 2 mu + the four edge viscosities) h / M_f, an edge
// counting 0 at a free-slip wall and 2 at a no-slip wall. So the largest D_f is 8 mu / (rho h^2)
// with free slip (interior faces) and 10 mu / (rho h^2) with no slip (faces along the box edges,
// two wall edges and two open ones: 4 + 2 + 1 + 2 + 1), and dt_viscous = safety / (2 max D_f).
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

TEST(NsTimeStep, ViscousLimitIsTheOperatorDiagonalBound) {
  Fluids fluids;
  fluids.liquid_viscosity = 0.05; // so the viscous limit is the active one
  const double h = 0.002;
  const double safety = SolverOptions{}.viscous_safety;
  const double rate_unit = fluids.liquid_viscosity / (fluids.liquid_density * h * h);
  for (const WallCondition wall : {WallCondition::free_slip, WallCondition::no_slip}) {
    const StepReport report = first_step_of_full_box(wall, fluids);
    const double largest_diagonal = (wall == WallCondition::free_slip ? 8.0 : 10.0) * rate_unit;
    const double expected = safety / (2.0 * largest_diagonal);
    const double error = std::abs(limit(report, TimeStepLimit::viscous) / expected - 1.0);
    std::printf("%s: viscous dt %.9e s vs safety / (2 max D) = %.9e s: relative error measured "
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
