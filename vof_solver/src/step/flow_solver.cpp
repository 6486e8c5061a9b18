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
// (Arrufat et al. 2021 JCP 439:110377, Algorithm 1, with explicit viscosity), one call per phase
// in step() below and the same list in docs/vof_solver.md, "The step":
//    1. properties of c^n: cell and face masses M^n, viscosities mu(c^n), the cell-centred
//       indicator c_c of the sweeps and this step's small-cell groups
//    2. F_visc(u^n, mu(c^n)) on the faces
//    3. dt = min(dt_max, advective CFL, viscous, body-force, capillary limits)
//    4. a_f(u^n): the body acceleration on the faces (the Coriolis step needs dt)
//    5. split sweeps x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2) (Weymouth & Yue 2010, in Strang's
//       symmetric sequence): c and, with the same mass fluxes, the face momentum
//       (momentum_transport.hpp) -> c^{n+1}, M^{n+1}, u~
//    6. beta_f = 2 / (rho_L + rho_R) from c^{n+1}
//    7. curvature kappa of c^{n+1} (height functions, contact angle; with sigma > 0)
//    8. capillary acceleration beta_f sigma kappa_f (c_R - c_L) / h (with sigma > 0)
//    9. predictor u* = u~ + dt (F_visc / M^{n+1} + a_f + capillary) (balanced-force: a_f and the
//       capillary term beside grad p / rho_f with the same beta_f)
//   10. projection: sum_f a_f h beta_f (p_nb - p_c) = sum_f a_f h^2 u*_out / dt, solved for the
//       increment p^{n+1} - p^n, u^{n+1} = u* - dt beta_f (p_R - p_L) / h
//   11. checks: no non-finite or runaway value in c^{n+1}, u^{n+1}, p^{n+1}
//   12. loads: wall loads (with the contact-line load) and the momentum-balance force
//       F_body - (P^{n+1} - P^n) / dt
//   13. diagnostics: liquid volume change, kinetic energy, viscous and capillary work
//   14. commit c^{n+1}, u^{n+1}, p^{n+1} to the state
// Each phase lives in its own file (mac_geometry, viscous_stress and vof_advection 1;
// viscous_stress 2; time_step_control 3; body_acceleration 4; fluid_advection 5; projection 6 and
// 10; height_function 7; surface_tension 8; face_accelerations 9; step_diagnostics 11 and 13;
// wall_loads 12). The state passed in is only overwritten after every check has passed.

#include "sloshkit/vof_solver/flow_solver.hpp"

#include "body_acceleration.hpp"
#include "face_accelerations.hpp"
#include "fluid_advection.hpp"
#include "fluid_momenta.hpp"
#include "mac_geometry.hpp"
#include "parallel_copy.hpp"
#include "projection.hpp"
#include "scoped_timer.hpp"
#include "step_diagnostics.hpp"
#include "surface_tension.hpp"
#include "time_step_control.hpp"
#include "viscous_stress.hpp"
#include "wall_loads.hpp"

#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/pressure_poisson.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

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

/// What phase 1 keeps of the step start for the loads and diagnostics at the end.
struct StepStart {
  Eigen::Vector3d momentum; ///< P^n, kg m/s
  double liquid_volume;     ///< m^3
};

/// The solver's fixed data and work arrays, with one member function per phase of step() (the
/// numbers of the list at the top of this file). Superscripts in the names are time levels:
/// `_n` of c^n, `_np1` of c^{n+1}.
struct FlowSolver::Impl {
  mesher::CutCellGrid grid;
  Fluids fluids;
  SolverOptions options;
  detail::MacGeometry mac;
  detail::WallCells walls;
  detail::CutFaces cut_faces;
  SweepMerging merging;
  PressurePoissonSolver poisson;

  // Work arrays, kept across steps to avoid reallocation.
  std::vector<double> mass_n;    ///< cell masses of c^n
  std::vector<double> mass_np1;  ///< cell masses of c^{n+1}
  FaceArray face_mass_n;         ///< M^n
  FaceArray face_mass_np1;       ///< M^{n+1}
  FaceArray inverse_root_mass_n; ///< 1 / sqrt(M^n), for the viscous limit
  std::vector<double> c;         ///< c^{n+1}
  std::vector<double> indicator;
  std::vector<double> viscosity;
  std::vector<double> fluidity;
  std::vector<double> pressure; ///< p^{n+1}
  FaceArray velocity;           ///< u~, then u*, then u^{n+1}
  FaceArray viscous_force;
  FaceArray acceleration;
  FaceArray position_acceleration; ///< the position part of `acceleration` (no Coriolis)
  FaceArray capillary;
  FaceArray beta;
  FaceArray edge_viscosity;
  detail::AdvectionWork advection;
  detail::ProjectionWork projection;

  Impl(mesher::CutCellGrid g, Fluids f, SolverOptions o)
      : grid(std::move(g)), fluids(f), options(o), mac(detail::make_mac_geometry(grid)),
        walls(detail::find_wall_cells(grid)), cut_faces(detail::find_cut_faces(grid, mac)),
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

  bool with_surface_tension() const { return fluids.surface_tension > 0.0; }

  // 1. Masses M^n and viscosities of c^n; c_c of Weymouth & Yue, fixed from c^n over the
  // sweeps, and this step's small-cell groups.
  StepStart properties_of_step_start(const FluidState& state, double& seconds) {
    const detail::ScopedTimer timer(seconds);
    detail::compute_cell_masses(grid, state.volume_fraction, fluids.liquid_density,
                                fluids.gas_density, mass_n);
    detail::compute_face_masses(grid, mac, mass_n, face_mass_n);
    detail::compute_cell_viscosity(state.volume_fraction, fluids, viscosity);
    detail::compute_edge_viscosity(grid, viscosity, fluidity, edge_viscosity);
    cell_centred_indicator(state.volume_fraction, indicator);
    update_sweep_merging(grid, indicator, merging);
    return {detail::total_momentum(grid, face_mass_n, state.face_velocity),
            vof::liquid_volume(grid, state.volume_fraction)};
  }

  // 2. Explicit viscous force of u^n; returns the bound on the operator's spectral radius (for
  // M^n) for the viscous limit of the time step.
  double explicit_viscous_force(const FluidState& state, double& seconds) {
    const detail::ScopedTimer timer(seconds);
    detail::compute_inverse_root_masses(face_mass_n, inverse_root_mass_n);
    return detail::compute_viscous_force(grid, mac, viscosity, edge_viscosity, options.wall,
                                         state.face_velocity, inverse_root_mass_n, viscous_force);
  }

  // 3.
  double time_step(const FluidState& state, double viscous_rate, const FrameMotion& frame,
                   double dt_max, StepReport& report) const {
    const detail::ScopedTimer timer(report.seconds.properties);
    detail::choose_time_step(grid, merging, fluids, options, state.face_velocity, viscous_rate,
                             frame, dt_max, report);
    return report.dt;
  }

  // 4.
  void body_acceleration(const FluidState& state, const FrameMotion& frame, double dt,
                         double& seconds) {
    const detail::ScopedTimer timer(seconds);
    detail::compute_face_body_acceleration(grid, mac, frame, state.face_velocity, mass_n, dt,
                                           acceleration, &position_acceleration);
  }

  // 5. c^{n+1}, M^{n+1} and u~ from copies of c^n, u^n.
  detail::AdvectionResult advect(const FluidState& state, double dt, PhaseTimes& seconds) {
    detail::parallel_copy(state.volume_fraction, c);
    for (int e = 0; e < 3; ++e) {
      detail::parallel_copy(state.face_velocity[static_cast<std::size_t>(e)],
                            velocity[static_cast<std::size_t>(e)]);
    }
    detail::AdvectionResult result;
    try {
      result = detail::advect_fluid(grid, mac, merging, indicator, fluids, dt, state.face_velocity,
                                    c, velocity, face_mass_n, face_mass_np1, mass_np1, advection);
    } catch (const std::invalid_argument& error) {
      throw SolverError(std::string("VOF sweep failed: ") + error.what(), state.step_index,
                        state.time, dt);
    }
    seconds.vof += result.vof_seconds;
    seconds.momentum += result.momentum_seconds;
    return result;
  }

  // 6.
  void face_density_coefficients(double& seconds) {
    const detail::ScopedTimer timer(seconds);
    detail::compute_face_density_coefficients(grid, mac, fluids, c, beta);
  }

  // 7. Of c^{n+1}: the capillary force and the pressure gradient then act on the same interface
  // with the same beta_f.
  CurvatureField curvature_np1(double& seconds) const {
    const detail::ScopedTimer timer(seconds);
    return vof::curvature(grid, c, fluids.contact_angle);
  }

  // 8.
  void capillary_acceleration(const CurvatureField& kappa, double& seconds) {
    const detail::ScopedTimer timer(seconds);
    detail::compute_surface_tension_acceleration(grid, mac, c, kappa, fluids.surface_tension, beta,
                                                 capillary);
  }

  // 9.
  void predict_velocity(double dt, double& seconds) {
    const detail::ScopedTimer timer(seconds);
    detail::predict_velocity(grid, mac, dt, viscous_force, face_mass_np1, acceleration,
                             with_surface_tension() ? &capillary : nullptr, velocity);
  }

  // 10. p^{n+1} and the divergence-free u^{n+1}.
  void project(const FluidState& state, double dt, StepReport& report) {
    const detail::ScopedTimer timer(report.seconds.poisson);
    detail::ProjectionResult result;
    try {
      result = detail::project_velocity(grid, mac, poisson, beta, dt, state.pressure, velocity,
                                        pressure, projection);
    } catch (const PoissonSolverError& error) {
      std::ostringstream message;
      message << "pressure solve failed: " << error.what() << " (iterations "
              << error.report().iterations << ", residual " << error.report().final_residual
              << " of rhs norm " << error.report().rhs_norm << ")";
      throw SolverError(message.str(), state.step_index, state.time, dt);
    }
    report.poisson_iterations = result.poisson.iterations;
    report.poisson_direct_fallback = result.poisson.direct_fallback;
    report.poisson_residual = result.relative_residual;
  }

  // 11.
  void check_step_end(const FluidState& state, const StepReport& report) const {
    const std::string bad =
        detail::find_bad_value(grid, c, velocity, pressure, options.max_velocity);
    if (!bad.empty()) {
      std::ostringstream message;
      message << "blow-up at step " << state.step_index << ", t = " << state.time
              << " s, dt = " << report.dt << " s (" << to_string(report.active_limit)
              << " limit, CFL " << report.cfl << ", Poisson " << report.poisson_iterations
              << " iterations): " << bad;
      throw SolverError(message.str(), state.step_index, state.time, report.dt);
    }
  }

  // 12.
  void loads(const FrameMotion& frame, const StepStart& start,
             const detail::AdvectionResult& advection_result, StepReport& report) const {
    const detail::ScopedTimer timer(report.seconds.properties);
    const double dt = report.dt;
    report.fluid_momentum = detail::total_momentum(grid, face_mass_np1, velocity);
    report.body_force = detail::total_body_force(grid, mac, frame, mass_np1, face_mass_np1,
                                                 acceleration, position_acceleration);
    report.momentum_balance_force =
        report.body_force - (report.fluid_momentum - start.momentum) / dt;
    report.wall_loads =
        detail::compute_wall_loads(grid, mac, walls, pressure, mass_np1, frame, viscous_force,
                                   advection_result.wall_exchange, dt);
    if (with_surface_tension()) {
      detail::add_contact_line_load(detail::face_resultant(grid, mac, face_mass_np1, capillary),
                                    report.wall_loads);
    }
    report.cut_face_pressure_excess =
        detail::cut_face_pressure_excess(grid, cut_faces, face_mass_np1, beta, pressure);
  }

  // 13.
  void diagnostics(const FluidState& state, const StepStart& start, StepReport& report) const {
    const detail::ScopedTimer timer(report.seconds.properties);
    report.liquid_volume = vof::liquid_volume(grid, c);
    report.liquid_volume_step_change =
        start.liquid_volume > 0.0
            ? (report.liquid_volume - start.liquid_volume) / start.liquid_volume
            : 0.0;
    const detail::KineticSummary kinetic = detail::kinetic_summary(face_mass_np1, velocity);
    report.kinetic_energy = kinetic.kinetic_energy;
    report.max_velocity = kinetic.max_velocity;
    report.viscous_work =
        report.dt * detail::face_power(nullptr, viscous_force, state.face_velocity);
    if (with_surface_tension()) {
      report.capillary_work = report.dt * detail::face_power(&face_mass_np1, capillary, velocity);
    }
  }

  // 14.
  void commit(FluidState& state, double dt) {
    state.volume_fraction.swap(c);
    for (int e = 0; e < 3; ++e) {
      state.face_velocity[static_cast<std::size_t>(e)].swap(velocity[static_cast<std::size_t>(e)]);
    }
    state.pressure.swap(pressure);
    state.time += dt;
    state.step_index += 1;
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
  return detail::fluid_momenta(impl_->grid, impl_->mac, cell_mass, state.face_velocity,
                               angular_velocity);
}

StepReport FlowSolver::step(FluidState& state, const FrameMotion& frame, double dt_max) {
  if (!(dt_max > 0.0) || !std::isfinite(dt_max)) {
    throw std::invalid_argument("FlowSolver::step: dt_max must be finite and > 0");
  }
  Impl& s = *impl_;
  s.check_state(state);
  StepReport report;
  PhaseTimes& seconds = report.seconds;
  {
    const detail::ScopedTimer step_timer(seconds.total);
    const StepStart start = s.properties_of_step_start(state, seconds.properties); // 1
    const double viscous_rate = s.explicit_viscous_force(state, seconds.momentum); // 2
    const double dt = s.time_step(state, viscous_rate, frame, dt_max, report);     // 3
    s.body_acceleration(state, frame, dt, seconds.momentum);                       // 4
    const detail::AdvectionResult advection = s.advect(state, dt, seconds);        // 5
    s.face_density_coefficients(seconds.momentum);                                 // 6
    if (s.with_surface_tension()) {
      const CurvatureField curvature = s.curvature_np1(seconds.momentum); // 7
      s.capillary_acceleration(curvature, seconds.momentum);              // 8
    }
    s.predict_velocity(dt, seconds.momentum); // 9
    s.project(state, dt, report);             // 10
    s.check_step_end(state, report);          // 11
    s.loads(frame, start, advection, report); // 12
    s.diagnostics(state, start, report);      // 13
    s.commit(state, dt);                      // 14
  }
  return report;
}

} // namespace sloshkit::vof
