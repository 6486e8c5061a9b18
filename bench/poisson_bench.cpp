// Pressure Poisson solver comparison on the SPICEsat tank (docs/pressure_poisson.md).
// Problem: the torispherical tank (axis z) at 3 mm (30 x 30 x 54) and 1.5 mm (60 x 60 x 108) cells,
// 70 % water (rho 998.2) below a flat interface normal to y, air (rho 1.204) above: beta jumps by
// 829x. Right-hand side: the projection of a lateral 9.81 m/s^2 acceleration (rhs_c = g h^2 (a_up -
// a_low) over the x faces) plus 1 % random noise. A "step" moves the interface by 0.05 mm (new
// beta, set_face_coefficients) and changes the noise; the solve starts from the previous pressure.
// Usage: poisson_bench [spacings in mm, e.g. 3,1.5] [thread counts, e.g. 1,2] [steps] [name filter]

#include "poisson_test_domains.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

using sloshkit::mesher::CutCellGrid;
using sloshkit::vof::PoissonMethod;
using sloshkit::vof::PoissonOptions;
using sloshkit::vof::PressurePoissonSolver;

namespace {

std::vector<double> parse_list(const char* text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    values.push_back(std::stod(item));
  }
  return values;
}

std::vector<double> lateral_rhs(const CutCellGrid& grid, unsigned seed) {
  const double g = 9.81;
  const double h = grid.spacing;
  std::vector<double> rhs = sloshkit::test::random_rhs(grid, seed, 0.01 * g * h * h);
  const auto& ax = grid.open_area_fraction[0];
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        rhs[c] +=
            g * h * h * (ax[grid.face_index(0, i + 1, j, k)] - ax[grid.face_index(0, i, j, k)]);
      }
    }
  }
  return rhs;
}

struct Variant {
  std::string name;
  PoissonOptions options;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void run(const CutCellGrid& grid, const Variant& variant, int threads, int steps) {
  omp_set_num_threads(threads);
  const double bottom = grid.origin.y() + (grid.cells.y() * grid.spacing - 0.09) * 0.5;
  const double level0 = bottom + 0.0590387; // 70 % fill, docs/benchmarks.md sec. 6
  const auto start = std::chrono::steady_clock::now();
  PressurePoissonSolver solver(grid, variant.options);
  const double analysis = seconds_since(start);
  std::vector<double> pressure;
  double setup_sum = 0.0;
  double warm_time = 0.0;
  double warm_min = 1e30;
  double warm_cpu = 0.0;
  double worst_relative = 0.0;
  int warm_iterations = 0;
  int cold_iterations = 0;
  double cold_time = 0.0;
  try {
    for (int step = 0; step <= steps; ++step) {
      solver.set_face_coefficients(
          sloshkit::test::layered_face_beta(grid, 1, level0 + 5e-5 * step, 998.2, 1.204));
      const std::vector<double> rhs = lateral_rhs(grid, 17u + static_cast<unsigned>(step));
      const std::clock_t cpu_start = std::clock();
      const sloshkit::vof::PoissonReport report = solver.solve(rhs, pressure);
      const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      worst_relative = std::max(worst_relative, report.final_residual / report.rhs_norm);
      if (step == 0) {
        cold_iterations = report.iterations;
        cold_time = report.solve_seconds;
      } else {
        setup_sum += report.setup_seconds;
        warm_iterations += report.iterations;
        warm_time += report.solve_seconds;
        warm_min = std::min(warm_min, report.solve_seconds);
        warm_cpu += cpu;
      }
    }
  } catch (const sloshkit::vof::PoissonSolverError& error) {
    std::printf("| %-26s | %d | FAILED: %s |\n", variant.name.c_str(), threads, error.what());
    return;
  }
  std::printf("| %-26s | %d | %8.1f | %7.2f | %5d | %8.2f | %6.1f | %8.2f | %8.2f | %8.2f | "
              "%8.1e | %d |\n",
              variant.name.c_str(), threads, 1e3 * analysis, 1e3 * setup_sum / steps,
              cold_iterations, 1e3 * cold_time, static_cast<double>(warm_iterations) / steps,
              1e3 * warm_time / steps, 1e3 * warm_min, 1e3 * warm_cpu / steps, worst_relative,
              solver.multigrid_levels());
}

} // namespace

int main(int argc, char** argv) {
  const std::vector<double> spacings_mm =
      argc > 1 ? parse_list(argv[1]) : std::vector<double>{3, 1.5};
  const std::vector<double> thread_counts =
      argc > 2 ? parse_list(argv[2]) : std::vector<double>{1, 2};
  const int steps = argc > 3 ? std::stoi(argv[3]) : 10;
  const std::string filter = argc > 4 ? argv[4] : "";

  std::vector<Variant> variants;
  auto add_multigrid = [&variants](bool single, double scale, int sweeps, int coarsest = 60) {
    Variant v;
    v.options.coarse_correction_scale = scale;
    v.options.smoothing_sweeps = sweeps;
    v.options.single_precision_multigrid = single;
    v.options.coarsest_max_unknowns = coarsest;
    std::ostringstream name;
    name << "MG-CG " << (single ? "float" : "double") << " s=" << scale << " nu=" << sweeps;
    if (coarsest != 60) {
      name << " coarsest " << coarsest;
    }
    v.name = name.str();
    variants.push_back(v);
  };
  for (const double scale : {1.0, 1.6, 1.8, 1.9}) {
    for (const int sweeps : {1, 2, 3}) {
      add_multigrid(true, scale, sweeps);
    }
  }
  add_multigrid(false, 1.9, 2);
  for (const int coarsest : {20, 150, 300}) {
    add_multigrid(true, 1.9, 2, coarsest);
  }
  Variant jacobi;
  jacobi.name = "Jacobi-CG (Eigen)";
  jacobi.options.method = PoissonMethod::jacobi_cg;
  jacobi.options.max_iterations = 20000;
  variants.push_back(jacobi);
  Variant ic;
  ic.name = "IC(0)-CG (Eigen)";
  ic.options.method = PoissonMethod::incomplete_cholesky_cg;
  ic.options.max_iterations = 20000;
  variants.push_back(ic);
  Variant direct;
  direct.name = "CHOLMOD supernodal";
  direct.options.method = PoissonMethod::cholmod_direct;
  variants.push_back(direct);

  for (const double spacing_mm : spacings_mm) {
    const CutCellGrid grid = sloshkit::test::make_spicesat_tank_grid(1e-3 * spacing_mm);
    const PressurePoissonSolver probe(grid);
    std::printf("\nSPICEsat tank, %.2f mm cells, grid %d x %d x %d, %zu unknowns, density ratio "
                "829, tolerance 1e-10, %d warm steps\n",
                spacing_mm, grid.cells.x(), grid.cells.y(), grid.cells.z(), probe.unknown_count(),
                steps);
    std::printf("| method | threads | analysis ms | setup ms/step | cold its | cold ms | warm its "
                "| warm ms (mean) | warm ms (min) | warm CPU ms | worst rel. residual | MG levels "
                "|\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Variant& variant : variants) {
      if (variant.name.find(filter) == std::string::npos) {
        continue;
      }
      for (const double threads : thread_counts) {
        run(grid, variant, static_cast<int>(threads), steps);
      }
    }
  }
  return 0;
}
