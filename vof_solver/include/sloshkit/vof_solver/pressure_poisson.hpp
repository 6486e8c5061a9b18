#pragma once
// Pressure projection: the variable-coefficient Poisson equation div(beta grad p) = rhs on the
// cut-cell grid in FAVOR form (Hirt & Sicilian 1985), finite volume per open cell c:
//
//   sum over the 6 faces f of c:   a_f * beta_f * (p_nb - p_c) * h   =   rhs_c
//
// a_f   open-area fraction of the face (grid.open_area_fraction; 0 = wall: homogeneous Neumann),
// beta_f = 1/rho at the face, m^3/kg (given by the caller, changes every step),
// h     cell edge, m;  p in Pa;  rhs_c in m^3/s^2.
// For the projection u = u* - dt beta grad p, rhs_c = (1/dt) * sum_f a_f h^2 u*_f (outward normal
// velocity of the predicted field at each face), i.e. the net volume outflow rate of u* over dt.
//
// Unknowns are the cells with open_volume_fraction > 0; a face couples two cells only if both are
// unknowns and a_f > 0 (a face with a_f > 0 next to a closed cell is a wall here, and the caller's
// divergence must treat it the same way). The closed tank makes a pure Neumann problem, one per
// connected fluid region: the solver removes any incompatible part of rhs (an open-volume-weighted
// uniform shift per region, i.e. a uniform divergence correction, reported in
// PoissonReport::rhs_incompatibility) and returns the pressure with zero open-volume-weighted mean
// in every region (the gauge). Methods, measurements and the reasons for the default:
// docs/pressure_poisson.md.

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshkit::vof {

/// How the linear system is solved. `multigrid_cg` is the default chosen by measurement; the others
/// are the measured alternatives, kept as baselines and as the direct reference for tests.
enum class PoissonMethod {
  multigrid_cg,           ///< CG preconditioned by a geometric multigrid V-cycle (default)
  jacobi_cg,              ///< CG preconditioned by the diagonal (Eigen)
  incomplete_cholesky_cg, ///< CG preconditioned by incomplete Cholesky (Eigen)
  cholmod_direct, ///< CHOLMOD supernodal Cholesky: one symbolic analysis, refactorised per step
};

struct PoissonOptions {
  PoissonMethod method = PoissonMethod::multigrid_cg;
  /// Converged when ||rhs - L p||_2 <= relative_tolerance * ||rhs||_2 (rhs after the compatibility
  /// projection). Ignored by cholmod_direct except for the check of its result.
  double relative_tolerance = 1e-10;
  int max_iterations = 200; ///< CG iteration cap (cholmod_direct: not used)
  // Multigrid only (defaults chosen by measurement, docs/pressure_poisson.md):
  /// Red-black Gauss-Seidel sweeps before and after each coarse correction.
  int smoothing_sweeps = 2;
  /// Coarsen until a level has at most this many unknowns (solved by dense Cholesky).
  int coarsest_max_unknowns = 60;
  /// Factor on the coarse-grid correction of the piecewise-constant (aggregation) hierarchy,
  /// in (0, 2).
  double coarse_correction_scale = 1.9;
  /// Run the V-cycle in float (half the memory traffic); CG itself always runs in double.
  bool single_precision_multigrid = true;
  /// Second line of defence for multigrid_cg: if CG misses the tolerance within max_iterations or
  /// breaks down, solve the same system with CHOLMOD (symbolic analysis on first use, numeric
  /// factorisation per fallback) and report it in PoissonReport::direct_fallback. Off: such a
  /// solve throws PoissonSolverError.
  bool direct_fallback = true;
};

struct PoissonReport {
  int iterations = 0;            ///< CG iterations (0 for cholmod_direct)
  double initial_residual = 0.0; ///< ||rhs - L p0||_2 with the initial guess, m^3/s^2
  double final_residual = 0.0;   ///< ||rhs - L p||_2 recomputed from the returned pressure, m^3/s^2
  double rhs_norm = 0.0;         ///< ||rhs||_2 after the compatibility projection, m^3/s^2
  double rhs_incompatibility =
      0.0;                    ///< largest |sum of rhs| over a region before projection, m^3/s^2
  double setup_seconds = 0.0; ///< wall time of the last set_face_coefficients
  double solve_seconds = 0.0; ///< wall time of this solve (including any fallback)
  bool converged = false;
  /// multigrid_cg failed (cap or breakdown) and the result is CHOLMOD's (PoissonOptions::
  /// direct_fallback); `iterations` are then the CG iterations spent before giving up.
  bool direct_fallback = false;
  double multigrid_residual = 0.0; ///< ||rhs - L p||_2 where multigrid CG gave up (fallback only)
};

/// A failure of the computation the solver is part of: a solve that missed the tolerance within
/// the iteration cap or produced a non-finite value, or non-finite coefficients or rhs handed to
/// it (a blow-up upstream, e.g. a non-finite frame motion). Not bad input: the caller's data went
/// wrong while computing, and FlowSolver::step reports it as a SolverError.
class PoissonSolverError : public std::runtime_error {
 public:
  PoissonSolverError(const std::string& message, const PoissonReport& report)
      : std::runtime_error(message), report_(report) {}
  const PoissonReport& report() const { return report_; }

 private:
  PoissonReport report_;
};

/// Solver bound to one grid. Construction analyses the geometry (unknowns, regions, multigrid
/// hierarchy or CHOLMOD symbolic analysis); set_face_coefficients refreshes the numeric operator
/// each time step; solve may be called any number of times after it. Movable, not copyable.
class PressurePoissonSolver {
 public:
  explicit PressurePoissonSolver(const mesher::CutCellGrid& grid, PoissonOptions options = {});
  ~PressurePoissonSolver();
  PressurePoissonSolver(PressurePoissonSolver&&) noexcept;
  PressurePoissonSolver& operator=(PressurePoissonSolver&&) noexcept;
  PressurePoissonSolver(const PressurePoissonSolver&) = delete;
  PressurePoissonSolver& operator=(const PressurePoissonSolver&) = delete;

  /// beta_face[d][grid.face_index(d,i,j,k)] = 1/rho at that face, m^3/kg. Each array has
  /// grid.face_count(d) entries; values on open faces between unknowns must be finite and > 0
  /// (others are ignored). Throws std::invalid_argument for wrong sizes, PoissonSolverError for a
  /// value that is not finite and > 0.
  void set_face_coefficients(const std::array<std::vector<double>, 3>& beta_face);

  /// Solves L p = rhs (rhs per cell, m^3/s^2, grid.cell_count() entries). `pressure` (Pa) is the
  /// initial guess if it has grid.cell_count() entries (warm start) or empty (start from 0); on
  /// return it holds the solution, 0 in cells that are not unknowns. Throws PoissonSolverError if
  /// the tolerance is not met or the rhs is not finite, std::invalid_argument for wrong sizes,
  /// std::logic_error if set_face_coefficients was never called.
  PoissonReport solve(const std::vector<double>& rhs, std::vector<double>& pressure);

  /// result_c = sum_f a_f beta_f (p_nb - p_c) h for every unknown, 0 elsewhere (the operator L).
  void apply_operator(const std::vector<double>& pressure, std::vector<double>& result) const;

  std::size_t unknown_count() const;
  int region_count() const;     ///< connected fluid regions (each has its own gauge)
  int multigrid_levels() const; ///< levels of the hierarchy (0 for the other methods)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sloshkit::vof
