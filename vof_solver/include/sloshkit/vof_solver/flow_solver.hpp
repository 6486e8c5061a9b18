#pragma once
// One time step of the two-phase incompressible Navier-Stokes equations in the body frame
// (docs/equations.md "Frames and equations") on the MAC cut-cell grid; the algorithm is written out
// in docs/vof_solver.md and at the top of src/step/flow_solver.cpp.

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/fluid_mass.hpp"
#include "sloshkit/vof_solver/fluid_state.hpp"
#include "sloshkit/vof_solver/frame_motion.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshkit::vof {

/// Loads of the fluid on the tank walls, in B; moments about the body-frame origin O.
/// force = pressure_force + viscous_force + wall_layer_force + contact_line_force. The wall-layer
/// part is the momentum the consistent transport hands to the half cells next to walls (no
/// velocity unknown there); it is O(rho u^2 h^2) and keeps the discrete momentum balance exact.
/// The contact-line part is the pull of the liquid-gas interface where it meets the wall,
/// sigma times the line integral of the interface's conormal along the contact line: a closed
/// interface pulls on nothing, so it is minus the resultant of the capillary force on the fluid,
/// -sum_f M_f a_sigma,f e_f, taken from the solver's own capillary term so that the wall loads
/// close against the fluid's momentum (docs/vof_solver.md, "Wall loads").
struct WallLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();               ///< N
  Eigen::Vector3d moment_about_origin = Eigen::Vector3d::Zero(); ///< N m
  Eigen::Vector3d pressure_force = Eigen::Vector3d::Zero();      ///< sum of p n A, N
  Eigen::Vector3d pressure_moment = Eigen::Vector3d::Zero();     ///< N m
  Eigen::Vector3d viscous_force = Eigen::Vector3d::Zero();       ///< sum of -tau n A, N
  Eigen::Vector3d viscous_moment = Eigen::Vector3d::Zero();      ///< N m
  Eigen::Vector3d wall_layer_force = Eigen::Vector3d::Zero();    ///< N (see above)
  Eigen::Vector3d wall_layer_moment = Eigen::Vector3d::Zero();   ///< N m
  Eigen::Vector3d contact_line_force = Eigen::Vector3d::Zero();  ///< N (see above)
  Eigen::Vector3d contact_line_moment = Eigen::Vector3d::Zero(); ///< N m
};

/// Which bound set the time step.
enum class TimeStepLimit { caller_maximum, advective, viscous, body_force, capillary };
const char* to_string(TimeStepLimit limit);

/// Wall-clock seconds spent in each phase of one step.
struct PhaseTimes {
  double vof = 0.0;        ///< PLIC reconstruction and split advection of c
  double momentum = 0.0;   ///< viscous force, body acceleration, consistent momentum transport,
                           ///< beta_f, curvature, capillary term and predictor
  double poisson = 0.0;    ///< pressure solve and velocity correction
  double properties = 0.0; ///< masses, viscosities, dt limits, loads and diagnostics
  double total = 0.0;      ///< the whole step (with the copies and checks none of the above holds)
};

/// What one call of FlowSolver::step did.
struct StepReport {
  double dt = 0.0;  ///< s
  double cfl = 0.0; ///< max over faces of |u| dt / h (velocity at the step start)
  TimeStepLimit active_limit = TimeStepLimit::caller_maximum;
  std::array<double, 5> limit_dt{}; ///< bound of each TimeStepLimit, s (inf if none)
  int poisson_iterations = 0;
  double poisson_residual = 0.0;        ///< ||rhs - L p|| / ||rhs|| of the full projection system
  bool poisson_direct_fallback = false; ///< multigrid CG failed, CHOLMOD solved (pressure_poisson)
  double liquid_volume = 0.0;           ///< m^3 after the step
  double liquid_volume_step_change = 0.0; ///< (V_after - V_before) / V_before
  double max_velocity = 0.0;              ///< max |u_face| after the step, m/s
  double kinetic_energy = 0.0;            ///< J, sum of M_f u_f^2 / 2 over faces
  /// Energy budget of the step (interface_energy.hpp): the work of the capillary force on the
  /// projected velocity, dt sum_f M_f a_sigma,f u_f^{n+1}, and of the viscous force on the
  /// step-start velocity, dt sum_f F_visc,f u_f^n (<= 0: minus the viscous dissipation), J.
  double capillary_work = 0.0;
  double viscous_work = 0.0;
  WallLoads wall_loads; ///< from wall pressure and stresses (step end)
  Eigen::Vector3d momentum_balance_force = Eigen::Vector3d::Zero(); ///< -(dP/dt - F_body), N
  /// Pressure force on the fluid's momentum unknowns that the wall integral does not carry: the
  /// sum over faces of cut cells of (M_f beta_f / h - a_f h^2)(p_R - p_L) e_f, N (0 on box grids;
  /// docs/vof_solver.md, "Wall loads").
  Eigen::Vector3d cut_face_pressure_excess = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_force = Eigen::Vector3d::Zero(); ///< total body force on the fluid, N
  Eigen::Vector3d fluid_momentum =
      Eigen::Vector3d::Zero(); ///< P after the step, kg m/s (relative to B)
  PhaseTimes seconds;
};

/// A numerical failure (non-finite or runaway values, a failed pressure solve). The state passed to
/// step() is left as it was before the call.
class SolverError : public std::runtime_error {
 public:
  SolverError(const std::string& message, std::int64_t step_index, double time, double dt)
      : std::runtime_error(message), step_index_(step_index), time_(time), dt_(dt) {}
  std::int64_t step_index() const { return step_index_; }
  double time() const { return time_; }
  double dt() const { return dt_; }

 private:
  std::int64_t step_index_;
  double time_;
  double dt_;
};

/// Face-centred quantities shared by the phases (public for the tests and the coupling).
using FaceField = std::array<std::vector<double>, 3>;

/// Owns the grid, the pressure solver (its setup is reused across steps) and work arrays.
/// Not thread-safe per instance; separate instances are independent.
class FlowSolver {
 public:
  FlowSolver(mesher::CutCellGrid grid, Fluids fluids, SolverOptions options = {});
  ~FlowSolver();
  FlowSolver(FlowSolver&&) noexcept;
  FlowSolver& operator=(FlowSolver&&) noexcept;
  FlowSolver(const FlowSolver&) = delete;
  FlowSolver& operator=(const FlowSolver&) = delete;

  /// Advances `state` by one step of dt <= dt_max under the frame motion, evaluated at the step
  /// start. Throws SolverError (state unchanged) on numerical failure, std::invalid_argument on bad
  /// input.
  StepReport step(FluidState& state, const FrameMotion& frame, double dt_max);

  /// A state at rest with the given volume fractions, zero velocity and zero pressure.
  FluidState make_state(std::vector<double> volume_fraction) const;

  /// Liquid volume sum c * open_volume_fraction * h^3, m^3 (fixed summation order).
  double liquid_volume(const FluidState& state) const;
  /// Total fluid mass, kg, and momentum relative to B, kg m/s (sum over faces of M_f u_f).
  double fluid_mass(const FluidState& state) const;
  Eigen::Vector3d fluid_momentum(const FluidState& state) const;
  /// The cell masses m_c of `state`, kg (fluid_mass.hpp).
  std::vector<double> cell_masses(const FluidState& state) const;
  /// P, L_O and the kinetic energy of `state` in B turning at `angular_velocity`, with
  /// `cell_mass` = cell_masses(state) (FluidMomenta, fluid_mass.hpp).
  FluidMomenta momenta(const FluidState& state, const std::vector<double>& cell_mass,
                       const Eigen::Vector3d& angular_velocity) const;

  const mesher::CutCellGrid& grid() const;
  const Fluids& fluids() const;
  const SolverOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sloshkit::vof
