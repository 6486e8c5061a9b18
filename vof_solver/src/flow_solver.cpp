// One time step of the two-phase incompressible Navier-Stokes equations in the body frame B:
//
//   rho (du/dt + div(u u)) = -grad p + div(mu (grad u + grad u^T)) + rho a(r, u)
//                            + sigma kappa grad c,  div u = 0,
//   dc/dt + div(c u) = 0,   rho = rho_g + (rho_l - rho_g) c,   a = g - [a_O + w' x r + w x (w x r)
//   + 2 w x u]   (DESIGN.md "Frames and equations"); the capillary force in balanced-force form
//   with height-function curvature (surface_tension.hpp; Francois et al. 2006, Popinet 2009).
//
// MAC grid: c, p at cell centres, the normal velocity on faces (FAVOR cut cells: apertures weight
// the face fluxes, open-volume fractions the cell balances; Hirt & Sicilian 1985). The step
// (Arrufat et al. 2021 JCP 439:110377, Algorithm 1, with explicit viscosity):
//   0. dt = min(dt_max, advective CFL, viscous, body-force, capillary limits)
//   1. F_visc(u^n, mu(c^n)), a_f(u^n) on the faces
//   2. three split sweeps d (Weymouth & Yue 2010, order rotating with the step index): advect c
//   and,
//      with the same mass fluxes, the face momentum (momentum_transport.hpp) -> c^{n+1}, M^{n+1},
//      u~
//   3. u* = u~ + dt (F_visc / M^{n+1} + a_f + beta_f sigma kappa_f (c_R - c_L) / h) with kappa
//      from c^{n+1}   (balanced-force: a_f and the capillary term beside grad p / rho_f)
//   4. projection: sum_f a_f h beta_f (p_nb - p_c) = sum_f a_f h^2 u*_out / dt, beta_f = 2 /
//      (rho_L + rho_R),
//      solved for the increment p^{n+1} - p^n, u^{n+1} = u* - dt beta_f (p_R - p_L) / h
//   5. wall loads and the momentum-balance force, -(P^{n+1} - P^n)/dt + F_body
// The state passed in is only overwritten after every check has passed.

#include "sloshkit/vof_solver/flow_solver.hpp"

#include "body_acceleration.hpp"
#include "mac_geometry.hpp"
#include "momentum_transport.hpp"
#include "surface_tension.hpp"
#include "viscous_stress.hpp"
#include "wall_loads.hpp"

#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace sloshkit::vof {

using detail::FaceArray;

const char* to_string(TimeStepLimit limit) {
  switch (limit) {
  case TimeStepLimit::caller_maximum:
    return "caller maximum";
  case TimeStepLimit::advective:
    return "advective CFL";
  case TimeStepLimit::viscous:
    return "viscous";
  case TimeStepLimit::body_force:
    return "body force";
  case TimeStepLimit::capillary:
    return "capillary";
  }
  return "unknown";
}

struct FlowSolver::Impl {
  mesher::CutCellGrid grid;
  Fluids fluids;
  SolverOptions options;
  detail::MacGeometry mac;
  PressurePoissonSolver poisson;

  // Work arrays, kept across steps to avoid reallocation.
  std::vector<double> c;
  std::vector<double> indicator;
  std::vector<double> cell_mass;
  std::vector<double> viscosity;
  std::vector<double> liquid_flux;
  std::vector<double> mass_flux;
  std::vector<double> rhs;
  std::vector<double> pressure;
  std::vector<double> increment;
  std::vector<double> operator_result;
  FaceArray velocity;
  FaceArray scratch;
  FaceArray mass_before;
  FaceArray mass_after;
  FaceArray viscous_force;
  FaceArray acceleration;
  FaceArray capillary;
  FaceArray beta;
  FaceArray edge_viscosity;

  Impl(mesher::CutCellGrid g, Fluids f, SolverOptions o)
      : grid(std::move(g)), fluids(f), options(o), mac(detail::make_mac_geometry(grid)),
        poisson(grid, o.poisson) {}

  Eigen::Vector3d momentum(const FaceArray& mass, const FaceArray& u) const {
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      const Eigen::Vector3i n = grid.face_extent(e);
      std::vector<double> slab(static_cast<std::size_t>(n.z()), 0.0);
      const std::size_t per_slab =
          static_cast<std::size_t>(n.x()) * static_cast<std::size_t>(n.y());
#pragma omp parallel for schedule(static)
      for (int k = 0; k < n.z(); ++k) {
        double sum = 0.0;
        const std::size_t begin = per_slab * static_cast<std::size_t>(k);
        for (std::size_t f = begin; f < begin + per_slab; ++f) {
          sum += mass[ue][f] * u[ue][f];
        }
        slab[static_cast<std::size_t>(k)] = sum;
      }
      total[e] = detail::ordered_sum(slab, 0.0);
    }
    return total;
  }

  void check_state(const FluidState& state) const {
    if (state.volume_fraction.size() != grid.cell_count() ||
        state.pressure.size() != grid.cell_count()) {
      throw std::invalid_argument("FlowSolver::step: volume_fraction and pressure must have "
                                  "grid.cell_count() entries");
    }
    for (int d = 0; d < 3; ++d) {
      if (state.face_velocity[static_cast<std::size_t>(d)].size() != grid.face_count(d)) {
        throw std::invalid_argument("FlowSolver::step: face_velocity[d] must have "
                                    "grid.face_count(d) entries");
      }
    }
  }
};

FlowSolver::FlowSolver(mesher::CutCellGrid grid, Fluids fluids, SolverOptions options) {
  if (!(grid.spacing > 0.0) || grid.open_volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("FlowSolver: the grid needs spacing > 0 and one open-volume "
                                "fraction per cell");
  }
  if (!(fluids.liquid_density > 0.0) || !(fluids.gas_density > 0.0) ||
      !(fluids.liquid_viscosity >= 0.0) || !(fluids.gas_viscosity >= 0.0) ||
      !(fluids.surface_tension >= 0.0)) {
    throw std::invalid_argument("FlowSolver: densities must be > 0, viscosities and surface "
                                "tension >= 0");
  }
  if (!(fluids.contact_angle >= 0.0 && fluids.contact_angle <= 3.14159265358979323846)) {
    throw std::invalid_argument("FlowSolver: contact_angle must lie in [0, pi] rad (measured "
                                "through the liquid)");
  }
  if (!(options.advective_cfl > 0.0 && options.advective_cfl <= 0.5)) {
    throw std::invalid_argument("FlowSolver: advective_cfl must be in (0, 0.5] (the split VOF "
                                "sweeps are bounded up to 0.5)");
  }
  if (!(options.viscous_safety > 0.0 && options.viscous_safety <= 1.0) ||
      !(options.body_force_safety > 0.0 && options.body_force_safety <= 1.0)) {
    throw std::invalid_argument("FlowSolver: viscous_safety and body_force_safety must be in "
                                "(0, 1]");
  }
  impl_ = std::make_unique<Impl>(std::move(grid), fluids, options);
}

FlowSolver::~FlowSolver() = default;
FlowSolver::FlowSolver(FlowSolver&&) noexcept = default;
FlowSolver& FlowSolver::operator=(FlowSolver&&) noexcept = default;

const mesher::CutCellGrid& FlowSolver::grid() const {
  return impl_->grid;
}
const Fluids& FlowSolver::fluids() const {
  return impl_->fluids;
}
const SolverOptions& FlowSolver::options() const {
  return impl_->options;
}

FluidState FlowSolver::make_state(std::vector<double> volume_fraction) const {
  const mesher::CutCellGrid& grid = impl_->grid;
  if (volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("FlowSolver::make_state: need one volume fraction per cell");
  }
  for (std::size_t c = 0; c < volume_fraction.size(); ++c) {
    if (!(volume_fraction[c] >= 0.0 && volume_fraction[c] <= 1.0)) {
      throw std::invalid_argument("FlowSolver::make_state: volume fractions must lie in [0, 1]");
    }
    if (!(grid.open_volume_fraction[c] > 0.0)) {
      volume_fraction[c] = 0.0;
    }
  }
  FluidState state;
  state.volume_fraction = std::move(volume_fraction);
  for (int d = 0; d < 3; ++d) {
    state.face_velocity[static_cast<std::size_t>(d)].assign(grid.face_count(d), 0.0);
  }
  state.pressure.assign(grid.cell_count(), 0.0);
  return state;
}

double FlowSolver::liquid_volume(const FluidState& state) const {
  return vof::liquid_volume(impl_->grid, state.volume_fraction);
}

double FlowSolver::fluid_mass(const FluidState& state) const {
  std::vector<double> mass;
  detail::compute_cell_masses(impl_->grid, state.volume_fraction, impl_->fluids.liquid_density,
                              impl_->fluids.gas_density, mass);
  double total = 0.0;
  for (double m : mass) {
    total += m;
  }
  return total;
}

Eigen::Vector3d FlowSolver::fluid_momentum(const FluidState& state) const {
  std::vector<double> mass;
  FaceArray face_mass;
  detail::compute_cell_masses(impl_->grid, state.volume_fraction, impl_->fluids.liquid_density,
                              impl_->fluids.gas_density, mass);
  detail::compute_face_masses(impl_->grid, impl_->mac, mass, face_mass);
  return impl_->momentum(face_mass, state.face_velocity);
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The first non-finite or runaway value, described for the error message; empty if none.
std::string find_bad_value(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                           const FaceArray& velocity, const std::vector<double>& pressure,
                           double max_velocity) {
  std::ostringstream message;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& u = velocity[static_cast<std::size_t>(d)];
    for (std::size_t f = 0; f < u.size(); ++f) {
      if (!std::isfinite(u[f]) || std::abs(u[f]) > max_velocity) {
        message << "face velocity " << u[f] << " m/s on face " << f << " normal to axis " << d
                << " (limit " << max_velocity << " m/s)";
        return message.str();
      }
    }
  }
  for (std::size_t n = 0; n < grid.cell_count(); ++n) {
    if (!std::isfinite(c[n]) || c[n] < -1e-9 || c[n] > 1.0 + 1e-9) {
      message << "volume fraction " << c[n] << " in cell " << n;
      return message.str();
    }
    if (!std::isfinite(pressure[n])) {
      message << "pressure " << pressure[n] << " in cell " << n;
      return message.str();
    }
  }
  return {};
}

} // namespace

StepReport FlowSolver::step(FluidState& state, const FrameMotion& frame, double dt_max) {
  Impl& s = *impl_;
  const mesher::CutCellGrid& grid = s.grid;
  const Fluids& fluids = s.fluids;
  const double h = grid.spacing;
  if (!(dt_max > 0.0) || !std::isfinite(dt_max)) {
    throw std::invalid_argument("FlowSolver::step: dt_max must be finite and > 0");
  }
  s.check_state(state);
  const Clock::time_point start = Clock::now();
  StepReport report;

  // 0. Properties at the step start and the time step.
  detail::compute_cell_masses(grid, state.volume_fraction, fluids.liquid_density,
                              fluids.gas_density, s.cell_mass);
  detail::compute_face_masses(grid, s.mac, s.cell_mass, s.mass_before);
  detail::compute_cell_viscosity(state.volume_fraction, fluids, s.viscosity);
  detail::compute_edge_viscosity(grid, s.viscosity, s.edge_viscosity);
  const Eigen::Vector3d momentum_before = s.momentum(s.mass_before, state.face_velocity);
  const double volume_before = vof::liquid_volume(grid, state.volume_fraction);

  constexpr double infinity = std::numeric_limits<double>::infinity();
  std::array<double, 5>& limit = report.limit_dt;
  limit.fill(infinity);
  limit[static_cast<std::size_t>(TimeStepLimit::caller_maximum)] = dt_max;
  const double courant_per_second = max_sweep_courant_number(grid, state.face_velocity, 1.0);
  if (courant_per_second > 0.0) {
    limit[static_cast<std::size_t>(TimeStepLimit::advective)] =
        s.options.advective_cfl / courant_per_second;
  }
  limit[static_cast<std::size_t>(TimeStepLimit::viscous)] =
      detail::viscous_time_step_limit(grid, s.mac, s.viscosity, s.edge_viscosity, s.options.wall,
                                      s.mass_before, s.options.viscous_safety);
  const double body = detail::max_position_acceleration(grid, frame);
  if (body > 0.0) {
    limit[static_cast<std::size_t>(TimeStepLimit::body_force)] =
        s.options.body_force_safety * std::sqrt(h / body);
  }
  if (fluids.surface_tension > 0.0) {
    // Brackbill, Kothe & Zemach 1992: dt <= sqrt((rho_l + rho_g) h^3 / (2 pi sigma)).
    limit[static_cast<std::size_t>(TimeStepLimit::capillary)] =
        std::sqrt((fluids.liquid_density + fluids.gas_density) * h * h * h /
                  (2.0 * 3.14159265358979323846 * fluids.surface_tension));
  }
  const auto active =
      static_cast<std::size_t>(std::min_element(limit.begin(), limit.end()) - limit.begin());
  const double dt = limit[active];
  report.active_limit = static_cast<TimeStepLimit>(active);
  report.dt = dt;
  double max_u = 0.0;
  for (const std::vector<double>& u : state.face_velocity) {
    for (double value : u) {
      max_u = std::max(max_u, std::abs(value));
    }
  }
  report.cfl = max_u * dt / h;

  const double properties_seconds = seconds_since(start);

  // 1. Explicit viscous force and body acceleration from the step-start velocity.
  const Clock::time_point momentum_start = Clock::now();
  detail::compute_viscous_force(grid, s.mac, s.viscosity, s.edge_viscosity, s.options.wall,
                                state.face_velocity, s.viscous_force);
  detail::compute_face_body_acceleration(grid, s.mac, frame, state.face_velocity, s.acceleration);
  double momentum_seconds = seconds_since(momentum_start);

  // 2. Split VOF sweeps with the consistent momentum transport.
  double vof_seconds = 0.0;
  s.c = state.volume_fraction;
  s.velocity = state.face_velocity;
  s.indicator = cell_centred_indicator(state.volume_fraction);
  detail::WallExchange wall_exchange;
  for (int d : sweep_order(static_cast<int>(state.step_index))) {
    const auto ud = static_cast<std::size_t>(d);
    const Clock::time_point vof_start = Clock::now();
    try {
      advect_sweep(grid, d, state.face_velocity[ud], dt, s.indicator, s.c, s.liquid_flux);
    } catch (const std::invalid_argument& error) {
      throw SolverError(std::string("VOF sweep failed: ") + error.what(), state.step_index,
                        state.time, dt);
    }
    vof_seconds += seconds_since(vof_start);

    const Clock::time_point transport_start = Clock::now();
    const std::vector<double>& aperture = grid.open_area_fraction[ud];
    const std::vector<double>& u = state.face_velocity[ud];
    s.mass_flux.resize(s.liquid_flux.size());
    const double area_dt = h * h * dt;
    const auto faces = static_cast<std::ptrdiff_t>(s.liquid_flux.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t n = 0; n < faces; ++n) {
      const auto f = static_cast<std::size_t>(n);
      const double volume = s.mac.open[ud][f] ? aperture[f] * u[f] * area_dt : 0.0;
      s.mass_flux[f] = fluids.liquid_density * s.liquid_flux[f] +
                       fluids.gas_density * (volume - s.liquid_flux[f]);
    }
    detail::compute_cell_masses(grid, s.c, fluids.liquid_density, fluids.gas_density, s.cell_mass);
    detail::compute_face_masses(grid, s.mac, s.cell_mass, s.mass_after);
    const detail::WallExchange exchange =
        detail::transport_momentum_sweep(grid, s.mac, d, s.mass_flux, s.mass_before, s.mass_after,
                                         state.face_velocity, s.velocity, s.scratch);
    wall_exchange.momentum += exchange.momentum;
    wall_exchange.angular_momentum += exchange.angular_momentum;
    s.mass_before.swap(s.mass_after);
    momentum_seconds += seconds_since(transport_start);
  }
  FaceArray& face_mass = s.mass_before; // M^{n+1}

  // 3. Predictor u* with the viscous, body and capillary accelerations.
  const Clock::time_point predictor_start = Clock::now();
  // beta_f = 1 / rho_f with rho_f the mean of the two cells' densities (not M_f / V_f): then a
  // layered density gives a layered rho_f also in cut cells, and rho_f a_f stays a discrete
  // gradient at rest. In uncut cells both are the same number.
  const double density_jump = fluids.liquid_density - fluids.gas_density;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    s.beta[ue].assign(grid.face_count(e), 0.0);
    const Eigen::Vector3i n = grid.face_extent(e);
    const Eigen::Vector3i step = Eigen::Vector3i::Unit(e);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const std::size_t f = grid.face_index(e, i, j, k);
          if (!s.mac.open[ue][f]) {
            continue;
          }
          const double c_left = s.c[grid.cell_index(i - step.x(), j - step.y(), k - step.z())];
          const double c_right = s.c[grid.cell_index(i, j, k)];
          s.beta[ue][f] = 1.0 / (fluids.gas_density + 0.5 * density_jump * (c_left + c_right));
        }
      }
    }
  }
  const bool capillary = fluids.surface_tension > 0.0;
  if (capillary) {
    // Curvature of c^{n+1}: the capillary force and the pressure gradient then act on the same
    // interface with the same beta_f (Francois et al. 2006, sec. 3).
    const CurvatureField kappa = vof::curvature(grid, s.c, fluids.contact_angle);
    detail::compute_surface_tension_acceleration(grid, s.mac, s.c, kappa, fluids.surface_tension,
                                                 s.beta, s.capillary);
  }
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const auto faces = static_cast<std::ptrdiff_t>(grid.face_count(e));
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t n = 0; n < faces; ++n) {
      const auto f = static_cast<std::size_t>(n);
      if (s.mac.open[ue][f]) {
        const double capillary_acceleration = capillary ? s.capillary[ue][f] : 0.0;
        s.velocity[ue][f] += dt * (s.viscous_force[ue][f] / face_mass[ue][f] +
                                   s.acceleration[ue][f] + capillary_acceleration);
      }
    }
  }
  momentum_seconds += seconds_since(predictor_start);

  // 4. Projection.
  const Clock::time_point poisson_start = Clock::now();
  s.poisson.set_face_coefficients(s.beta);
  s.rhs.assign(grid.cell_count(), 0.0);
  const Eigen::Vector3i& cells = grid.cells;
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[c] > 0.0)) {
          continue;
        }
        double outflow = 0.0;
        for (int d = 0; d < 3; ++d) {
          const auto ud = static_cast<std::size_t>(d);
          const Eigen::Vector3i up = Eigen::Vector3i(i, j, k) + Eigen::Vector3i::Unit(d);
          const std::size_t lower = grid.face_index(d, i, j, k);
          const std::size_t upper = grid.face_index(d, up.x(), up.y(), up.z());
          outflow += grid.open_area_fraction[ud][upper] * s.velocity[ud][upper] -
                     grid.open_area_fraction[ud][lower] * s.velocity[ud][lower];
        }
        s.rhs[c] = outflow * h * h / dt;
      }
    }
  }
  // Incremental form: solve L dp = rhs - L p^n, p^{n+1} = p^n + dp. The tolerance then applies to
  // the change of the pressure, not to the (large, nearly cancelling) hydrostatic part, so the
  // divergence left behind is far below what a relative tolerance on the full system gives.
  double rhs_squared = 0.0;
  for (double value : s.rhs) {
    rhs_squared += value * value;
  }
  s.poisson.apply_operator(state.pressure, s.operator_result);
  for (std::size_t c = 0; c < s.rhs.size(); ++c) {
    s.rhs[c] -= s.operator_result[c];
  }
  s.increment.clear();
  PoissonReport poisson_report;
  try {
    poisson_report = s.poisson.solve(s.rhs, s.increment);
  } catch (const PoissonSolverError& error) {
    std::ostringstream message;
    message << "pressure solve failed: " << error.what() << " (iterations "
            << error.report().iterations << ", residual " << error.report().final_residual
            << " of rhs norm " << error.report().rhs_norm << ")";
    throw SolverError(message.str(), state.step_index, state.time, dt);
  }
  s.pressure.resize(grid.cell_count());
  for (std::size_t c = 0; c < s.pressure.size(); ++c) {
    s.pressure[c] = state.pressure[c] + s.increment[c];
  }
  report.poisson_iterations = poisson_report.iterations;
  report.poisson_residual =
      rhs_squared > 0.0 ? poisson_report.final_residual / std::sqrt(rhs_squared) : 0.0;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    const Eigen::Vector3i step = Eigen::Vector3i::Unit(e);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const std::size_t f = grid.face_index(e, i, j, k);
          if (!s.mac.open[ue][f]) {
            continue;
          }
          const double left = s.pressure[grid.cell_index(i - step.x(), j - step.y(), k - step.z())];
          const double right = s.pressure[grid.cell_index(i, j, k)];
          s.velocity[ue][f] -= dt * s.beta[ue][f] * (right - left) / h;
        }
      }
    }
  }
  report.seconds.poisson = seconds_since(poisson_start);

  // 5. Checks, loads and diagnostics.
  const std::string bad = find_bad_value(grid, s.c, s.velocity, s.pressure, s.options.max_velocity);
  if (!bad.empty()) {
    std::ostringstream message;
    message << "blow-up at step " << state.step_index << ", t = " << state.time << " s, dt = " << dt
            << " s (" << to_string(report.active_limit) << " limit, CFL " << report.cfl
            << ", Poisson " << report.poisson_iterations << " iterations): " << bad;
    throw SolverError(message.str(), state.step_index, state.time, dt);
  }
  const Clock::time_point diagnostics_start = Clock::now();
  report.poisson_iterations = poisson_report.iterations;
  report.fluid_momentum = s.momentum(face_mass, s.velocity);
  // Body force: all cell masses at their centres, plus the Coriolis part on the unknowns.
  Eigen::Vector3d body_force = Eigen::Vector3d::Zero();
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (s.cell_mass[c] > 0.0) {
          body_force +=
              s.cell_mass[c] * detail::position_acceleration(frame, grid.cell_centre(i, j, k));
        }
      }
    }
  }
  if (frame.angular_velocity.squaredNorm() > 0.0) {
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      const Eigen::Vector3i n = grid.face_extent(e);
      for (int k = 0; k < n.z(); ++k) {
        for (int j = 0; j < n.y(); ++j) {
          for (int i = 0; i < n.x(); ++i) {
            const std::size_t f = grid.face_index(e, i, j, k);
            if (s.mac.open[ue][f]) {
              const double coriolis =
                  s.acceleration[ue][f] -
                  detail::position_acceleration(frame, detail::face_centre(grid, e, i, j, k))[e];
              body_force[e] += face_mass[ue][f] * coriolis;
            }
          }
        }
      }
    }
  }
  report.body_force = body_force;
  report.momentum_balance_force = body_force - (report.fluid_momentum - momentum_before) / dt;
  report.wall_loads = detail::compute_wall_loads(grid, s.mac, s.pressure, s.cell_mass, frame,
                                                 s.viscous_force, wall_exchange, dt);
  report.liquid_volume = vof::liquid_volume(grid, s.c);
  report.liquid_volume_step_change =
      volume_before > 0.0 ? (report.liquid_volume - volume_before) / volume_before : 0.0;
  double kinetic = 0.0;
  double largest = 0.0;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    for (std::size_t f = 0; f < s.velocity[ue].size(); ++f) {
      kinetic += 0.5 * face_mass[ue][f] * s.velocity[ue][f] * s.velocity[ue][f];
      largest = std::max(largest, std::abs(s.velocity[ue][f]));
    }
  }
  report.kinetic_energy = kinetic;
  report.max_velocity = largest;
  const double diagnostics_seconds = seconds_since(diagnostics_start);

  // Commit.
  state.volume_fraction.swap(s.c);
  for (int e = 0; e < 3; ++e) {
    state.face_velocity[static_cast<std::size_t>(e)].swap(s.velocity[static_cast<std::size_t>(e)]);
  }
  state.pressure.swap(s.pressure);
  state.time += dt;
  state.step_index += 1;
  report.seconds.vof = vof_seconds;
  report.seconds.momentum = momentum_seconds;
  report.seconds.total = seconds_since(start);
  report.seconds.properties = properties_seconds + diagnostics_seconds;
  return report;
}

} // namespace sloshkit::vof
