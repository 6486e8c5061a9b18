// One time step of the two-phase incompressible Navier-Stokes equations in the body frame B:
//
//   rho (du/dt + div(u u)) = -grad p + div(mu (grad u + grad u^T)) + rho a(r, u)
//                            + sigma kappa grad c,  div u = 0,
//   dc/dt + div(c u) = 0,   rho = rho_g + (rho_l - rho_g) c,   a = g - [a_O + w' x r + w x (w x r)
//   + 2 w x u]   (docs/equations.md "Frames and equations"); the capillary force in balanced-force
//   form with height-function curvature (surface_tension.hpp; Francois et al. 2006, Popinet 2009).
//
// MAC grid: c, p at cell centres, the normal velocity on faces (FAVOR cut cells: apertures weight
// the face fluxes, open-volume fractions the cell balances; Hirt & Sicilian 1985). The step
// (Arrufat et al. 2021 JCP 439:110377, Algorithm 1, with explicit viscosity):
//   0. dt = min(dt_max, advective CFL, viscous, body-force, capillary limits)
//   1. F_visc(u^n, mu(c^n)), a_f(u^n) on the faces
//   2. split sweeps x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2) (Weymouth & Yue 2010, in Strang's
//      symmetric sequence): advect c and, with the same mass fluxes, the face momentum
//      (momentum_transport.hpp) -> c^{n+1}, M^{n+1}, u~
//   3. u* = u~ + dt (F_visc / M^{n+1} + a_f + beta_f sigma kappa_f (c_R - c_L) / h) with kappa
//      from c^{n+1}   (balanced-force: a_f and the capillary term beside grad p / rho_f)
//   4. projection: sum_f a_f h beta_f (p_nb - p_c) = sum_f a_f h^2 u*_out / dt, beta_f = 2 /
//      (rho_L + rho_R),
//      solved for the increment p^{n+1} - p^n, u^{n+1} = u* - dt beta_f (p_R - p_L) / h
//   5. wall loads and the momentum-balance force, -(P^{n+1} - P^n)/dt + F_body
// Each phase lives in its own file (time_step_control, fluid_advection, face_accelerations,
// projection, wall_loads, step_diagnostics); step() below is the algorithm in that order. The state
// passed in is only overwritten after every check has passed.

#include "sloshkit/vof_solver/flow_solver.hpp"

#include "body_acceleration.hpp"
#include "face_accelerations.hpp"
#include "fluid_advection.hpp"
#include "fluid_momenta.hpp"
#include "mac_geometry.hpp"
#include "parallel_copy.hpp"
#include "projection.hpp"
#include "step_diagnostics.hpp"
#include "time_step_control.hpp"
#include "viscous_stress.hpp"
#include "wall_loads.hpp"

#include "sloshkit/vof_solver/pressure_poisson.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <chrono>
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
  detail::WallCells walls;
  SweepMerging merging;
  PressurePoissonSolver poisson;

  // Work arrays, kept across steps to avoid reallocation.
  std::vector<double> c;
  std::vector<double> indicator;
  std::vector<double> viscosity;
  std::vector<double> fluidity;
  std::vector<double> pressure;
  FaceArray velocity;
  FaceArray face_mass;
  FaceArray viscous_force;
  FaceArray acceleration;
  FaceArray capillary;
  FaceArray beta;
  FaceArray edge_viscosity;
  detail::AdvectionWork advection;
  detail::ProjectionWork projection;

  Impl(mesher::CutCellGrid g, Fluids f, SolverOptions o)
      : grid(std::move(g)), fluids(f), options(o), mac(detail::make_mac_geometry(grid)),
        walls(detail::find_wall_cells(grid)),
        merging(make_sweep_merging(grid, o.small_cell_merge_fraction)), poisson(grid, o.poisson) {}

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
  if (!(options.small_cell_merge_fraction >= 0.0 && options.small_cell_merge_fraction < 1.0)) {
    throw std::invalid_argument("FlowSolver: small_cell_merge_fraction must be in [0, 1)");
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
  return detail::total_momentum(impl_->grid, face_mass, state.face_velocity);
}

std::vector<double> FlowSolver::cell_masses(const FluidState& state) const {
  return vof::cell_masses(impl_->grid, impl_->fluids.liquid_density, impl_->fluids.gas_density,
                          state.volume_fraction);
}

FluidMomenta FlowSolver::momenta(const FluidState& state, const std::vector<double>& cell_mass,
                                 const Eigen::Vector3d& angular_velocity) const {
  return detail::fluid_momenta(impl_->grid, impl_->mac, impl_->walls, cell_mass,
                               state.face_velocity, angular_velocity);
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

StepReport FlowSolver::step(FluidState& state, const FrameMotion& frame, double dt_max) {
  Impl& s = *impl_;
  const mesher::CutCellGrid& grid = s.grid;
  const Fluids& fluids = s.fluids;
  if (!(dt_max > 0.0) || !std::isfinite(dt_max)) {
    throw std::invalid_argument("FlowSolver::step: dt_max must be finite and > 0");
  }
  s.check_state(state);
  const Clock::time_point start = Clock::now();
  StepReport report;

  // 0. Properties of c^n (masses M^n, viscosities).
  std::vector<double>& cell_mass = s.advection.cell_mass;
  detail::compute_cell_masses(grid, state.volume_fraction, fluids.liquid_density,
                              fluids.gas_density, cell_mass);
  detail::compute_face_masses(grid, s.mac, cell_mass, s.face_mass);
  detail::compute_cell_viscosity(state.volume_fraction, fluids, s.viscosity);
  detail::compute_edge_viscosity(grid, s.viscosity, s.fluidity, s.edge_viscosity);
  const Eigen::Vector3d momentum_before =
      detail::total_momentum(grid, s.face_mass, state.face_velocity);
  const double volume_before = vof::liquid_volume(grid, state.volume_fraction);
  // c_c of Weymouth & Yue, fixed from c^n over the three sweeps, and this step's small-cell groups.
  cell_centred_indicator(state.volume_fraction, s.indicator);
  update_sweep_merging(grid, s.indicator, s.merging);

  // 1. Explicit viscous force from the step-start velocity u^n; the same pass gives the
  // operator's diagonal for the viscous limit of the time step, chosen next.
  const Clock::time_point viscous_start = Clock::now();
  const double viscous_rate =
      detail::compute_viscous_force(grid, s.mac, s.viscosity, s.edge_viscosity, s.options.wall,
                                    state.face_velocity, s.face_mass, s.viscous_force);
  double momentum_seconds = seconds_since(viscous_start);
  detail::choose_time_step(grid, s.merging, fluids, s.options, state.face_velocity, viscous_rate,
                           frame, dt_max, report);
  const double dt = report.dt;
  const double properties_seconds = seconds_since(start) - momentum_seconds;

  // 2. Body acceleration from u^n (the Coriolis step needs dt).
  const Clock::time_point momentum_start = Clock::now();
  detail::compute_face_body_acceleration(grid, s.mac, frame, state.face_velocity, cell_mass, dt,
                                         s.acceleration);
  momentum_seconds += seconds_since(momentum_start);

  // 3. Reconstruct and advect c with the consistent momentum transport: c^{n+1}, M^{n+1}, u~.
  detail::parallel_copy(state.volume_fraction, s.c);
  for (int e = 0; e < 3; ++e) {
    detail::parallel_copy(state.face_velocity[static_cast<std::size_t>(e)],
                          s.velocity[static_cast<std::size_t>(e)]);
  }
  detail::AdvectionResult advection;
  try {
    advection =
        detail::advect_fluid(grid, s.mac, s.merging, s.indicator, fluids, dt, state.face_velocity,
                             s.c, s.velocity, s.face_mass, s.advection);
  } catch (const std::invalid_argument& error) {
    throw SolverError(std::string("VOF sweep failed: ") + error.what(), state.step_index,
                      state.time, dt);
  }
  momentum_seconds += advection.momentum_seconds;

  // 4. Predictor u* = u~ + dt (viscous, body and capillary face accelerations), with the
  // projection's face coefficients beta_f of c^{n+1}.
  const Clock::time_point predictor_start = Clock::now();
  detail::compute_face_density_coefficients(grid, s.mac, fluids, s.c, s.beta);
  detail::predict_velocity(grid, s.mac, fluids, dt, s.c, s.viscous_force, s.face_mass,
                           s.acceleration, s.beta, s.capillary, s.velocity);
  momentum_seconds += seconds_since(predictor_start);

  // 5. Projection: p^{n+1} and the divergence-free u^{n+1}.
  const Clock::time_point poisson_start = Clock::now();
  detail::ProjectionResult projection;
  try {
    projection = detail::project_velocity(grid, s.mac, s.poisson, s.beta, dt, state.pressure,
                                          s.velocity, s.pressure, s.projection);
  } catch (const PoissonSolverError& error) {
    std::ostringstream message;
    message << "pressure solve failed: " << error.what() << " (iterations "
            << error.report().iterations << ", residual " << error.report().final_residual
            << " of rhs norm " << error.report().rhs_norm << ")";
    throw SolverError(message.str(), state.step_index, state.time, dt);
  }
  report.poisson_iterations = projection.poisson.iterations;
  report.poisson_direct_fallback = projection.poisson.direct_fallback;
  report.poisson_residual = projection.relative_residual;
  report.seconds.poisson = seconds_since(poisson_start);

  // 6. Checks, wall loads and diagnostics.
  const std::string bad =
      detail::find_bad_value(grid, s.c, s.velocity, s.pressure, s.options.max_velocity);
  if (!bad.empty()) {
    std::ostringstream message;
    message << "blow-up at step " << state.step_index << ", t = " << state.time << " s, dt = " << dt
            << " s (" << to_string(report.active_limit) << " limit, CFL " << report.cfl
            << ", Poisson " << report.poisson_iterations << " iterations): " << bad;
    throw SolverError(message.str(), state.step_index, state.time, dt);
  }
  const Clock::time_point diagnostics_start = Clock::now();
  report.fluid_momentum = detail::total_momentum(grid, s.face_mass, s.velocity);
  report.body_force =
      detail::total_body_force(grid, s.mac, frame, cell_mass, s.face_mass, s.acceleration);
  report.momentum_balance_force =
      report.body_force - (report.fluid_momentum - momentum_before) / dt;
  report.wall_loads = detail::compute_wall_loads(grid, s.mac, s.walls, s.pressure, cell_mass, frame,
                                                 s.viscous_force, advection.wall_exchange, dt);
  if (fluids.surface_tension > 0.0) {
    detail::add_contact_line_load(detail::face_resultant(grid, s.mac, s.face_mass, s.capillary),
                                  report.wall_loads);
  }
  report.liquid_volume = vof::liquid_volume(grid, s.c);
  report.liquid_volume_step_change =
      volume_before > 0.0 ? (report.liquid_volume - volume_before) / volume_before : 0.0;
  const detail::KineticSummary kinetic = detail::kinetic_summary(s.face_mass, s.velocity);
  report.kinetic_energy = kinetic.kinetic_energy;
  report.max_velocity = kinetic.max_velocity;
  report.viscous_work = dt * detail::face_power(nullptr, s.viscous_force, state.face_velocity);
  if (fluids.surface_tension > 0.0) {
    report.capillary_work = dt * detail::face_power(&s.face_mass, s.capillary, s.velocity);
  }
  const double diagnostics_seconds = seconds_since(diagnostics_start);

  // Commit.
  state.volume_fraction.swap(s.c);
  for (int e = 0; e < 3; ++e) {
    state.face_velocity[static_cast<std::size_t>(e)].swap(s.velocity[static_cast<std::size_t>(e)]);
  }
  state.pressure.swap(s.pressure);
  state.time += dt;
  state.step_index += 1;
  report.seconds.vof = advection.vof_seconds;
  report.seconds.momentum = momentum_seconds;
  report.seconds.total = seconds_since(start);
  report.seconds.properties = properties_seconds + diagnostics_seconds;
  return report;
}

} // namespace sloshkit::vof
