// Face-coefficient assembly, pressure solve and velocity correction; the equations are in
// projection.hpp.
//
// beta_f is 1 / (mean of the two cells' densities), not V_f / M_f: then a layered density gives a
// layered rho_f also in cut cells, and rho_f a_f stays a discrete gradient at rest. In uncut cells
// both are the same number.
//
// Incremental form: solve L dp = rhs - L p^n, p^{n+1} = p^n + dp. The solver tolerance then applies
// to the change of the pressure, not to the (large, nearly cancelling) hydrostatic part, so the
// divergence left behind is far below what a relative tolerance on the full system gives.

#include "projection.hpp"

#include "deterministic_sum.hpp"
#include "parallel_copy.hpp"

#include <cmath>

namespace sloshkit::vof::detail {

void compute_face_density_coefficients(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                       const Fluids& fluids, const std::vector<double>& c,
                                       FaceArray& beta) {
  const double density_jump = fluids.liquid_density - fluids.gas_density;
  for (int e = 0; e < 3; ++e) {
    std::vector<double>& out = beta[static_cast<std::size_t>(e)];
    out.resize(grid.face_count(e));
    for_each_face(
        grid, mac, e,
        [&](const OpenFace& face) {
          out[face.index] =
              1.0 / (fluids.gas_density + 0.5 * density_jump * (c[face.left] + c[face.right]));
        },
        [&](std::size_t f) { out[f] = 0.0; });
  }
}

ProjectionResult project_velocity(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                  PressurePoissonSolver& poisson, const FaceArray& beta, double dt,
                                  const std::vector<double>& pressure_step_start,
                                  FaceArray& velocity, std::vector<double>& pressure,
                                  ProjectionWork& work) {
  const double h = grid.spacing;
  poisson.set_face_coefficients(beta);

  // Right-hand side: the open-area weighted outflow of u* from every open cell.
  std::vector<double>& rhs = work.rhs;
  rhs.resize(grid.cell_count());
  const Eigen::Vector3i& cells = grid.cells;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[c] > 0.0)) {
          rhs[c] = 0.0;
          continue;
        }
        double outflow = 0.0;
        for (int d = 0; d < 3; ++d) {
          const auto ud = static_cast<std::size_t>(d);
          const Eigen::Vector3i up = Eigen::Vector3i(i, j, k) + Eigen::Vector3i::Unit(d);
          const std::size_t lower = grid.face_index(d, i, j, k);
          const std::size_t upper = grid.face_index(d, up.x(), up.y(), up.z());
          outflow += grid.open_area_fraction[ud][upper] * velocity[ud][upper] -
                     grid.open_area_fraction[ud][lower] * velocity[ud][lower];
        }
        rhs[c] = outflow * h * h / dt;
      }
    }
  }
  const double rhs_squared =
      blocked_sum(rhs.size(), [&](std::size_t c) { return rhs[c] * rhs[c]; });
  poisson.apply_operator(pressure_step_start, work.operator_result);
  const auto cell_count = static_cast<std::ptrdiff_t>(rhs.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t c = 0; c < cell_count; ++c) {
    rhs[static_cast<std::size_t>(c)] -= work.operator_result[static_cast<std::size_t>(c)];
  }

  ProjectionResult result;
  // The increment starts from 0 (filled here, not cleared: an empty guess would be regrown and
  // zero-filled on one thread every step).
  parallel_fill(work.increment, grid.cell_count(), 0.0);
  result.poisson = poisson.solve(rhs, work.increment);
  pressure.resize(grid.cell_count());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t m = 0; m < cell_count; ++m) {
    const auto c = static_cast<std::size_t>(m);
    pressure[c] = pressure_step_start[c] + work.increment[c];
  }
  result.relative_residual =
      rhs_squared > 0.0 ? result.poisson.final_residual / std::sqrt(rhs_squared) : 0.0;

  // Velocity correction with the same beta_f as the operator.
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    std::vector<double>& u = velocity[ue];
    const std::vector<double>& b = beta[ue];
    for_each_open_face(grid, mac, e, [&](const OpenFace& face) {
      u[face.index] -= dt * b[face.index] * (pressure[face.right] - pressure[face.left]) / h;
    });
  }
  return result;
}

} // namespace sloshkit::vof::detail
