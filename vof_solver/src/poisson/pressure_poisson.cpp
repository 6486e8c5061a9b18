// The pressure Poisson problem of the projection step on the FAVOR cut-cell grid
// (pressure_poisson.hpp): sum_f a_f beta_f (p_nb - p_c) h = rhs_c per open cell, walls (a_f = 0)
// are homogeneous Neumann. This file sets up the unknowns and connected regions, makes the
// right-hand side compatible, fixes the gauge, checks convergence and dispatches to the linear
// solver chosen in PoissonOptions (docs/pressure_poisson.md: the measurements behind the default).

#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include "deterministic_sum.hpp"
#include "multigrid.hpp"
#include "multigrid_level.hpp"
#include "pressure_poisson_cg.hpp"
#include "pressure_poisson_sparse.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace sloshkit::vof {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::size_t to_size(int value) {
  return static_cast<std::size_t>(value);
}

} // namespace

struct PressurePoissonSolver::Impl {
  Eigen::Vector3i cells;
  PoissonOptions options;
  /// a_f h on every face that couples two unknowns, 0 elsewhere; laid out like the conductances.
  std::array<std::vector<double>, 3> aperture_times_spacing;
  std::vector<std::size_t> padded_of_cell; ///< padded index of each grid cell
  std::vector<int> region_of_padded;       ///< connected region of each unknown, -1 elsewhere
  std::vector<double> open_volume;         ///< open-volume fraction, padded layout
  std::vector<double> region_open_volume;  ///< sum of open-volume fractions per region
  std::vector<unsigned char> grounded;     ///< first unknown of every region (direct methods)
  std::size_t unknowns = 0;
  detail::MultigridLevel<double> finest;
  // The V-cycle in single or double precision (PoissonOptions::single_precision_multigrid).
  std::unique_ptr<detail::Multigrid<float>> multigrid_single;
  std::unique_ptr<detail::Multigrid<double>> multigrid_double;
  detail::Preconditioner precondition;
  std::unique_ptr<detail::SparsePoissonSolver> sparse;
  /// CHOLMOD behind multigrid_cg (PoissonOptions::direct_fallback), built on first use.
  std::unique_ptr<detail::SparsePoissonSolver> fallback;
  bool fallback_factorised = false; ///< fallback holds the current coefficients
  detail::ConjugateGradientWorkspace cg_work;
  std::vector<double> b, x, r, correction, row_partials;
  bool has_coefficients = false;
  double setup_seconds = 0.0;

  Impl(const mesher::CutCellGrid& grid, const PoissonOptions& opts);
  void find_regions();
  /// Scratch of apply_operator (a const call: one solver is not used by two threads at once).
  mutable std::vector<double> operator_input;
  mutable std::vector<double> operator_output;
  double residual_norm();
  int direct_solve(detail::SparsePoissonSolver& solver, double target);
  /// Per region, the sum of value(cell, padded index) over its unknowns; `finite` false if a
  /// value is not finite. Partial sums over fixed blocks of cells added in block order: the same
  /// bits with any thread count.
  template <class Value> std::vector<double> region_sums(Value&& value, bool& finite) const;
};

template <class Value>
std::vector<double> PressurePoissonSolver::Impl::region_sums(Value&& value, bool& finite) const {
  constexpr std::size_t block = detail::sum_block_size;
  const std::size_t regions = region_open_volume.size();
  const std::size_t cell_count = padded_of_cell.size();
  const auto blocks = static_cast<std::ptrdiff_t>((cell_count + block - 1) / block);
  std::vector<double> partial(static_cast<std::size_t>(blocks) * regions, 0.0);
  bool all_finite = true;
#pragma omp parallel for schedule(static) reduction(&& : all_finite)
  for (std::ptrdiff_t block_index = 0; block_index < blocks; ++block_index) {
    double* sum = partial.data() + static_cast<std::size_t>(block_index) * regions;
    const std::size_t begin = static_cast<std::size_t>(block_index) * block;
    for (std::size_t cell = begin; cell < std::min(cell_count, begin + block); ++cell) {
      const std::size_t c = padded_of_cell[cell];
      if (finest.active[c] != 0) {
        const double v = value(cell, c);
        all_finite = all_finite && std::isfinite(v);
        sum[to_size(region_of_padded[c])] += v;
      }
    }
  }
  finite = all_finite;
  std::vector<double> total(regions, 0.0);
  for (std::ptrdiff_t block_index = 0; block_index < blocks; ++block_index) {
    for (std::size_t region = 0; region < regions; ++region) {
      total[region] += partial[static_cast<std::size_t>(block_index) * regions + region];
    }
  }
  return total;
}

/// Solves with an assembled solver, then refines on the full residual: the grounded rows are left
/// out of the assembled system, so its residual can sit slightly above the full one.
int PressurePoissonSolver::Impl::direct_solve(detail::SparsePoissonSolver& solver, double target) {
  int iterations = solver.solve(b, x);
  for (int pass = 0; pass < 2 && residual_norm() > target; ++pass) {
    std::fill(correction.begin(), correction.end(), 0.0);
    iterations += solver.solve(r, correction);
    for (std::size_t c = 0; c < x.size(); ++c) {
      x[c] += correction[c];
    }
  }
  return iterations;
}

PressurePoissonSolver::Impl::Impl(const mesher::CutCellGrid& grid, const PoissonOptions& opts)
    : cells(grid.cells), options(opts), finest(grid.cells) {
  if ((grid.cells.array() < 1).any() || !(grid.spacing > 0.0)) {
    throw std::invalid_argument(
        "PressurePoissonSolver: the grid needs at least one cell per axis and a positive spacing");
  }
  if (grid.open_volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument(
        "PressurePoissonSolver: grid.open_volume_fraction must have grid.cell_count() entries");
  }
  for (int d = 0; d < 3; ++d) {
    if (grid.open_area_fraction[to_size(d)].size() != grid.face_count(d)) {
      throw std::invalid_argument("PressurePoissonSolver: grid.open_area_fraction[d] must have "
                                  "grid.face_count(d) entries");
    }
  }
  if (!(options.relative_tolerance > 0.0 && options.relative_tolerance < 1.0)) {
    throw std::invalid_argument("PoissonOptions::relative_tolerance must lie in (0, 1)");
  }
  if (options.max_iterations < 1) {
    throw std::invalid_argument("PoissonOptions::max_iterations must be at least 1");
  }

  padded_of_cell.resize(grid.cell_count());
  open_volume.assign(finest.padded_size, 0.0);
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t cell = grid.cell_index(i, j, k);
        const std::size_t c = finest.index(i, j, k);
        padded_of_cell[cell] = c;
        const double v = grid.open_volume_fraction[cell];
        if (!(v >= 0.0 && v <= 1.0)) {
          throw std::invalid_argument(
              "PressurePoissonSolver: open_volume_fraction must lie in [0, 1]");
        }
        if (v > 0.0) {
          finest.active[c] = 1;
          open_volume[c] = v;
          ++unknowns;
        }
      }
    }
  }
  const std::array<std::ptrdiff_t, 3> stride{1, finest.stride_y, finest.stride_z};
  for (int d = 0; d < 3; ++d) {
    auto& geometric = aperture_times_spacing[to_size(d)];
    geometric.assign(finest.padded_size, 0.0);
    const auto& aperture = grid.open_area_fraction[to_size(d)];
    for (int k = 0; k < cells.z(); ++k) {
      for (int j = 0; j < cells.y(); ++j) {
        for (int i = 0; i < cells.x(); ++i) {
          if (Eigen::Vector3i(i, j, k)[d] == 0) {
            continue; // the domain boundary is a wall
          }
          const std::size_t c = finest.index(i, j, k);
          const double a = aperture[grid.face_index(d, i, j, k)];
          if (!(a >= 0.0 && a <= 1.0)) {
            throw std::invalid_argument(
                "PressurePoissonSolver: open_area_fraction must lie in [0, 1]");
          }
          const std::size_t lower = c - static_cast<std::size_t>(stride[to_size(d)]);
          if (a > 0.0 && finest.active[c] != 0 && finest.active[lower] != 0) {
            geometric[c] = a * grid.spacing;
          }
        }
      }
    }
  }
  find_regions();

  // The structure the solvers are built on: conductances = a_f h (beta = 1) until the first update.
  finest.lower_conductance = aperture_times_spacing;
  finest.update_diagonal();
  finest.update_row_spans();
  if (options.method == PoissonMethod::multigrid_cg && options.single_precision_multigrid) {
    multigrid_single = std::make_unique<detail::Multigrid<float>>(
        finest, options.coarsest_max_unknowns, options.smoothing_sweeps,
        options.coarse_correction_scale);
    precondition = [this](const std::vector<double>& in, std::vector<double>& out,
                          const detail::Team& team) {
      multigrid_single->precondition(in, out, team);
    };
  } else if (options.method == PoissonMethod::multigrid_cg) {
    multigrid_double = std::make_unique<detail::Multigrid<double>>(
        finest, options.coarsest_max_unknowns, options.smoothing_sweeps,
        options.coarse_correction_scale);
    precondition = [this](const std::vector<double>& in, std::vector<double>& out,
                          const detail::Team& team) {
      multigrid_double->precondition(in, out, team);
    };
  } else {
    sparse = detail::make_sparse_poisson_solver(options, finest, grounded);
  }
  b.assign(finest.padded_size, 0.0);
  x.assign(finest.padded_size, 0.0);
  r.assign(finest.padded_size, 0.0);
  correction.assign(finest.padded_size, 0.0);
}

void PressurePoissonSolver::Impl::find_regions() {
  region_of_padded.assign(finest.padded_size, -1);
  grounded.assign(finest.padded_size, 0);
  const std::array<std::ptrdiff_t, 3> stride{1, finest.stride_y, finest.stride_z};
  std::vector<std::size_t> stack;
  int regions = 0;
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t seed = finest.index(i, j, k);
        if (finest.active[seed] == 0 || region_of_padded[seed] >= 0) {
          continue;
        }
        grounded[seed] = 1;
        region_of_padded[seed] = regions;
        region_open_volume.push_back(0.0);
        stack.assign(1, seed);
        while (!stack.empty()) {
          const std::size_t c = stack.back();
          stack.pop_back();
          region_open_volume.back() += open_volume[c];
          for (std::size_t d = 0; d < 3; ++d) {
            const std::size_t lower = c - static_cast<std::size_t>(stride[d]);
            const std::size_t upper = c + static_cast<std::size_t>(stride[d]);
            if (aperture_times_spacing[d][c] > 0.0 && region_of_padded[lower] < 0) {
              region_of_padded[lower] = regions;
              stack.push_back(lower);
            }
            if (aperture_times_spacing[d][upper] > 0.0 && region_of_padded[upper] < 0) {
              region_of_padded[upper] = regions;
              stack.push_back(upper);
            }
          }
        }
        ++regions;
      }
    }
  }
}

double PressurePoissonSolver::Impl::residual_norm() {
  const int rows = finest.row_count();
  row_partials.resize(static_cast<std::size_t>(rows));
#pragma omp parallel if (rows >= detail::parallel_min_rows)
  detail::residual_and_norm(finest, b, x, r, row_partials, detail::Team::current().share(rows));
  return std::sqrt(detail::sum_in_row_order(row_partials));
}

PressurePoissonSolver::PressurePoissonSolver(const mesher::CutCellGrid& grid,
                                             PoissonOptions options)
    : impl_(std::make_unique<Impl>(grid, options)) {}

PressurePoissonSolver::~PressurePoissonSolver() = default;
PressurePoissonSolver::PressurePoissonSolver(PressurePoissonSolver&&) noexcept = default;
PressurePoissonSolver& PressurePoissonSolver::operator=(PressurePoissonSolver&&) noexcept = default;

void PressurePoissonSolver::set_face_coefficients(
    const std::array<std::vector<double>, 3>& beta_face) {
  const auto start = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  const Eigen::Vector3i n = s.cells;
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3i extent = n + Eigen::Vector3i::Unit(d);
    const std::size_t count = static_cast<std::size_t>(extent.x()) *
                              static_cast<std::size_t>(extent.y()) *
                              static_cast<std::size_t>(extent.z());
    if (beta_face[to_size(d)].size() != count) {
      std::ostringstream message;
      message << "PressurePoissonSolver::set_face_coefficients: beta_face[" << d << "] has "
              << beta_face[to_size(d)].size() << " entries, grid.face_count(" << d
              << ") = " << count;
      throw std::invalid_argument(message.str());
    }
  }
  const int rows = s.finest.row_count();
  std::vector<unsigned char> bad_row(to_size(rows), 0);
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3i extent = n + Eigen::Vector3i::Unit(d);
    const double* beta = beta_face[to_size(d)].data();
    const double* geometric = s.aperture_times_spacing[to_size(d)].data();
    double* w = s.finest.lower_conductance[to_size(d)].data();
#pragma omp parallel for schedule(static)
    for (int row = 0; row < rows; ++row) {
      const int j = row % n.y();
      const int k = row / n.y();
      const std::size_t start_padded = s.finest.row_start(row);
      const std::size_t start_face =
          static_cast<std::size_t>(extent.x()) *
          (static_cast<std::size_t>(j) +
           static_cast<std::size_t>(extent.y()) * static_cast<std::size_t>(k));
      for (int i = 0; i < n.x(); ++i) {
        const std::size_t c = start_padded + to_size(i);
        const double value = beta[start_face + to_size(i)];
        if (geometric[c] > 0.0 && !(value > 0.0 && std::isfinite(value))) {
          bad_row[to_size(row)] = 1;
        }
        w[c] = geometric[c] * value;
      }
    }
    for (int row = 0; row < rows; ++row) {
      if (bad_row[to_size(row)] != 0) {
        std::ostringstream message;
        message << "PressurePoissonSolver::set_face_coefficients: beta_face[" << d
                << "] must be finite and > 0 (1/rho, m^3/kg) on every open face; bad value in "
                   "the x-line j = "
                << row % n.y() << ", k = " << row / n.y();
        throw PoissonSolverError(message.str(), PoissonReport{});
      }
    }
  }
  s.finest.update_diagonal();
  if (s.multigrid_single) {
    s.multigrid_single->update(s.finest);
  } else if (s.multigrid_double) {
    s.multigrid_double->update(s.finest);
  } else {
    s.sparse->update(s.finest);
  }
  s.fallback_factorised = false;
  s.has_coefficients = true;
  s.setup_seconds = seconds_since(start);
}

PoissonReport PressurePoissonSolver::solve(const std::vector<double>& rhs,
                                           std::vector<double>& pressure) {
  const auto start = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  if (!s.has_coefficients) {
    throw std::logic_error(
        "PressurePoissonSolver::solve: call set_face_coefficients before the first solve");
  }
  const std::size_t cell_count = s.padded_of_cell.size();
  if (rhs.size() != cell_count) {
    throw std::invalid_argument("PressurePoissonSolver::solve: rhs must have grid.cell_count() "
                                "entries");
  }
  if (!pressure.empty() && pressure.size() != cell_count) {
    throw std::invalid_argument("PressurePoissonSolver::solve: pressure must be empty or have "
                                "grid.cell_count() entries (initial guess)");
  }
  PoissonReport report;
  report.setup_seconds = s.setup_seconds;

  // Compatibility: per region, remove sum(rhs) as a uniform source per open volume. The SPD form
  // solves A x = b with A = -L, b = -rhs.
  const std::size_t regions = s.region_open_volume.size();
  bool finite = true;
  const std::vector<double> region_sum =
      s.region_sums([&](std::size_t cell, std::size_t) { return rhs[cell]; }, finite);
  if (!finite) {
    throw PoissonSolverError("PressurePoissonSolver::solve: rhs must be finite", report);
  }
  for (std::size_t region = 0; region < regions; ++region) {
    report.rhs_incompatibility = std::max(report.rhs_incompatibility, std::abs(region_sum[region]));
  }
  const auto cells_signed = static_cast<std::ptrdiff_t>(cell_count);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t m = 0; m < cells_signed; ++m) {
    const auto cell = static_cast<std::size_t>(m);
    const std::size_t c = s.padded_of_cell[cell];
    if (s.finest.active[c] != 0) {
      const std::size_t region = to_size(s.region_of_padded[c]);
      s.b[c] = -(rhs[cell] - s.open_volume[c] * region_sum[region] / s.region_open_volume[region]);
      s.x[c] = pressure.empty() ? 0.0 : pressure[cell];
    }
  }
  const double rhs_squared = detail::blocked_sum(cell_count, [&](std::size_t cell) {
    const std::size_t c = s.padded_of_cell[cell];
    return s.finest.active[c] != 0 ? s.b[c] * s.b[c] : 0.0;
  });
  report.rhs_norm = std::sqrt(rhs_squared);
  const double target = s.options.relative_tolerance * report.rhs_norm;

  if (report.rhs_norm == 0.0) {
    std::fill(s.x.begin(), s.x.end(), 0.0);
  } else {
    if (s.precondition) {
      const detail::ConjugateGradientResult cg = detail::preconditioned_conjugate_gradient(
          s.finest, s.precondition, s.b, s.x, target, s.options.max_iterations, s.cg_work);
      report.iterations = cg.iterations;
      report.initial_residual = cg.initial_residual;
      const double cg_residual = s.residual_norm();
      if (s.options.direct_fallback && (cg.breakdown || !(cg_residual <= target))) {
        report.direct_fallback = true;
        report.multigrid_residual = cg_residual;
        if (!s.fallback) {
          PoissonOptions direct_options = s.options;
          direct_options.method = PoissonMethod::cholmod_direct;
          s.fallback = detail::make_sparse_poisson_solver(direct_options, s.finest, s.grounded);
        }
        if (!s.fallback_factorised) {
          s.fallback->update(s.finest);
          s.fallback_factorised = true;
        }
        std::fill(s.x.begin(), s.x.end(), 0.0);
        s.direct_solve(*s.fallback, target);
      }
    } else {
      report.initial_residual = s.residual_norm();
      report.iterations = s.direct_solve(*s.sparse, target);
    }
  }

  // Convergence is judged before the gauge shift: a constant per region is in the operator's null
  // space, so the shift changes the residual only by round-off (seen: 4.098e-14 -> 4.122e-14 on a
  // target of 4.098e-14, which failed a converged solve).
  const double solved_residual = report.rhs_norm == 0.0 ? 0.0 : s.residual_norm();
  // Gauge: zero open-volume-weighted mean per region.
  bool unused_finite = true;
  std::vector<double> region_mean = s.region_sums(
      [&](std::size_t, std::size_t c) { return s.open_volume[c] * s.x[c]; }, unused_finite);
  for (std::size_t region = 0; region < regions; ++region) {
    region_mean[region] /= s.region_open_volume[region];
  }
  pressure.resize(cell_count);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t m = 0; m < cells_signed; ++m) {
    const auto cell = static_cast<std::size_t>(m);
    const std::size_t c = s.padded_of_cell[cell];
    if (s.finest.active[c] != 0) {
      s.x[c] -= region_mean[to_size(s.region_of_padded[c])];
    }
    pressure[cell] = s.x[c];
  }
  report.final_residual = s.residual_norm();
  report.converged = std::isfinite(report.final_residual) && solved_residual <= target;
  report.solve_seconds = seconds_since(start);
  if (!report.converged) {
    std::ostringstream message;
    message << "pressure Poisson solve did not converge: residual " << solved_residual << " > "
            << s.options.relative_tolerance << " x ||rhs|| = " << target << " after "
            << report.iterations << " iterations (initial residual " << report.initial_residual
            << ", cap " << s.options.max_iterations << ")";
    if (report.direct_fallback) {
      message << "; multigrid CG gave up at residual " << report.multigrid_residual
              << " and the CHOLMOD fallback missed the tolerance too";
    }
    throw PoissonSolverError(message.str(), report);
  }
  return report;
}

void PressurePoissonSolver::apply_operator(const std::vector<double>& pressure,
                                           std::vector<double>& result) const {
  const Impl& s = *impl_;
  const std::size_t cell_count = s.padded_of_cell.size();
  if (pressure.size() != cell_count) {
    throw std::invalid_argument(
        "PressurePoissonSolver::apply_operator: pressure must have grid.cell_count() entries");
  }
  if (!s.has_coefficients) {
    throw std::logic_error(
        "PressurePoissonSolver::apply_operator: call set_face_coefficients first");
  }
  // Scratch kept between calls, so no per-call allocation and zero fill: the padding layer and
  // the product outside the unknowns' row spans stay 0 from the first allocation.
  std::vector<double>& padded = s.operator_input;
  std::vector<double>& product = s.operator_output;
  padded.resize(s.finest.padded_size, 0.0);
  product.resize(s.finest.padded_size, 0.0);
  result.resize(cell_count);
  const auto cells_signed = static_cast<std::ptrdiff_t>(cell_count);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t m = 0; m < cells_signed; ++m) {
      const auto cell = static_cast<std::size_t>(m);
      const std::size_t c = s.padded_of_cell[cell];
      padded[c] = s.finest.active[c] != 0 ? pressure[cell] : 0.0;
    }
    detail::apply(s.finest, padded, product, detail::Team::current().share(s.finest.row_count()));
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::ptrdiff_t m = 0; m < cells_signed; ++m) {
      const auto cell = static_cast<std::size_t>(m);
      result[cell] = -product[s.padded_of_cell[cell]];
    }
  }
}

std::size_t PressurePoissonSolver::unknown_count() const {
  return impl_->unknowns;
}

int PressurePoissonSolver::region_count() const {
  return static_cast<int>(impl_->region_open_volume.size());
}

int PressurePoissonSolver::multigrid_levels() const {
  if (impl_->multigrid_single) {
    return impl_->multigrid_single->level_count();
  }
  return impl_->multigrid_double ? impl_->multigrid_double->level_count() : 0;
}

} // namespace sloshkit::vof
