// Failure modes of the Poisson solver: a solve that misses the tolerance throws PoissonSolverError
// carrying the report (multigrid CG with the CHOLMOD fallback switched off), or, with the
// fallback on, is redone by CHOLMOD and flagged; wrong sizes and options throw
// std::invalid_argument, a non-finite rhs or coefficient (computed data gone wrong) throws
// PoissonSolverError, misuse std::logic_error.

#include "poisson_test_domains.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace {

using sloshkit::mesher::CutCellGrid;
using sloshkit::vof::PoissonMethod;
using sloshkit::vof::PoissonOptions;
using sloshkit::vof::PoissonSolverError;
using sloshkit::vof::PressurePoissonSolver;

std::array<std::vector<double>, 3> two_layer_beta(const CutCellGrid& grid) {
  return sloshkit::test::layered_face_beta(grid, 2, 0.5 * grid.cells.z() * grid.spacing, 998.2,
                                           1.204);
}

} // namespace

TEST(PoissonSolverError, IterationCapThrowsWithTheReport) {
  const CutCellGrid grid = sloshkit::mesher::make_box_grid({12, 12, 12}, 0.01);
  for (const PoissonMethod method : {PoissonMethod::multigrid_cg, PoissonMethod::jacobi_cg}) {
    PoissonOptions options;
    options.method = method;
    options.max_iterations = 2;
    options.direct_fallback = false;
    PressurePoissonSolver solver(grid, options);
    solver.set_face_coefficients(two_layer_beta(grid));
    std::vector<double> pressure;
    try {
      solver.solve(sloshkit::test::random_rhs(grid, 1u), pressure);
      ADD_FAILURE() << "a solve capped at 2 iterations must not converge to 1e-10";
    } catch (const PoissonSolverError& error) {
      const auto& report = error.report();
      std::printf("capped solve: '%s'; reported residual %.3e > %.3e\n", error.what(),
                  report.final_residual, 1e-10 * report.rhs_norm);
      EXPECT_FALSE(report.converged);
      EXPECT_GT(report.final_residual, 1e-10 * report.rhs_norm);
      EXPECT_GT(report.iterations, 0);
      EXPECT_LE(report.iterations, 6); // 2 per pass, at most 3 passes with refinement
    }
  }
}

// The second line of defence: multigrid CG capped at 2 iterations gives up, CHOLMOD solves the same
// system to the tolerance, the report says so; a second solve with the same coefficients reuses the
// factorisation, and without a fallback the multigrid path alone converges.
TEST(PoissonSolverError, CappedMultigridFallsBackToCholmodAndReportsIt) {
  const CutCellGrid grid = sloshkit::mesher::make_box_grid({12, 12, 12}, 0.01);
  PoissonOptions options;
  options.max_iterations = 2;
  PressurePoissonSolver solver(grid, options);
  solver.set_face_coefficients(two_layer_beta(grid));
  for (const unsigned seed : {1u, 2u}) {
    std::vector<double> pressure;
    const auto report = solver.solve(sloshkit::test::random_rhs(grid, seed), pressure);
    std::printf("capped multigrid, seed %u: fallback %d, multigrid residual %.3e, final relative "
                "residual %.3e (tolerance 1e-10)\n",
                seed, report.direct_fallback ? 1 : 0, report.multigrid_residual,
                report.final_residual / report.rhs_norm);
    EXPECT_TRUE(report.direct_fallback);
    EXPECT_TRUE(report.converged);
    EXPECT_GT(report.multigrid_residual, 1e-10 * report.rhs_norm);
    EXPECT_LE(report.final_residual, 1e-10 * report.rhs_norm);
  }
  PressurePoissonSolver uncapped(grid);
  uncapped.set_face_coefficients(two_layer_beta(grid));
  std::vector<double> pressure;
  const auto report = uncapped.solve(sloshkit::test::random_rhs(grid, 1u), pressure);
  EXPECT_FALSE(report.direct_fallback);
  EXPECT_TRUE(report.converged);
}

TEST(PoissonSolverError, RejectsBadInput) {
  const CutCellGrid grid = sloshkit::mesher::make_box_grid({6, 5, 4}, 0.01);
  PressurePoissonSolver solver(grid);
  std::vector<double> pressure;
  const std::vector<double> rhs(grid.cell_count(), 0.0);
  EXPECT_THROW(solver.solve(rhs, pressure), std::logic_error); // no coefficients yet

  auto beta = two_layer_beta(grid);
  beta[1].pop_back();
  EXPECT_THROW(solver.set_face_coefficients(beta), std::invalid_argument);
  beta = two_layer_beta(grid);
  // An open face with beta = 0 or NaN: computed data gone wrong, a failure, not bad input.
  beta[0][grid.face_index(0, 3, 2, 2)] = 0.0;
  EXPECT_THROW(solver.set_face_coefficients(beta), PoissonSolverError);
  beta[0][grid.face_index(0, 3, 2, 2)] = std::nan("");
  EXPECT_THROW(solver.set_face_coefficients(beta), PoissonSolverError);
  beta = two_layer_beta(grid);
  beta[0][grid.face_index(0, 0, 2, 2)] = -1.0; // a wall face: ignored
  EXPECT_NO_THROW(solver.set_face_coefficients(beta));

  EXPECT_THROW(solver.solve(std::vector<double>(3, 0.0), pressure), std::invalid_argument);
  std::vector<double> bad_guess(5, 0.0);
  EXPECT_THROW(solver.solve(rhs, bad_guess), std::invalid_argument);
  std::vector<double> nan_rhs = rhs;
  nan_rhs[7] = std::nan("");
  EXPECT_THROW(solver.solve(nan_rhs, pressure), PoissonSolverError);

  PoissonOptions options;
  options.relative_tolerance = 0.0;
  EXPECT_THROW(PressurePoissonSolver(grid, options), std::invalid_argument);
  options = PoissonOptions{};
  options.coarse_correction_scale = 2.0;
  EXPECT_THROW(PressurePoissonSolver(grid, options), std::invalid_argument);
}

TEST(PoissonSolverError, ZeroRightHandSideGivesZeroPressure) {
  const CutCellGrid grid = sloshkit::mesher::make_box_grid({6, 5, 4}, 0.01);
  PressurePoissonSolver solver(grid);
  solver.set_face_coefficients(two_layer_beta(grid));
  std::vector<double> pressure(grid.cell_count(), 3.0); // warm start that is a pure gauge offset
  const auto report = solver.solve(std::vector<double>(grid.cell_count(), 0.0), pressure);
  EXPECT_TRUE(report.converged);
  for (const double p : pressure) {
    EXPECT_EQ(p, 0.0);
  }
}

TEST(PoissonSolverError, GridWithoutOpenCellsSolvesTrivially) {
  CutCellGrid grid = sloshkit::mesher::make_box_grid({3, 3, 3}, 0.01);
  std::fill(grid.open_volume_fraction.begin(), grid.open_volume_fraction.end(), 0.0);
  PressurePoissonSolver solver(grid);
  EXPECT_EQ(solver.unknown_count(), 0u);
  EXPECT_EQ(solver.region_count(), 0);
  solver.set_face_coefficients(two_layer_beta(grid));
  std::vector<double> pressure;
  const auto report = solver.solve(sloshkit::test::random_rhs(grid, 2u), pressure);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(pressure, std::vector<double>(grid.cell_count(), 0.0));
}
