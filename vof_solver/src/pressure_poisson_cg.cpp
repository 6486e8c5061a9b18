// Preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad, "Iterative Methods for Sparse
// Linear Systems", 2nd ed. 2003, Algorithm 9.1) for A x = b with A = -L symmetric positive
// semi-definite (constants per fluid region are its null space) and b compatible (zero sum per
// region): the residual stays in the range of A, so CG converges as on a definite system
// (Kaasschieter 1988, "Preconditioned conjugate gradients for solving singular systems").
//
// The direction update uses the Polak-Ribiere form beta = z_{k+1} . (r_{k+1} - r_k) / (z_k . r_k)
// (flexible CG: Golub & Ye 1999, "Inexact preconditioned conjugate gradient method with inner-outer
// iteration"; Notay 2000, "Flexible conjugate gradients"). In exact arithmetic with a fixed SPD
// preconditioner it equals the Fletcher-Reeves form z_{k+1} . r_{k+1} / (z_k . r_k), since
// z_{k+1} . r_k = 0; the float V-cycle is symmetric only to single-precision round-off, and for
// such a slightly varying preconditioner the Polak-Ribiere form keeps the local optimality that the
// other loses (Notay 2000, sec. 2). The recursively updated residual drifts from b - A x by
// round-off, so convergence is confirmed on the recomputed residual and CG restarts from it if
// that check fails.

#include "pressure_poisson_cg.hpp"

#include <cmath>

namespace sloshkit::vof::detail {

namespace {

constexpr int max_restarts = 3;

/// x += alpha p, r -= alpha q, returns r . r (per-row partials summed in row order).
double update_solution(const MultigridLevel<double>& level, double alpha,
                       ConjugateGradientWorkspace& w, std::vector<double>& x) {
  const int rows = level.row_count();
  w.row_partials.resize(static_cast<std::size_t>(rows));
  double* xp = x.data();
  double* rp = w.r.data();
  const double* pp = w.p.data();
  const double* qp = w.q.data();
#pragma omp parallel for schedule(static) if (rows >= parallel_min_rows)
  for (int row = 0; row < rows; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    double sum = 0.0;
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      xp[c] += alpha * pp[c];
      rp[c] -= alpha * qp[c];
      sum += rp[c] * rp[c];
    }
    w.row_partials[static_cast<std::size_t>(row)] = sum;
  }
  double total = 0.0;
  for (const double partial : w.row_partials) {
    total += partial;
  }
  return total;
}

/// p = z + beta p.
void update_direction(const MultigridLevel<double>& level, double beta,
                      ConjugateGradientWorkspace& w) {
  const int rows = level.row_count();
  double* pp = w.p.data();
  const double* zp = w.z.data();
#pragma omp parallel for schedule(static) if (rows >= parallel_min_rows)
  for (int row = 0; row < rows; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      pp[c] = zp[c] + beta * pp[c];
    }
  }
}

/// r . z and z . r_previous in one pass; then r_previous = r (per-row partials in row order).
void products_with_preconditioned(const MultigridLevel<double>& level,
                                  ConjugateGradientWorkspace& w, double& rz, double& rz_previous) {
  const int rows = level.row_count();
  w.row_partials.resize(2 * static_cast<std::size_t>(rows));
  const double* rp = w.r.data();
  const double* zp = w.z.data();
  double* yp = w.r_previous.data();
#pragma omp parallel for schedule(static) if (rows >= parallel_min_rows)
  for (int row = 0; row < rows; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    double current = 0.0;
    double previous = 0.0;
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      current += rp[c] * zp[c];
      previous += zp[c] * yp[c];
      yp[c] = rp[c];
    }
    w.row_partials[2 * static_cast<std::size_t>(row)] = current;
    w.row_partials[2 * static_cast<std::size_t>(row) + 1] = previous;
  }
  rz = 0.0;
  rz_previous = 0.0;
  for (std::size_t row = 0; row < static_cast<std::size_t>(rows); ++row) {
    rz += w.row_partials[2 * row];
    rz_previous += w.row_partials[2 * row + 1];
  }
}

} // namespace

ConjugateGradientResult preconditioned_conjugate_gradient(const MultigridLevel<double>& level,
                                                          const Preconditioner& precondition,
                                                          const std::vector<double>& b,
                                                          std::vector<double>& x, double target,
                                                          int max_iterations,
                                                          ConjugateGradientWorkspace& work) {
  // Entries outside the unknowns' spans are never written, so zeroing once keeps them 0.
  for (std::vector<double>* v : {&work.r, &work.z, &work.r_previous, &work.p, &work.q}) {
    if (v->size() != level.padded_size) {
      v->assign(level.padded_size, 0.0);
    }
  }
  ConjugateGradientResult result;
  for (int restart = 0; restart <= max_restarts; ++restart) {
    residual(level, b, x, work.r);
    double residual_squared = dot(level, work.r, work.r, work.row_partials);
    if (restart == 0) {
      result.initial_residual = std::sqrt(residual_squared);
    }
    if (std::sqrt(residual_squared) <= target || result.iterations >= max_iterations) {
      return result;
    }
    double rz_old = 0.0;
    bool first = true;
    while (std::sqrt(residual_squared) > target && result.iterations < max_iterations) {
      precondition(work.r, work.z);
      double rz = 0.0;
      double rz_cross = 0.0; // z_{k+1} . r_k
      products_with_preconditioned(level, work, rz, rz_cross);
      if (!(rz > 0.0) || !std::isfinite(rz)) {
        result.breakdown = true;
        return result;
      }
      if (first) {
        work.p = work.z;
        first = false;
      } else {
        update_direction(level, (rz - rz_cross) / rz_old, work);
      }
      apply(level, work.p, work.q);
      const double curvature = dot(level, work.p, work.q, work.row_partials);
      if (!(curvature > 0.0) || !std::isfinite(curvature)) {
        result.breakdown = true;
        return result;
      }
      residual_squared = update_solution(level, rz / curvature, work, x);
      rz_old = rz;
      ++result.iterations;
    }
  }
  return result;
}

} // namespace sloshkit::vof::detail
