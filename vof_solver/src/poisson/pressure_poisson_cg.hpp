#pragma once
// Preconditioned conjugate gradients (pressure_poisson_cg.cpp); the preconditioner is the V-cycle.

#include "multigrid_level.hpp"

#include <functional>
#include <vector>

namespace sloshkit::vof::detail {

struct ConjugateGradientWorkspace {
  std::vector<double> r, r_previous, z, p, q;
  /// Per-row partial sums, one array per reduction of the iteration, so that no thread overwrites
  /// partials that another is still adding up.
  std::vector<double> restart_partials, preconditioned_partials, curvature_partials,
      residual_partials;
};

/// z = B r, B symmetric positive definite; a collective call by every thread of `team`, z complete
/// for all of them on return.
using Preconditioner =
    std::function<void(const std::vector<double>& r, std::vector<double>& z, const Team& team)>;

struct ConjugateGradientResult {
  int iterations = 0;
  double initial_residual = 0.0; ///< ||b - A x0||_2
  /// A breakdown ended the iteration: r.z <= 0 or p.Ap <= 0 (or non-finite), which an SPD
  /// preconditioner and a consistent system rule out in exact arithmetic.
  bool breakdown = false;
};

/// Iterates on A x = b from the given x until ||b - A x||_2 <= target (checked on the recomputed
/// residual) or max_iterations. The whole iteration is one OpenMP parallel region (on one thread
/// below parallel_min_rows rows).
ConjugateGradientResult preconditioned_conjugate_gradient(const MultigridLevel<double>& level,
                                                          const Preconditioner& precondition,
                                                          const std::vector<double>& b,
                                                          std::vector<double>& x, double target,
                                                          int max_iterations,
                                                          ConjugateGradientWorkspace& work);

} // namespace sloshkit::vof::detail
