#pragma once
// The assembled-matrix alternatives to the multigrid solver (pressure_poisson_sparse.cpp): Eigen CG
// with a Jacobi or incomplete-Cholesky preconditioner, and CHOLMOD supernodal Cholesky.

#include "multigrid_level.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <memory>
#include <vector>

namespace sloshkit::vof::detail {

class SparsePoissonSolver {
 public:
  virtual ~SparsePoissonSolver() = default;
  /// Refills the matrix values from the level's conductances and refactorises where applicable.
  virtual void update(const MultigridLevel<double>& finest) = 0;
  /// Solves A x = b (padded vectors of the finest level); x holds the initial guess. Returns the
  /// iteration count (0 for a direct solve).
  virtual int solve(const std::vector<double>& b, std::vector<double>& x) = 0;
};

/// `grounded` marks (padded index) one unknown per connected region: it is removed from the matrix,
/// which makes the Neumann problem definite; compatible right-hand sides are solved exactly.
std::unique_ptr<SparsePoissonSolver>
make_sparse_poisson_solver(const PoissonOptions& options, const MultigridLevel<double>& finest,
                           const std::vector<unsigned char>& grounded);

} // namespace sloshkit::vof::detail
