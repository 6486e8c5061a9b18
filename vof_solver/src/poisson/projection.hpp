#pragma once
// Pressure projection of the flow step (internal). With the face coefficients
//   beta_f = 1 / rho_f,   rho_f = rho_g + (rho_l - rho_g) (c_L + c_R) / 2    (c = c^{n+1})
//   sum_f a_f h beta_f (p_nb - p_c) = sum_f a_f h^2 u*_out / dt          (per open cell)
//   u^{n+1}_f = u*_f - dt beta_f (p_R - p_L) / h                          (per open face)
// the FAVOR finite-volume form of div(grad p / rho) = div(u*) / dt (Hirt & Sicilian 1985), solved
// in incremental form for p^{n+1} - p^n (pressure_poisson.hpp).

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/fluid_state.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <vector>

namespace sloshkit::vof::detail {

/// beta_f as above on open faces, 0 on wall faces, m^3/kg.
void compute_face_density_coefficients(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                       const Fluids& fluids, const std::vector<double>& c,
                                       FaceArray& beta);

/// Work arrays of the phase, kept across steps to avoid reallocation.
struct ProjectionWork {
  std::vector<double> rhs;
  std::vector<double> increment;
  std::vector<double> operator_result;
};

struct ProjectionResult {
  PoissonReport poisson;
  double relative_residual = 0.0; ///< ||rhs - L p|| / ||rhs|| of the full (not incremental) system
};

/// Projects `velocity` (u* in, u^{n+1} out) and sets `pressure` to p^{n+1}, starting from
/// `pressure_step_start` = p^n. Throws PoissonSolverError (from the solver) when the solve fails;
/// `velocity` and `pressure` are then partly written.
ProjectionResult project_velocity(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                  PressurePoissonSolver& poisson, const FaceArray& beta, double dt,
                                  const std::vector<double>& pressure_step_start,
                                  FaceArray& velocity, std::vector<double>& pressure,
                                  ProjectionWork& work);

} // namespace sloshkit::vof::detail
