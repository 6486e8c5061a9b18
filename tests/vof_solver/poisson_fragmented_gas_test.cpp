// Multigrid CG on the kind of system the CFD-in-the-loop run produces (docs/pressure_poisson.md,
// "Robustness in the coupled run"): the SPICEsat tank at 6 mm cells (the mesher's exact cut cells
// with the case files' tiny-cell closing at 0.01), 70 % water "both ends" with the gas in the
// middle, water/air 998/1.2 (ratio 832), the face density the mean of the two cells' VOF densities
// as in the flow solver. The gas is made hard for the aggregation hierarchy:
//  1. a wavy slab thinner than a cell (partly filled cells only, conductance jumps along the slab);
//  2. a thick slab plus sub-cell to two-cell bubbles scattered through the liquid;
//  3. a spray: 30 % of the cells of the middle third pure gas at random (strongly coupled gas
//     clusters that cut across the 2x2x2 aggregates).
// Right-hand side: random, of the size of the incremental projection system that failed in the
// coupled run (||rhs|| ~ 1e-7 m^3/s^2). Multigrid CG (default options, no fallback) must reach the
// 1e-10 relative residual within the stated iteration bound and agree with CHOLMOD to 1e-8.

#include "poisson_test_domains.hpp"
#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

using sloshkit::mesher::CutCellGrid;
using sloshkit::vof::PoissonMethod;
using sloshkit::vof::PoissonOptions;
using sloshkit::vof::PoissonReport;
using sloshkit::vof::PressurePoissonSolver;

constexpr double water_density = 998.0;
constexpr double air_density = 1.2;
constexpr double spacing = 0.006;

/// Liquid fraction per cell by 4^3 sub-samples of `liquid`.
template <class Inside>
std::vector<double> sampled_fraction(const CutCellGrid& grid, Inside liquid) {
  std::vector<double> c(grid.cell_count(), 0.0);
  constexpr int samples = 4;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        int inside = 0;
        for (int a = 0; a < samples; ++a) {
          for (int b = 0; b < samples; ++b) {
            for (int e = 0; e < samples; ++e) {
              const Eigen::Vector3d offset((a + 0.5) / samples, (b + 0.5) / samples,
                                           (e + 0.5) / samples);
              inside += liquid(Eigen::Vector3d(grid.cell_centre(i, j, k) +
                                               grid.spacing * (offset.array() - 0.5).matrix()))
                            ? 1
                            : 0;
            }
          }
        }
        c[grid.cell_index(i, j, k)] = inside / double(samples * samples * samples);
      }
    }
  }
  return c;
}

/// beta_f = 1 / (rho_g + (rho_l - rho_g) (c_L + c_R) / 2), as in the flow solver.
std::array<std::vector<double>, 3> face_beta(const CutCellGrid& grid,
                                             const std::vector<double>& c) {
  std::array<std::vector<double>, 3> beta;
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3i extent = grid.face_extent(d);
    auto& values = beta[static_cast<std::size_t>(d)];
    values.assign(grid.face_count(d), 1.0 / air_density);
    for (int k = 0; k < extent.z(); ++k) {
      for (int j = 0; j < extent.y(); ++j) {
        for (int i = 0; i < extent.x(); ++i) {
          const Eigen::Vector3i right(i, j, k);
          const Eigen::Vector3i left = right - Eigen::Vector3i::Unit(d);
          if (left[d] < 0 || right[d] >= grid.cells[d]) {
            continue;
          }
          const double mean = 0.5 * (c[grid.cell_index(left.x(), left.y(), left.z())] +
                                     c[grid.cell_index(i, j, k)]);
          values[grid.face_index(d, i, j, k)] =
              1.0 / (air_density + (water_density - air_density) * mean);
        }
      }
    }
  }
  return beta;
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

void expect_multigrid_converges(const char* name, const CutCellGrid& grid,
                                const std::vector<double>& c, int iteration_bound) {
  const auto beta = face_beta(grid, c);
  const std::vector<double> rhs = sloshkit::test::random_rhs(grid, 7u, 1e-9);

  PoissonOptions direct_options;
  direct_options.method = PoissonMethod::cholmod_direct;
  PressurePoissonSolver direct(grid, direct_options);
  direct.set_face_coefficients(beta);
  std::vector<double> reference;
  direct.solve(rhs, reference);

  PoissonOptions options;
  options.direct_fallback = false; // the multigrid path alone
  PressurePoissonSolver solver(grid, options);
  solver.set_face_coefficients(beta);
  std::vector<double> pressure;
  const PoissonReport report = solver.solve(rhs, pressure);
  const double residual = report.final_residual / report.rhs_norm;
  const double difference = relative_difference(pressure, reference);
  std::printf("%s (%zu unknowns, ||rhs|| %.2e): measured %d iterations, tolerance %d; relative "
              "residual %.2e, tolerance 1e-10; |p - p_CHOLMOD| / |p_CHOLMOD| %.2e, tolerance "
              "1e-8\n",
              name, solver.unknown_count(), report.rhs_norm, report.iterations, iteration_bound,
              residual, difference);
  EXPECT_TRUE(report.converged);
  EXPECT_FALSE(report.direct_fallback);
  EXPECT_LE(residual, 1e-10);
  EXPECT_LE(report.iterations, iteration_bound);
  EXPECT_LE(difference, 1e-8);
}

CutCellGrid case_grid() {
  CutCellGrid grid = sloshkit::test::make_spicesat_tank_grid(spacing);
  sloshkit::mesher::close_small_cells(grid, 0.01);
  return grid;
}

} // namespace

TEST(PoissonFragmentedGas, ThinWavySlabBetweenBothEnds) {
  const CutCellGrid grid = case_grid();
  // Half thickness 0.3 h: no cell is pure gas; the slab's mid-plane waves by 1.5 cells.
  const auto c = sampled_fraction(grid, [](const Eigen::Vector3d& x) {
    const double mid = 0.009 * std::sin(70.0 * x.x()) * std::cos(90.0 * x.y());
    return std::abs(x.z() - mid) >= 0.3 * spacing;
  });
  expect_multigrid_converges("thin wavy slab", grid, c, 25);
}

TEST(PoissonFragmentedGas, SlabAndScatteredBubbles) {
  const CutCellGrid grid = case_grid();
  std::mt19937_64 engine(3u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<Eigen::Vector4d> bubbles; // centre, radius 0.2 h to 2.2 h
  for (int b = 0; b < 40; ++b) {
    bubbles.emplace_back(0.08 * uniform(engine) - 0.04, 0.08 * uniform(engine) - 0.04,
                         0.2 * uniform(engine) - 0.1, spacing * (0.2 + 2.0 * uniform(engine)));
  }
  const auto c = sampled_fraction(grid, [&](const Eigen::Vector3d& x) {
    if (std::abs(x.z()) < 0.6 * spacing) {
      return false;
    }
    for (const Eigen::Vector4d& b : bubbles) {
      if ((x - b.head<3>()).norm() < b[3]) {
        return false;
      }
    }
    return true;
  });
  expect_multigrid_converges("slab and 40 bubbles", grid, c, 25);
}

TEST(PoissonFragmentedGas, SprayOfSingleCellGasPockets) {
  const CutCellGrid grid = case_grid();
  std::vector<double> c(grid.cell_count(), 1.0);
  std::mt19937_64 engine(5u);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const double z = grid.cell_centre(i, j, k).z();
        const double draw = uniform(engine);
        if (std::abs(z) < 0.035 && draw < 0.3) {
          c[grid.cell_index(i, j, k)] = 0.0;
        }
      }
    }
  }
  expect_multigrid_converges("spray", grid, c, 120);
}
