// Assembled-matrix solvers of A x = b, A = -L the 7-point cut-cell operator (multigrid_level.hpp),
// kept as the measured alternatives to multigrid-preconditioned CG and as the direct reference:
//  - CG with the diagonal (Jacobi) preconditioner, Eigen::ConjugateGradient;
//  - CG with incomplete Cholesky IC(0) in natural order (Eigen::IncompleteCholesky, Lin & More 1999
//    with diagonal shifts);
//  - CHOLMOD supernodal Cholesky (Chen, Davis, Hager & Rajamanickam 2008): the symbolic analysis
//    (AMD ordering, supernodes) once per grid, the numeric factorisation per set of coefficients.
// One unknown per connected region is grounded (row and column removed) so the matrix is definite;
// for a compatible right-hand side the remaining equations determine the solution exactly.

#include "pressure_poisson_sparse.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <array>
#include <cstddef>
#include <stdexcept>

namespace sloshkit::vof::detail {

namespace {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using ColMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor>;

/// Numbering of the kept unknowns and the matrix pattern.
struct ReducedSystem {
  std::vector<std::size_t> padded_of_reduced;
  std::vector<int> reduced_of_padded;
  std::array<std::ptrdiff_t, 3> stride{};

  ReducedSystem(const MultigridLevel<double>& finest, const std::vector<unsigned char>& grounded)
      : reduced_of_padded(finest.padded_size, -1), stride{1, finest.stride_y, finest.stride_z} {
    for (std::size_t c = 0; c < finest.padded_size; ++c) {
      if (finest.active[c] != 0 && grounded[c] == 0) {
        reduced_of_padded[c] = static_cast<int>(padded_of_reduced.size());
        padded_of_reduced.push_back(c);
      }
    }
  }
  Eigen::Index size() const { return static_cast<Eigen::Index>(padded_of_reduced.size()); }

  /// Pattern (all values 1) of the full (lower_only = false) or lower-triangular matrix.
  template <class Matrix>
  Matrix pattern(const MultigridLevel<double>& finest, bool lower_only) const {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(padded_of_reduced.size() * 7);
    for (std::size_t row = 0; row < padded_of_reduced.size(); ++row) {
      const std::size_t c = padded_of_reduced[row];
      entries.emplace_back(static_cast<int>(row), static_cast<int>(row), 1.0);
      for (std::size_t d = 0; d < 3; ++d) {
        const std::size_t lower = c - static_cast<std::size_t>(stride[d]);
        const std::size_t upper = c + static_cast<std::size_t>(stride[d]);
        // Neighbours with a lower reduced index go into the lower triangle.
        if (finest.lower_conductance[d][c] > 0.0 && reduced_of_padded[lower] >= 0) {
          entries.emplace_back(static_cast<int>(row), reduced_of_padded[lower], 1.0);
        }
        if (!lower_only && finest.lower_conductance[d][upper] > 0.0 &&
            reduced_of_padded[upper] >= 0) {
          entries.emplace_back(static_cast<int>(row), reduced_of_padded[upper], 1.0);
        }
      }
    }
    Matrix matrix(size(), size());
    matrix.setFromTriplets(entries.begin(), entries.end());
    return matrix;
  }

  /// Overwrites the values of a matrix with the pattern above from the level's conductances.
  template <class Matrix> void fill(const MultigridLevel<double>& finest, Matrix& matrix) const {
    for (Eigen::Index outer = 0; outer < matrix.outerSize(); ++outer) {
      for (typename Matrix::InnerIterator it(matrix, outer); it; ++it) {
        const std::size_t a = padded_of_reduced[static_cast<std::size_t>(it.row())];
        const std::size_t b = padded_of_reduced[static_cast<std::size_t>(it.col())];
        if (a == b) {
          it.valueRef() = finest.diagonal[a];
          continue;
        }
        const std::size_t upper = a > b ? a : b;
        const std::size_t step = upper - (a > b ? b : a);
        const std::size_t d = step == 1 ? 0 : (step == static_cast<std::size_t>(stride[1]) ? 1 : 2);
        it.valueRef() = -finest.lower_conductance[d][upper];
      }
    }
  }

  Eigen::VectorXd gather(const std::vector<double>& padded) const {
    Eigen::VectorXd v(size());
    for (Eigen::Index r = 0; r < size(); ++r) {
      v(r) = padded[padded_of_reduced[static_cast<std::size_t>(r)]];
    }
    return v;
  }
  void scatter(const Eigen::VectorXd& v, std::vector<double>& padded) const {
    std::fill(padded.begin(), padded.end(), 0.0);
    for (Eigen::Index r = 0; r < size(); ++r) {
      padded[padded_of_reduced[static_cast<std::size_t>(r)]] = v(r);
    }
  }
};

template <class Preconditioner> class EigenCgSolver final : public SparsePoissonSolver {
 public:
  EigenCgSolver(const PoissonOptions& options, const MultigridLevel<double>& finest,
                const std::vector<unsigned char>& grounded)
      : system_(finest, grounded), matrix_(system_.pattern<RowMatrix>(finest, false)) {
    // Eigen measures the residual of the grounded (reduced) system; the full residual includes the
    // grounded rows, whose residual is minus the sum of the others'. A tenth of the tolerance makes
    // the full residual meet it without a refinement pass in the cases measured.
    cg_.setTolerance(0.1 * options.relative_tolerance);
    cg_.setMaxIterations(options.max_iterations);
  }
  void update(const MultigridLevel<double>& finest) override {
    system_.fill(finest, matrix_);
    cg_.compute(matrix_);
    if (cg_.info() != Eigen::Success) {
      throw std::runtime_error("Poisson: preconditioner setup failed");
    }
  }
  int solve(const std::vector<double>& b, std::vector<double>& x) override {
    const Eigen::VectorXd solution = cg_.solveWithGuess(system_.gather(b), system_.gather(x));
    system_.scatter(solution, x);
    return static_cast<int>(cg_.iterations());
  }

 private:
  ReducedSystem system_;
  RowMatrix matrix_;
  Eigen::ConjugateGradient<RowMatrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg_;
};

class CholmodSolver final : public SparsePoissonSolver {
 public:
  CholmodSolver(const MultigridLevel<double>& finest, const std::vector<unsigned char>& grounded)
      : system_(finest, grounded), matrix_(system_.pattern<ColMatrix>(finest, true)) {
    factor_.analyzePattern(matrix_);
    if (factor_.info() != Eigen::Success) {
      throw std::runtime_error("Poisson: CHOLMOD symbolic analysis failed");
    }
  }
  void update(const MultigridLevel<double>& finest) override {
    system_.fill(finest, matrix_);
    factor_.factorize(matrix_);
    if (factor_.info() != Eigen::Success) {
      throw std::runtime_error(
          "Poisson: CHOLMOD factorisation failed (matrix not positive definite)");
    }
  }
  int solve(const std::vector<double>& b, std::vector<double>& x) override {
    const Eigen::VectorXd solution = factor_.solve(system_.gather(b));
    system_.scatter(solution, x);
    return 0;
  }

 private:
  ReducedSystem system_;
  ColMatrix matrix_;
  Eigen::CholmodSupernodalLLT<ColMatrix, Eigen::Lower> factor_;
};

} // namespace

std::unique_ptr<SparsePoissonSolver>
make_sparse_poisson_solver(const PoissonOptions& options, const MultigridLevel<double>& finest,
                           const std::vector<unsigned char>& grounded) {
  switch (options.method) {
  case PoissonMethod::jacobi_cg:
    return std::make_unique<EigenCgSolver<Eigen::DiagonalPreconditioner<double>>>(options, finest,
                                                                                  grounded);
  case PoissonMethod::incomplete_cholesky_cg:
    return std::make_unique<EigenCgSolver<
        Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>>(
        options, finest, grounded);
  case PoissonMethod::cholmod_direct:
    return std::make_unique<CholmodSolver>(finest, grounded);
  case PoissonMethod::multigrid_cg:
    break;
  }
  throw std::logic_error("make_sparse_poisson_solver: not an assembled-matrix method");
}

} // namespace sloshkit::vof::detail
