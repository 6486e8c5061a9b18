// Water/air (density ratio 829) in the SPICEsat tank, 70 % fill, interface normal to y.
// 1. Hydrostatics: the projection of u* = dt g (g = -9.81 m/s^2 along y) has the exact discrete
//    solution p_{j+1} - p_j = -rho_face g h (beta (p_nb - p_c) / h = g on every y face, p constant
//    in x and z): the solver must reproduce it to 1e-8 of its range, at a relative residual of
//    1e-10 within the 200-iteration cap.
// 2. A random right-hand side: multigrid-preconditioned CG against CHOLMOD (direct) to 1e-8, and
//    the Eigen CG alternatives against the same reference.
// Default suite: 3 mm cells (30 x 30 x 54). Built a second time with SLOSHKIT_POISSON_LONG for the
// `long` suite: 1.5 mm cells (60 x 60 x 108), multigrid against CHOLMOD only.

#include "poisson_test_domains.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using sloshkit::mesher::CutCellGrid;
using sloshkit::vof::PoissonMethod;
using sloshkit::vof::PoissonOptions;
using sloshkit::vof::PoissonReport;
using sloshkit::vof::PressurePoissonSolver;

#ifdef SLOSHKIT_POISSON_LONG
#define POISSON_SUITE PoissonDensityRatioLong
constexpr double spacing = 0.0015;
#else
#define POISSON_SUITE PoissonDensityRatio
constexpr double spacing = 0.003;
#endif

constexpr double water_density = 998.2;
constexpr double air_density = 1.204;

double level_for_70_percent(const CutCellGrid& grid) {
  const double bottom = grid.origin.y() + 0.5 * (grid.cells.y() * grid.spacing - 0.09);
  return bottom + 0.0590387; // docs/benchmarks.md sec. 6
}

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double difference = 0.0;
  double norm = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    difference += (a[c] - b[c]) * (a[c] - b[c]);
    norm += b[c] * b[c];
  }
  return std::sqrt(difference / norm);
}

} // namespace

TEST(POISSON_SUITE, HydrostaticTwoLayerPressureIsExact) {
  const CutCellGrid grid = sloshkit::test::make_spicesat_tank_grid(spacing);
  const double level = level_for_70_percent(grid);
  const auto beta = sloshkit::test::layered_face_beta(grid, 1, level, water_density, air_density);
  const double g = 9.81;
  const double h = grid.spacing;
  const auto& ay = grid.open_area_fraction[1];
  std::vector<double> rhs(grid.cell_count(), 0.0);
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        // A face counts only between two open cells (the solver's rule for the sampled slivers).
        const std::size_t c = grid.cell_index(i, j, k);
        if (grid.open_volume_fraction[c] == 0.0) {
          continue;
        }
        const bool up_open =
            j + 1 < grid.cells.y() && grid.open_volume_fraction[grid.cell_index(i, j + 1, k)] > 0.0;
        const bool down_open =
            j > 0 && grid.open_volume_fraction[grid.cell_index(i, j - 1, k)] > 0.0;
        const double a_up = up_open ? ay[grid.face_index(1, i, j + 1, k)] : 0.0;
        const double a_down = down_open ? ay[grid.face_index(1, i, j, k)] : 0.0;
        rhs[c] = -g * h * h * (a_up - a_down);
      }
    }
  }
  // Exact discrete hydrostatic pressure per layer j (beta depends on j only).
  std::vector<double> layer(static_cast<std::size_t>(grid.cells.y()), 0.0);
  for (int j = 1; j < grid.cells.y(); ++j) {
    const double beta_face = beta[1][grid.face_index(1, 0, j, 0)];
    layer[static_cast<std::size_t>(j)] = layer[static_cast<std::size_t>(j - 1)] - g * h / beta_face;
  }
  PressurePoissonSolver solver(grid);
  solver.set_face_coefficients(beta);
  std::vector<double> pressure;
  const PoissonReport report = solver.solve(rhs, pressure);
  // Gauge-free comparison: the pressure difference across every open face between two unknowns
  // (what the velocity correction uses), against its exact value.
  double worst = 0.0;
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const Eigen::Vector3i below = Eigen::Vector3i(i, j, k) - Eigen::Vector3i::Unit(d);
          if (below[d] < 0 ||
              grid.open_area_fraction[static_cast<std::size_t>(d)][grid.face_index(d, i, j, k)] ==
                  0.0) {
            continue;
          }
          const std::size_t c = grid.cell_index(i, j, k);
          const std::size_t b = grid.cell_index(below.x(), below.y(), below.z());
          if (grid.open_volume_fraction[c] == 0.0 || grid.open_volume_fraction[b] == 0.0) {
            continue;
          }
          const double exact_jump =
              layer[static_cast<std::size_t>(j)] - layer[static_cast<std::size_t>(below.y())];
          worst = std::max(worst, std::abs(pressure[c] - pressure[b] - exact_jump));
        }
      }
    }
  }
  const double range = std::abs(layer.back() - layer.front());
  std::printf("hydrostatic %dx%dx%d tank (%zu unknowns, %d regions), ratio %.0f: %d iterations "
              "(cap 200), relative residual %.2e (tolerance 1e-10), max face pressure-jump error "
              "%.3e of range %.1f Pa -> %.2e (tolerance 1e-8)\n",
              grid.cells.x(), grid.cells.y(), grid.cells.z(), solver.unknown_count(),
              solver.region_count(), water_density / air_density, report.iterations,
              report.final_residual / report.rhs_norm, worst, range, worst / range);
  EXPECT_TRUE(report.converged);
  EXPECT_LE(report.final_residual, 1e-10 * report.rhs_norm);
  EXPECT_LE(report.iterations, 200);
  EXPECT_LE(worst / range, 1e-8);
}

/// Solves one random right-hand side with CHOLMOD and with each method; all must agree to 1e-8.
void compare_with_cholmod(double cell_size, const std::vector<PoissonMethod>& methods) {
  const CutCellGrid grid = sloshkit::test::make_spicesat_tank_grid(cell_size);
  const auto beta = sloshkit::test::layered_face_beta(grid, 1, level_for_70_percent(grid),
                                                      water_density, air_density);
  const std::vector<double> rhs = sloshkit::test::random_rhs(grid, 11u, 1e-4);

  PoissonOptions direct_options;
  direct_options.method = PoissonMethod::cholmod_direct;
  PressurePoissonSolver direct(grid, direct_options);
  direct.set_face_coefficients(beta);
  std::vector<double> reference;
  const PoissonReport direct_report = direct.solve(rhs, reference);
  std::printf("%.1f mm, %zu unknowns: CHOLMOD relative residual %.2e, setup %.3f s, solve %.3f s\n",
              1e3 * cell_size, direct.unknown_count(),
              direct_report.final_residual / direct_report.rhs_norm, direct_report.setup_seconds,
              direct_report.solve_seconds);
  for (const PoissonMethod method : methods) {
    PoissonOptions options;
    options.method = method;
    options.max_iterations = method == PoissonMethod::multigrid_cg ? 200 : 5000;
    PressurePoissonSolver solver(grid, options);
    solver.set_face_coefficients(beta);
    std::vector<double> pressure;
    const PoissonReport report = solver.solve(rhs, pressure);
    const double difference = relative_difference(pressure, reference);
    std::printf("method %d: %d iterations, relative residual %.2e, |p - p_CHOLMOD| / |p_CHOLMOD| "
                "= %.2e (tolerance 1e-8)\n",
                static_cast<int>(method), report.iterations,
                report.final_residual / report.rhs_norm, difference);
    EXPECT_TRUE(report.converged);
    EXPECT_LE(difference, 1e-8);
  }
}

TEST(POISSON_SUITE, MultigridAgreesWithCholmod) {
  compare_with_cholmod(spacing, {PoissonMethod::multigrid_cg});
}

#ifndef SLOSHKIT_POISSON_LONG
// The multigrid preconditioner must not depend on where the 829:1 jump sits relative to the coarse
// aggregates: interfaces normal to x, y and z at 5 to 97 % fill, 4.5 mm tank, random rhs.
TEST(POISSON_SUITE, IterationCountIsRobustToTheInterfacePosition) {
  const CutCellGrid grid = sloshkit::test::make_spicesat_tank_grid(0.0045);
  PressurePoissonSolver solver(grid);
  int worst = 0;
  for (int up = 0; up < 3; ++up) {
    const double half_extent = up == 2 ? 0.08 : 0.045;
    for (const double fill : {0.05, 0.3, 0.5, 0.7, 0.97}) {
      solver.set_face_coefficients(sloshkit::test::layered_face_beta(
          grid, up, half_extent * (2.0 * fill - 1.0), water_density, air_density));
      std::vector<double> pressure;
      const PoissonReport report = solver.solve(sloshkit::test::random_rhs(grid, 5u), pressure);
      worst = std::max(worst, report.iterations);
    }
  }
  std::printf("15 interface positions: at most %d iterations to 1e-10, tolerance 15\n", worst);
  EXPECT_LE(worst, 15);
}

// The assembled-matrix alternatives on the 6 mm tank (their iteration counts make 3 mm slow).
TEST(POISSON_SUITE, EigenAlternativesAgreeWithCholmod) {
  compare_with_cholmod(0.006, {PoissonMethod::incomplete_cholesky_cg, PoissonMethod::jacobi_cg});
}
#endif
