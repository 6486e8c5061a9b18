// Kernels of the 7-point SPD operator A = -L on a padded cell-centred level (see
// multigrid_level.hpp):
//   (A x)_c = D_c x_c - sum_f w_f x_nb = sum_f w_f (x_c - x_nb).
// Red-black Gauss-Seidel: cells of one colour only couple to the other colour, so a half sweep is a
// set of independent updates x_c = (b_c + sum_f w_f x_nb) / D_c (Trottenberg, Oosterlee &
// Schueller, "Multigrid", 2001, sec. 2.1), parallel and order independent. The two half sweeps
// run as one wavefront over the planes (gauss_seidel_sweep), so each array is streamed through
// memory once per sweep instead of once per colour: the kernel is bound by memory traffic.

#include "multigrid_level.hpp"

#include <omp.h>

namespace sloshkit::vof::detail {

namespace {

/// (A x)_c in flux form on a level's raw arrays.
template <class Scalar> struct FluxSum {
  const Scalar* wx;
  const Scalar* wy;
  const Scalar* wz;
  std::ptrdiff_t sy;
  std::ptrdiff_t sz;

  explicit FluxSum(const MultigridLevel<Scalar>& level)
      : wx(level.lower_conductance[0].data()), wy(level.lower_conductance[1].data()),
        wz(level.lower_conductance[2].data()), sy(level.stride_y), sz(level.stride_z) {}

  Scalar operator()(const Scalar* __restrict x, std::ptrdiff_t c) const {
    const Scalar xc = x[c];
    return wx[c] * (xc - x[c - 1]) + wx[c + 1] * (xc - x[c + 1]) + wy[c] * (xc - x[c - sy]) +
           wy[c + sy] * (xc - x[c + sy]) + wz[c] * (xc - x[c - sz]) + wz[c + sz] * (xc - x[c + sz]);
  }
};

} // namespace

template <class Scalar>
MultigridLevel<Scalar>::MultigridLevel(const Eigen::Vector3i& interior_cells)
    : cells(interior_cells) {
  stride_y = cells.x() + 2;
  stride_z = stride_y * (cells.y() + 2);
  padded_size = static_cast<std::size_t>(stride_z) * static_cast<std::size_t>(cells.z() + 2);
  for (auto& w : lower_conductance) {
    w.assign(padded_size, Scalar(0));
  }
  diagonal.assign(padded_size, Scalar(0));
  inverse_diagonal.assign(padded_size, Scalar(0));
  active.assign(padded_size, 0);
  row_first.assign(static_cast<std::size_t>(row_count()), 0);
  row_end.assign(static_cast<std::size_t>(row_count()), 0);
}

template <class Scalar> void MultigridLevel<Scalar>::update_row_spans() {
  for (int row = 0; row < row_count(); ++row) {
    const std::size_t start = row_start(row);
    int first = cells.x();
    int end = 0;
    for (int i = 0; i < cells.x(); ++i) {
      if (active[start + static_cast<std::size_t>(i)] != 0) {
        first = std::min(first, i);
        end = i + 1;
      }
    }
    row_first[static_cast<std::size_t>(row)] = end > 0 ? first : 0;
    row_end[static_cast<std::size_t>(row)] = end;
  }
}

template <class Scalar> void MultigridLevel<Scalar>::update_diagonal() {
  const std::ptrdiff_t sy = stride_y;
  const std::ptrdiff_t sz = stride_z;
  const Scalar* __restrict wx = lower_conductance[0].data();
  const Scalar* __restrict wy = lower_conductance[1].data();
  const Scalar* __restrict wz = lower_conductance[2].data();
  Scalar* __restrict diag = diagonal.data();
  Scalar* __restrict inv = inverse_diagonal.data();
  const int rows = row_count();
#pragma omp parallel for schedule(static) if (rows >= parallel_min_rows)
  for (int row = 0; row < rows; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(row_start(row));
    const std::ptrdiff_t end = start + row_end[static_cast<std::size_t>(row)];
    for (std::ptrdiff_t c = start + row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      const Scalar d = wx[c] + wx[c + 1] + wy[c] + wy[c + sy] + wz[c] + wz[c + sz];
      diag[c] = d;
      inv[c] = d > Scalar(0) ? Scalar(1) / d : Scalar(0);
    }
  }
}

Team Team::current() {
  return {omp_get_thread_num(), omp_get_num_threads()};
}

void Team::barrier() const {
  if (threads > 1) {
#pragma omp barrier
  }
}

double sum_in_row_order(const std::vector<double>& partials) {
  double total = 0.0;
  for (const double partial : partials) {
    total += partial;
  }
  return total;
}

namespace {

/// Calls kernel(c) for every cell of the rows' spans of unknowns, row by row; kernel(c) returns the
/// cell's contribution to the row's partial sum, which is stored when `partials` is not null.
template <class Scalar, class Kernel>
void for_each_row_cell(const MultigridLevel<Scalar>& level, RowRange rows,
                       std::vector<double>* partials, Kernel&& kernel) {
  for (int row = rows.begin; row < rows.end; ++row) {
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    double sum = 0.0;
    for (std::ptrdiff_t c = start + level.row_first[static_cast<std::size_t>(row)]; c < end; ++c) {
      sum += kernel(c);
    }
    if (partials != nullptr) {
      (*partials)[static_cast<std::size_t>(row)] = sum;
    }
  }
}

} // namespace

template <class Scalar>
void apply(const MultigridLevel<Scalar>& level, const std::vector<Scalar>& x,
           std::vector<Scalar>& y, RowRange rows, std::vector<double>* partials) {
  const FluxSum<Scalar> flux_sum(level);
  const Scalar* xp = x.data();
  Scalar* __restrict yp = y.data();
  for_each_row_cell(level, rows, partials, [&](std::ptrdiff_t c) {
    yp[c] = flux_sum(xp, c);
    return static_cast<double>(xp[c]) * static_cast<double>(yp[c]);
  });
}

template <class Scalar>
void residual_and_norm(const MultigridLevel<Scalar>& level, const std::vector<Scalar>& b,
                       const std::vector<Scalar>& x, std::vector<Scalar>& r,
                       std::vector<double>& partials, RowRange rows) {
  const FluxSum<Scalar> flux_sum(level);
  const Scalar* xp = x.data();
  const Scalar* __restrict bp = b.data();
  Scalar* __restrict rp = r.data();
  for_each_row_cell(level, rows, &partials, [&](std::ptrdiff_t c) {
    rp[c] = bp[c] - flux_sum(xp, c);
    return static_cast<double>(rp[c]) * static_cast<double>(rp[c]);
  });
}

namespace {

/// x_c = (b_c + sum_f w_f x_nb) / D_c on the cells of one colour in the x-lines of plane k. With
/// FromZero all neighbours hold 0, so x_c = b_c / D_c without reading x (the sum b_c + 0 is b_c,
/// except that -0 becomes +0).
template <bool FromZero, class Scalar>
void gauss_seidel_plane(const MultigridLevel<Scalar>& level, const Scalar* __restrict bp,
                        Scalar* __restrict xp, int k, int colour) {
  const std::ptrdiff_t sy = level.stride_y;
  const std::ptrdiff_t sz = level.stride_z;
  const Scalar* __restrict wx = level.lower_conductance[0].data();
  const Scalar* __restrict wy = level.lower_conductance[1].data();
  const Scalar* __restrict wz = level.lower_conductance[2].data();
  const Scalar* __restrict inv = level.inverse_diagonal.data();
  const int ny = level.cells.y();
  for (int j = 0; j < ny; ++j) {
    const int row = j + ny * k;
    const std::ptrdiff_t start = static_cast<std::ptrdiff_t>(level.row_start(row));
    const int first_i = level.row_first[static_cast<std::size_t>(row)];
    const std::ptrdiff_t end = start + level.row_end[static_cast<std::size_t>(row)];
    const int first = first_i + ((j + k + colour + first_i) & 1);
    for (std::ptrdiff_t c = start + first; c < end; c += 2) {
      if constexpr (FromZero) {
        xp[c] = bp[c] * inv[c];
      } else {
        xp[c] = (bp[c] + wx[c] * xp[c - 1] + wx[c + 1] * xp[c + 1] + wy[c] * xp[c - sy] +
                 wy[c + sy] * xp[c + sy] + wz[c] * xp[c - sz] + wz[c + sz] * xp[c + sz]) *
                inv[c];
      }
    }
  }
}

} // namespace

template <class Scalar>
void gauss_seidel_sweep(const MultigridLevel<Scalar>& level, const std::vector<Scalar>& b,
                        std::vector<Scalar>& x, int first_colour, bool from_zero,
                        const Team& team) {
  const int second_colour = 1 - first_colour;
  const Scalar* bp = b.data();
  Scalar* xp = x.data();
  // Wavefront over the planes k of each thread's block [begin, end): the second colour of plane
  // k - 1 follows the first colour of plane k, when all its first-colour neighbours are new and
  // the plane is still in cache. The second colour of a block's first and last planes needs the
  // first colour of the neighbouring blocks, so it waits for the barrier; the first colour of a
  // block's edge planes reads the neighbours' second colour before that barrier, i.e. old values.
  // Every update thus reads the same operands as two separate half sweeps, for any block split.
  const RowRange planes = team.share(level.cells.z());
  for (int k = planes.begin; k < planes.end; ++k) {
    if (from_zero) {
      gauss_seidel_plane<true>(level, bp, xp, k, first_colour);
    } else {
      gauss_seidel_plane<false>(level, bp, xp, k, first_colour);
    }
    if (k - 1 > planes.begin) {
      gauss_seidel_plane<false>(level, bp, xp, k - 1, second_colour);
    }
  }
  team.barrier();
  if (planes.begin < planes.end) {
    gauss_seidel_plane<false>(level, bp, xp, planes.begin, second_colour);
  }
  if (planes.end - 1 > planes.begin) {
    gauss_seidel_plane<false>(level, bp, xp, planes.end - 1, second_colour);
  }
  team.barrier();
}

template struct MultigridLevel<double>;
template struct MultigridLevel<float>;
template void apply(const MultigridLevel<double>&, const std::vector<double>&, std::vector<double>&,
                    RowRange, std::vector<double>*);
template void residual_and_norm(const MultigridLevel<double>&, const std::vector<double>&,
                                const std::vector<double>&, std::vector<double>&,
                                std::vector<double>&, RowRange);
template void gauss_seidel_sweep(const MultigridLevel<float>&, const std::vector<float>&,
                                 std::vector<float>&, int, bool, const Team&);
template void gauss_seidel_sweep(const MultigridLevel<double>&, const std::vector<double>&,
                                 std::vector<double>&, int, bool, const Team&);

} // namespace sloshkit::vof::detail
