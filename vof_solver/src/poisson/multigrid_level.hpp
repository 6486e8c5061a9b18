#pragma once
// One level of the cell-centred Poisson operator in SPD form, A = -L:
//   (A x)_c = D_c x_c - sum over the 6 faces f of w_f x_nb = sum_f w_f (x_c - x_nb),
// D_c = sum_f w_f, with face conductances w_f = a_f beta_f h on the finest level
// (pressure_poisson.hpp) and the aggregated sums on coarser levels (multigrid.cpp). The kernels
// used by the multigrid V-cycle and by conjugate gradients live here: matrix-vector product,
// residual, red-black Gauss-Seidel, and dot products with a fixed reduction order. Scalar is double
// for the CG operator and float for the multigrid preconditioner (half the memory traffic; CG in
// double keeps the final accuracy).
//
// Products are evaluated in flux form sum_f w_f (x_c - x_nb): pressure differences are small where
// beta is large (the gas), so the residual's round-off is eps |w (x_c - x_nb)| rather than
// eps D_c |x_c|; at a density ratio of 830 this is what makes a relative residual of 1e-10
// attainable.
//
// Arrays are padded with one ghost layer on every side, so the 7-point stencil needs no bounds
// checks; ghost cells and cells that are not unknowns have zero conductances, zero diagonal and
// hold 0. Loops run over each x-line's span of unknowns only.
//
// Threads: the whole CG solve, V-cycles included, is one OpenMP parallel region (a fork per kernel
// cost more than the kernels on the 3 mm tank: about 400 forks per step). The kernels below are
// therefore serial over a range of rows; the callers give each thread of the team its static share
// (Team::share) and meet at explicit barriers. Every entry is written by one thread only and every
// reduction leaves per-row partials that are summed in row order, so results are bit-identical
// for any OpenMP thread count.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace sloshkit::vof::detail {

/// Levels with fewer x-lines run on one thread: the barriers would cost more than the loop (and on
/// a shared machine every barrier risks waiting for a descheduled thread).
constexpr int parallel_min_rows = 256;

/// Rows [begin, end) of a level.
struct RowRange {
  int begin = 0;
  int end = 0;
};

/// The threads that run a collective kernel together: the current OpenMP team, or one thread
/// alone (which then runs everything and skips the barriers).
struct Team {
  int thread = 0;
  int threads = 1;

  /// The team of the enclosing parallel region (one thread outside any).
  static Team current();
  static Team alone() { return {}; }
  /// This thread's share [begin, end) of `count` items under a static split.
  RowRange share(int count) const {
    return {static_cast<int>(static_cast<long long>(count) * thread / threads),
            static_cast<int>(static_cast<long long>(count) * (thread + 1) / threads)};
  }
  /// Waits for the whole team (nothing to wait for alone).
  void barrier() const;
};

template <class Scalar> struct MultigridLevel {
  Eigen::Vector3i cells = Eigen::Vector3i::Zero(); ///< interior cells along x, y, z
  std::ptrdiff_t stride_y = 0;                     ///< padded index step for j + 1
  std::ptrdiff_t stride_z = 0;                     ///< padded index step for k + 1
  std::size_t padded_size = 0;
  /// lower_conductance[d][c]: conductance of the face between cell c and its lower neighbour in
  /// direction d (0 on walls, at the domain boundary and in ghosts).
  std::array<std::vector<Scalar>, 3> lower_conductance;
  std::vector<Scalar> diagonal;         ///< D_c
  std::vector<Scalar> inverse_diagonal; ///< 1 / D_c, 0 where D_c = 0 (not an unknown, or isolated)
  std::vector<unsigned char> active;    ///< 1 for unknowns
  std::vector<int> row_first, row_end;  ///< per x-line: i range [first, end) holding all unknowns

  MultigridLevel() = default;
  explicit MultigridLevel(const Eigen::Vector3i& interior_cells);

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i + 1) +
           static_cast<std::size_t>(stride_y) * static_cast<std::size_t>(j + 1) +
           static_cast<std::size_t>(stride_z) * static_cast<std::size_t>(k + 1);
  }
  /// Rows are the x-lines (j, k); row r has j = r % ny, k = r / ny.
  int row_count() const { return cells.y() * cells.z(); }
  std::size_t row_start(int row) const { return index(0, row % cells.y(), row / cells.y()); }

  /// row_first / row_end from the active flags (call after setting them).
  void update_row_spans();
  /// diagonal and inverse_diagonal from the conductances.
  void update_diagonal();
  /// Same structure and values converted from another precision.
  template <class Other> void assign_from(const MultigridLevel<Other>& other);
};

/// y = A x on the rows of `rows`; with `partials`, also partials[row] = sum over the row of
/// x_c y_c (in double).
template <class Scalar>
void apply(const MultigridLevel<Scalar>& level, const std::vector<Scalar>& x,
           std::vector<Scalar>& y, RowRange rows, std::vector<double>* partials = nullptr);
/// r = b - A x and partials[row] = sum over the row of r_c^2 (in double), on the rows of `rows`.
template <class Scalar>
void residual_and_norm(const MultigridLevel<Scalar>& level, const std::vector<Scalar>& b,
                       const std::vector<Scalar>& x, std::vector<Scalar>& r,
                       std::vector<double>& partials, RowRange rows);
/// One red-black Gauss-Seidel sweep, the cells with (i + j + k) % 2 == first_colour, then the
/// others, by the whole team (a collective call: every thread of `team` calls it; x is complete
/// for every thread on return). With `from_zero` the sweep starts from x = 0 without reading x:
/// the first colour is b / D, so x needs no zero fill (its spans are all written; entries outside
/// them must hold 0, as they do from allocation).
template <class Scalar>
void gauss_seidel_sweep(const MultigridLevel<Scalar>& level, const std::vector<Scalar>& b,
                        std::vector<Scalar>& x, int first_colour, bool from_zero, const Team& team);
/// Sum of per-row partials in row order (the same bits for any split of the rows).
double sum_in_row_order(const std::vector<double>& partials);

template <class Scalar>
template <class Other>
void MultigridLevel<Scalar>::assign_from(const MultigridLevel<Other>& other) {
  cells = other.cells;
  stride_y = other.stride_y;
  stride_z = other.stride_z;
  padded_size = other.padded_size;
  // Element-wise conversions, in parallel: this runs once per projection.
  // (`to` has from's size: resized before the parallel region.)
  auto convert = [](const std::vector<Other>& from, std::vector<Scalar>& to) {
    const auto count = static_cast<std::ptrdiff_t>(from.size());
#pragma omp for schedule(static)
    for (std::ptrdiff_t c = 0; c < count; ++c) {
      to[static_cast<std::size_t>(c)] = static_cast<Scalar>(from[static_cast<std::size_t>(c)]);
    }
  };
  for (std::size_t d = 0; d < 3; ++d) {
    lower_conductance[d].resize(other.lower_conductance[d].size());
  }
  diagonal.resize(other.diagonal.size());
  inverse_diagonal.resize(padded_size);
  const auto padded = static_cast<std::ptrdiff_t>(padded_size);
#pragma omp parallel
  {
    for (std::size_t d = 0; d < 3; ++d) {
      convert(other.lower_conductance[d], lower_conductance[d]);
    }
    convert(other.diagonal, diagonal); // implicit barrier: the diagonal is complete below
#pragma omp for schedule(static)
    for (std::ptrdiff_t m = 0; m < padded; ++m) {
      const auto c = static_cast<std::size_t>(m);
      inverse_diagonal[c] = diagonal[c] > Scalar(0) ? Scalar(1) / diagonal[c] : Scalar(0);
    }
  }
  active = other.active;
  row_first = other.row_first;
  row_end = other.row_end;
}

} // namespace sloshkit::vof::detail
