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

/// x += alpha p, r -= alpha q on the rows `rows`; partials[row] = the row's sum of r_c^2.
void update_solution(const MultigridLevel<double>& level, double alpha,
                     ConjugateGradientWorkspace& w, std::vector<double>& x, RowRange rows) {
  double* xp = x.data();
  double* rp = w.r.data();
  const double* pp = w.p.data();
  const double* qp = w.q.data();
  for (int row = rows.begin; row < rows.end; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    double sum = 0.0;
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      xp[c] += alpha * pp[c];
      rp[c] -= alpha * qp[c];
      sum += rp[c] * rp[c];
    }
    w.residual_partials[static_cast<std::size_t>(row)] = sum;
  }
}

/// p = z + beta p on the rows `rows` (p = z for the first direction: beta = 0 would keep a
/// non-finite p).
void update_direction(const MultigridLevel<double>& level, bool first, double beta,
                      ConjugateGradientWorkspace& w, RowRange rows) {
  double* pp = w.p.data();
  const double* zp = w.z.data();
  for (int row = rows.begin; row < rows.end; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      pp[c] = first ? zp[c] : zp[c] + beta * pp[c];
    }
  }
}

/// Partials of r . z and z . r_previous in one pass on the rows `rows`; then r_previous = r.
void products_with_preconditioned(const MultigridLevel<double>& level,
                                  ConjugateGradientWorkspace& w, RowRange rows) {
  const double* rp = w.r.data();
  const double* zp = w.z.data();
  double* yp = w.r_previous.data();
  for (int row = rows.begin; row < rows.end; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    double current = 0.0;
    double previous = 0.0;
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      current += rp[c] * zp[c];
      previous += zp[c] * yp[c];
      yp[c] = rp[c];
    }
    w.preconditioned_partials[2 * static_cast<std::size_t>(row)] = current;
    w.preconditioned_partials[2 * static_cast<std::size_t>(row) + 1] = previous;
  }
}

/// The CG iteration as run by every thread of `team` on its share of the rows; every thread
/// computes the same scalars (the same partials summed in the same order), so all take the same
/// branches.
ConjugateGradientResult iterate(const MultigridLevel<double>& level,
                                const Preconditioner& precondition, const std::vector<double>& b,
                                std::vector<double>& x, double target, int max_iterations,
                                ConjugateGradientWorkspace& work, const Team& team) {
  const RowRange rows = team.share(level.row_count());
  ConjugateGradientResult result;
  for (int restart = 0; restart <= max_restarts; ++restart) {
    residual_and_norm(level, b, x, work.r, work.restart_partials, rows);
    team.barrier();
    double residual_squared = sum_in_row_order(work.restart_partials);
    if (restart == 0) {
      result.initial_residual = std::sqrt(residual_squared);
    }
    if (std::sqrt(residual_squared) <= target || result.iterations >= max_iterations) {
      return result;
    }
    double rz_old = 0.0;
    bool first = true;
    while (std::sqrt(residual_squared) > target && result.iterations < max_iterations) {
      precondition(work.r, work.z, team);
      products_with_preconditioned(level, work, rows);
      team.barrier();
      double rz = 0.0;
      double rz_cross = 0.0; // z_{k+1} . r_k
      for (std::size_t row = 0; row < static_cast<std::size_t>(level.row_count()); ++row) {
        rz += work.preconditioned_partials[2 * row];
        rz_cross += work.preconditioned_partials[2 * row + 1];
      }
      if (!(rz > 0.0) || !std::isfinite(rz)) {
        result.breakdown = true;
        return result;
      }
      update_direction(level, first, first ? 0.0 : (rz - rz_cross) / rz_old, work, rows);
      first = false;
      team.barrier();
      apply(level, work.p, work.q, rows, &work.curvature_partials);
      team.barrier();
      const double curvature = sum_in_row_order(work.curvature_partials);
      if (!(curvature > 0.0) || !std::isfinite(curvature)) {
        result.breakdown = true;
        return result;
      }
      update_solution(level, rz / curvature, work, x, rows);
      team.barrier();
      residual_squared = sum_in_row_order(work.residual_partials);
      rz_old = rz;
      ++result.iterations;
    }
  }
  return result;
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
  const auto rows = static_cast<std::size_t>(level.row_count());
  work.restart_partials.resize(rows);
  work.preconditioned_partials.resize(2 * rows);
  work.curvature_partials.resize(rows);
  work.residual_partials.resize(rows);
  ConjugateGradientResult result;
#pragma omp parallel if (level.row_count() >= parallel_min_rows)
  {
    const Team team = Team::current();
    const ConjugateGradientResult mine =
        iterate(level, precondition, b, x, target, max_iterations, work, team);
    if (team.thread == 0) {
      result = mine;
    }
  }
  return result;
}

} // namespace sloshkit::vof::detail
