// Geometric multigrid V-cycle for the cut-cell pressure operator A = -L (multigrid_level.hpp), used
// as the preconditioner of conjugate gradients.
//
// Coarsening: 2x2x2 aggregation with piecewise-constant prolongation P and restriction R = P^T. The
// Galerkin operator R A P is again a 7-point operator whose face conductance is the sum of the fine
// conductances a_f beta_f h crossing that coarse face (the FAVOR apertures and the density jump
// enter the coarse levels exactly as they act on the fine one; no interpolation across the 830:1
// jump). Piecewise-constant Galerkin coarse operators are too stiff by about 2 for the Laplacian,
// which is corrected by scaling the coarse-grid correction by s in (0, 2) (Braess 1995, "Towards
// algebraic multigrid for elliptic problems of second order"; Vanek, Mandel & Brezina 1996): with
// an exact coarse solve the two-level correction I - s P A_c^-1 R A then has A-norm max(1, |1 - s|)
// <= 1. Smoothing: red-black Gauss-Seidel, colours red, black before and black, red after the
// correction, so the V-cycle is a symmetric positive definite preconditioner (Tatebe 1993, "The
// multigrid preconditioned conjugate gradient method"). Coarsest level: dense Cholesky with one
// cell of every connected region grounded, between two projections Q onto zero mean per region:
// x = Q G^T A_g^-1 G Q b, symmetric positive semi-definite. The restricted residual sums to zero
// over each region in exact arithmetic, but the float V-cycle leaves an incompatible part of
// order eps_float |A| |x| (mostly from the gas, where the conductances are 830 times larger);
// without the first projection the grounded solve turns it into a point source at the grounded
// cell (often in the liquid, where the conductances are small), a spurious potential that the
// coarse correction then spreads over the region. The second projection removes the arbitrary
// per-region constant, so the correction has no component that CG would have to carry in the
// null space.

#include "multigrid.hpp"

#include <algorithm>
#include <stdexcept>

namespace sloshkit::vof::detail {

namespace {

template <class Scalar> std::size_t active_count(const MultigridLevel<Scalar>& level) {
  return static_cast<std::size_t>(std::count(level.active.begin(), level.active.end(), 1));
}

/// Children of coarse cell index I along one axis: 2I and 2I + 1 when it exists.
int child_count(int coarse, int fine_cells) {
  return 2 * coarse + 1 < fine_cells ? 2 : 1;
}

template <class Scalar>
MultigridLevel<Scalar> coarsen_structure(const MultigridLevel<Scalar>& fine) {
  const Eigen::Vector3i n = fine.cells;
  MultigridLevel<Scalar> coarse(Eigen::Vector3i((n.x() + 1) / 2, (n.y() + 1) / 2, (n.z() + 1) / 2));
  for (int k = 0; k < coarse.cells.z(); ++k) {
    for (int j = 0; j < coarse.cells.y(); ++j) {
      for (int i = 0; i < coarse.cells.x(); ++i) {
        unsigned char any = 0;
        for (int kk = 0; kk < child_count(k, n.z()); ++kk) {
          for (int jj = 0; jj < child_count(j, n.y()); ++jj) {
            for (int ii = 0; ii < child_count(i, n.x()); ++ii) {
              any |= fine.active[fine.index(2 * i + ii, 2 * j + jj, 2 * k + kk)];
            }
          }
        }
        coarse.active[coarse.index(i, j, k)] = any;
      }
    }
  }
  coarse.update_row_spans();
  return coarse;
}

/// Coarse conductance of each coarse face = sum of the fine conductances crossing it.
template <class Scalar>
void coarsen_conductances(const MultigridLevel<Scalar>& fine, MultigridLevel<Scalar>& coarse) {
  const Eigen::Vector3i n = fine.cells;
  const int nxc = coarse.cells.x();
  const int nyc = coarse.cells.y();
  const int rows = coarse.row_count();
#pragma omp parallel for schedule(static) if (rows >= parallel_min_rows)
  for (int row = 0; row < rows; ++row) {
    const int j = row % nyc;
    const int k = row / nyc;
    for (int i = 0; i < nxc; ++i) {
      const std::size_t c = coarse.index(i, j, k);
      for (int d = 0; d < 3; ++d) {
        // The fine faces on the lower side of the coarse cell: first child layer along d.
        const Eigen::Vector3i first(2 * i, 2 * j, 2 * k);
        Eigen::Vector3i span(child_count(i, n.x()), child_count(j, n.y()), child_count(k, n.z()));
        span[d] = 1;
        Scalar sum = 0;
        for (int kk = 0; kk < span.z(); ++kk) {
          for (int jj = 0; jj < span.y(); ++jj) {
            for (int ii = 0; ii < span.x(); ++ii) {
              sum += fine.lower_conductance[static_cast<std::size_t>(d)][fine.index(
                  first.x() + ii, first.y() + jj, first.z() + kk)];
            }
          }
        }
        coarse.lower_conductance[static_cast<std::size_t>(d)][c] = sum;
      }
    }
  }
  coarse.update_diagonal();
}

/// b_c[I] = sum over the active children c of I of (b - A x)_c, i.e. R (b - A x): the residual and
/// its restriction in one pass over the fine level, without a fine residual field. The loop
/// runs along the fine x-lines' spans of unknowns (cells in a span that are not unknowns have zero
/// conductances and b = x = 0, so they add exactly 0); per coarse cell the children are summed in
/// the order (k, j, i), the same for any thread count.
template <class Scalar>
void restrict_residual(const MultigridLevel<Scalar>& fine, const std::vector<Scalar>& b,
                       const std::vector<Scalar>& x, const MultigridLevel<Scalar>& coarse,
                       std::vector<Scalar>& bc, RowRange coarse_rows) {
  const Eigen::Vector3i n = fine.cells;
  const int nxc = coarse.cells.x();
  const int nyc = coarse.cells.y();
  const std::ptrdiff_t sy = fine.stride_y;
  const std::ptrdiff_t sz = fine.stride_z;
  const Scalar* wx = fine.lower_conductance[0].data();
  const Scalar* wy = fine.lower_conductance[1].data();
  const Scalar* wz = fine.lower_conductance[2].data();
  const Scalar* xp = x.data();
  const Scalar* bp = b.data();
  // The residuals of an x-line, a chunk at a time into a local array, in a loop without a
  // dependence between cells (it vectorises); then added to their parents in the order of the
  // cells, as summing them directly.
  constexpr int chunk = 256;
  Scalar residual[chunk];
  for (int row = coarse_rows.begin; row < coarse_rows.end; ++row) {
    const int j = row % nyc;
    const int k = row / nyc;
    Scalar* out = bc.data() + coarse.index(0, j, k);
    std::fill(out, out + nxc, Scalar(0));
    for (int kk = 0; kk < child_count(k, n.z()); ++kk) {
      for (int jj = 0; jj < child_count(j, n.y()); ++jj) {
        const int fine_row = (2 * j + jj) + n.y() * (2 * k + kk);
        const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(fine.row_start(fine_row));
        const int end = fine.row_end[static_cast<std::size_t>(fine_row)];
        for (int first = fine.row_first[static_cast<std::size_t>(fine_row)]; first < end;
             first += chunk) {
          const int count = std::min(chunk, end - first);
          const std::ptrdiff_t c0 = start + first;
          for (int m = 0; m < count; ++m) {
            const std::ptrdiff_t c = c0 + m;
            const Scalar xc = xp[c];
            residual[m] = bp[c] - (wx[c] * (xc - xp[c - 1]) + wx[c + 1] * (xc - xp[c + 1]) +
                                   wy[c] * (xc - xp[c - sy]) + wy[c + sy] * (xc - xp[c + sy]) +
                                   wz[c] * (xc - xp[c - sz]) + wz[c + sz] * (xc - xp[c + sz]));
          }
          // By parents: a first cell of odd index is its parent's second child.
          int m = 0;
          if ((first & 1) != 0) {
            out[first / 2] += residual[0];
            m = 1;
          }
          Scalar* parent = out + (first + m) / 2;
          for (; m + 1 < count; m += 2, ++parent) {
            *parent = (*parent + residual[m]) + residual[m + 1];
          }
          if (m < count) {
            *parent += residual[m];
          }
        }
      }
    }
  }
}

/// x[c] += scale * e[parent(c)] on the fine cells of the rows' spans `fine_rows`. Cells of a span
/// that are not unknowns get a value too (no test per cell): the post-smoothing sweep that always
/// follows writes them back to exactly 0, since their inverse diagonal is 0.
template <class Scalar>
void prolong_add(const MultigridLevel<Scalar>& coarse, const std::vector<Scalar>& e, Scalar scale,
                 const MultigridLevel<Scalar>& fine, std::vector<Scalar>& x, RowRange fine_rows) {
  const int ny = fine.cells.y();
  for (int row = fine_rows.begin; row < fine_rows.end; ++row) {
    const int j = row % ny;
    const int k = row / ny;
    const std::size_t start = fine.index(0, j, k);
    const std::size_t parent_row = coarse.index(0, j / 2, k / 2);
    for (int i = fine.row_first[static_cast<std::size_t>(row)];
         i < fine.row_end[static_cast<std::size_t>(row)]; ++i) {
      const std::size_t c = start + static_cast<std::size_t>(i);
      x[c] += scale * e[parent_row + static_cast<std::size_t>(i / 2)];
    }
  }
}

} // namespace

template <class Scalar>
Multigrid<Scalar>::Multigrid(const MultigridLevel<double>& finest, int coarsest_max_unknowns,
                             int smoothing_sweeps, double coarse_correction_scale)
    : smoothing_sweeps_(smoothing_sweeps), coarse_correction_scale_(coarse_correction_scale) {
  if (coarsest_max_unknowns < 1) {
    throw std::invalid_argument("PoissonOptions::coarsest_max_unknowns must be at least 1");
  }
  if (smoothing_sweeps < 1) {
    throw std::invalid_argument("PoissonOptions::smoothing_sweeps must be at least 1");
  }
  if (!(coarse_correction_scale > 0.0 && coarse_correction_scale < 2.0)) {
    throw std::invalid_argument("PoissonOptions::coarse_correction_scale must lie in (0, 2)");
  }
  levels_.emplace_back();
  levels_.back().assign_from(finest);
  while (active_count(levels_.back()) > static_cast<std::size_t>(coarsest_max_unknowns) &&
         (levels_.back().cells.array() > 1).any()) {
    MultigridLevel<Scalar> coarse = coarsen_structure(levels_.back());
    levels_.push_back(std::move(coarse));
  }
  for (const MultigridLevel<Scalar>& level : levels_) {
    rhs_.emplace_back(level.padded_size, Scalar(0));
    solution_.emplace_back(level.padded_size, Scalar(0));
  }
}

template <class Scalar> void Multigrid<Scalar>::update(const MultigridLevel<double>& finest) {
  levels_.front().assign_from(finest);
  for (std::size_t l = 1; l < levels_.size(); ++l) {
    coarsen_conductances(levels_[l - 1], levels_[l]);
  }
  // Coarsest level: connected regions by depth-first search over faces with positive conductance;
  // the first cell of each region is grounded. The matrix is assembled in double.
  const MultigridLevel<Scalar>& last = levels_.back();
  std::vector<int> region(last.padded_size, -1);
  std::vector<unsigned char> grounded(last.padded_size, 0);
  const std::array<std::ptrdiff_t, 3> stride{1, last.stride_y, last.stride_z};
  std::vector<std::size_t> stack;
  int regions = 0;
  for (std::size_t seed = 0; seed < last.padded_size; ++seed) {
    if (last.active[seed] == 0 || region[seed] >= 0) {
      continue;
    }
    grounded[seed] = 1;
    region[seed] = regions;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      for (std::size_t d = 0; d < 3; ++d) {
        const std::size_t lower = c - static_cast<std::size_t>(stride[d]);
        const std::size_t upper = c + static_cast<std::size_t>(stride[d]);
        if (last.lower_conductance[d][c] > 0 && region[lower] < 0) {
          region[lower] = regions;
          stack.push_back(lower);
        }
        if (last.lower_conductance[d][upper] > 0 && region[upper] < 0) {
          region[upper] = regions;
          stack.push_back(upper);
        }
      }
    }
    ++regions;
  }
  coarsest_cells_.clear();
  coarsest_active_.clear();
  coarsest_region_.clear();
  coarsest_region_size_.assign(static_cast<std::size_t>(regions), 0.0);
  coarsest_region_sum_.assign(static_cast<std::size_t>(regions), 0.0);
  std::vector<int> position(last.padded_size, -1);
  for (std::size_t c = 0; c < last.padded_size; ++c) {
    if (last.active[c] != 0) {
      coarsest_active_.push_back(c);
      coarsest_region_.push_back(region[c]);
      coarsest_region_size_[static_cast<std::size_t>(region[c])] += 1.0;
    }
    if (last.active[c] != 0 && grounded[c] == 0) {
      position[c] = static_cast<int>(coarsest_cells_.size());
      coarsest_cells_.push_back(c);
    }
  }
  const Eigen::Index n = static_cast<Eigen::Index>(coarsest_cells_.size());
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index row = 0; row < n; ++row) {
    const std::size_t c = coarsest_cells_[static_cast<std::size_t>(row)];
    matrix(row, row) = static_cast<double>(last.diagonal[c]);
    for (std::size_t d = 0; d < 3; ++d) {
      const std::size_t lower = c - static_cast<std::size_t>(stride[d]);
      if (position[lower] >= 0) {
        const double w = static_cast<double>(last.lower_conductance[d][c]);
        matrix(row, position[lower]) = -w;
        matrix(position[lower], row) = -w;
      }
    }
  }
  coarsest_factor_.compute(matrix);
  if (coarsest_factor_.info() != Eigen::Success) {
    throw std::runtime_error("multigrid: Cholesky factorisation of the coarsest level failed");
  }
  coarsest_vector_.resize(n);
}

template <class Scalar>
void Multigrid<Scalar>::solve_coarsest(const std::vector<Scalar>& b, std::vector<Scalar>& x) const {
  // x = Q G^T A_g^-1 G Q b in double; Q subtracts the mean per region.
  const auto region_means = [this](const auto& values) {
    std::fill(coarsest_region_sum_.begin(), coarsest_region_sum_.end(), 0.0);
    for (std::size_t m = 0; m < coarsest_active_.size(); ++m) {
      coarsest_region_sum_[static_cast<std::size_t>(coarsest_region_[m])] +=
          static_cast<double>(values[coarsest_active_[m]]);
    }
    for (std::size_t region = 0; region < coarsest_region_sum_.size(); ++region) {
      coarsest_region_sum_[region] /= coarsest_region_size_[region];
    }
  };
  region_means(b);
  std::vector<double>& projected = coarsest_work_;
  projected.assign(b.size(), 0.0);
  for (std::size_t m = 0; m < coarsest_active_.size(); ++m) {
    const std::size_t c = coarsest_active_[m];
    projected[c] = static_cast<double>(b[c]) -
                   coarsest_region_sum_[static_cast<std::size_t>(coarsest_region_[m])];
  }
  const Eigen::Index n = static_cast<Eigen::Index>(coarsest_cells_.size());
  for (Eigen::Index row = 0; row < n; ++row) {
    coarsest_vector_(row) = projected[coarsest_cells_[static_cast<std::size_t>(row)]];
  }
  coarsest_factor_.solveInPlace(coarsest_vector_);
  std::fill(projected.begin(), projected.end(), 0.0);
  for (Eigen::Index row = 0; row < n; ++row) {
    projected[coarsest_cells_[static_cast<std::size_t>(row)]] = coarsest_vector_(row);
  }
  region_means(projected);
  std::fill(x.begin(), x.end(), Scalar(0));
  for (std::size_t m = 0; m < coarsest_active_.size(); ++m) {
    const std::size_t c = coarsest_active_[m];
    x[c] = static_cast<Scalar>(projected[c] -
                               coarsest_region_sum_[static_cast<std::size_t>(coarsest_region_[m])]);
  }
}

template <class Scalar> void Multigrid<Scalar>::cycle(std::size_t l, const Team& team) {
  const MultigridLevel<Scalar>& level = levels_[l];
  const bool last = l + 1 == levels_.size();
  if (team.threads > 1 && (last || level.row_count() < parallel_min_rows)) {
    // The small levels below: one thread, no barriers (the team waits once).
    if (team.thread == 0) {
      cycle(l, Team::alone());
    }
    team.barrier();
    return;
  }
  std::vector<Scalar>& b = rhs_[l];
  std::vector<Scalar>& x = solution_[l];
  if (last) {
    solve_coarsest(b, x);
    return;
  }
  // Zero initial guess: the first sweep starts from x = 0 without reading it.
  for (int sweep = 0; sweep < smoothing_sweeps_; ++sweep) {
    gauss_seidel_sweep(level, b, x, 0, sweep == 0, team);
  }
  const MultigridLevel<Scalar>& coarse = levels_[l + 1];
  restrict_residual(level, b, x, coarse, rhs_[l + 1], team.share(coarse.row_count()));
  team.barrier();
  cycle(l + 1, team);
  prolong_add(coarse, solution_[l + 1], static_cast<Scalar>(coarse_correction_scale_), level, x,
              team.share(level.row_count()));
  team.barrier();
  for (int sweep = 0; sweep < smoothing_sweeps_; ++sweep) {
    gauss_seidel_sweep(level, b, x, 1, false, team);
  }
}

template <class Scalar>
void Multigrid<Scalar>::precondition(const std::vector<double>& r, std::vector<double>& z,
                                     const Team& team) {
  std::vector<Scalar>& b = rhs_.front();
  const RowRange padded = team.share(static_cast<int>(b.size()));
  for (int c = padded.begin; c < padded.end; ++c) {
    b[static_cast<std::size_t>(c)] = static_cast<Scalar>(r[static_cast<std::size_t>(c)]);
  }
  team.barrier();
  cycle(0, team);
  const std::vector<Scalar>& x = solution_.front();
  for (int c = padded.begin; c < padded.end; ++c) {
    z[static_cast<std::size_t>(c)] = static_cast<double>(x[static_cast<std::size_t>(c)]);
  }
  team.barrier();
}

template class Multigrid<float>;
template class Multigrid<double>;

} // namespace sloshkit::vof::detail
