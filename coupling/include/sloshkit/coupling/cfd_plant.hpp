#pragma once
// The CFD slosh plant: the two-phase VOF flow solver (vof_solver, docs/vof_solver.md) behind the
// SloshPlant interface (slosh_plant.hpp, docs/coupling.md "The slosh plant interface").
//
// A coupling step [t, t + dt] sub-cycles FlowSolver::step in as few sub-steps as its stability
// limits allow (each flow step is second order in its Strang-split sweeps on its own, so any count
// will do; cfd_plant.cpp); each sub-step sees the frame motion interpolated linearly over the
// coupling step at the sub-step's start (the solver evaluates the motion there). The returned loads
// are the time averages over the sub-steps of F, M_O and of the slosh part from loads_from_total
// (per sub-step, with that sub-step's motion). F, M_O are by default those of the fluid's discrete
// momentum balance (the rate of the momentum and angular momentum that diagnostics() reports,
// cfd_plant.cpp), so that the coupled loop conserves the total angular momentum; the wall integral
// of pressure and stress is the alternative (CfdLoadEstimate::wall_integral) and is always
// available from last_wall_loads(). The slosh part is
//   F_s = F + m (a_O + w' x r_c0 + w x (w x r_c0)),  Gamma_s = M_O + J_0 w' + w x (J_0 w) + m r_c0
//   x a_O.
// The frozen part (m, r_c0, J_0 about O) is that of the whole fluid in the tank at t = 0 (cell
// masses (rho_g + (rho_l - rho_g) c) a_v h^3, the solver's own, frozen_fluid below), so that the
// gas, which the solver also moves, is accounted for in the momentum; the gas is ~0.1 % of the mass
// for water and air.

#include "sloshkit/coupling/slosh_plant.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace sloshkit::coupling {

/// Which estimate of the fluid's loads the plant returns (both are computed every sub-step).
enum class CfdLoadEstimate {
  momentum_balance, ///< minus the rate of the fluid's discrete (angular) momentum, inertial
  wall_integral     ///< sum over the walls of (-p n + tau n) A and its moment (vof::WallLoads)
};

/// What the flow solver did: its steps, their lengths and which stability limit set each one, and
/// the wall time they took.
struct FlowStepStatistics {
  long steps = 0;          ///< flow steps of the accepted coupling steps
  long computed_steps = 0; ///< every flow step computed, with the coupling iterations' repeats
  double time = 0.0;       ///< simulated time of the accepted steps, s (the sum of their dt)
  double min_dt = std::numeric_limits<double>::infinity(); ///< s
  std::array<long, 5> bound_by{}; ///< accepted steps per vof::TimeStepLimit (its integer value)
  double solver_seconds = 0.0;    ///< wall time inside FlowSolver::step, every computed step, s

  double mean_dt() const { return steps > 0 ? time / static_cast<double>(steps) : 0.0; }
  /// Adds the accepted steps of `other` (its computed steps and seconds are counted as they are
  /// computed, see CfdPlant).
  void add_accepted(const FlowStepStatistics& other);
};

/// The frozen part (m, r_c0, J_0 about O) of a fluid given by its cell masses, as the flow solver
/// holds it: point masses at the cell centres (vof::fluid_mass_properties; why J_0 has no cell
/// self-inertia term: sloshkit/vof_solver/fluid_mass.hpp and docs/equations.md).
FrozenLiquid frozen_fluid(const mesher::CutCellGrid& grid, const std::vector<double>& cell_mass);

class CfdPlant final : public SloshPlant {
 public:
  /// `initial_volume_fraction`: c per cell of solver.grid(); the fluid starts at rest.
  CfdPlant(vof::FlowSolver solver, std::vector<double> initial_volume_fraction,
           CfdLoadEstimate estimate = CfdLoadEstimate::momentum_balance);

  std::string name() const override { return "cfd"; }
  FrozenLiquid frozen_liquid() const override { return frozen_; }
  /// The loads of the initial state under `motion`: those of an uncommitted 1e-9 s flow step (the
  /// pressure's instantaneous response to w' and a_O), wall-integrated.
  SloshLoads start(const vof::FrameMotion& motion) override;
  SloshLoads trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                        double dt) override;
  void accept() override;
  /// Fluid centre of mass, liquid volume error (V - V_0)/V_0, kinetic energy relative to B and the
  /// momentum (linear, and angular about O) including the rigid rotation w x r, all from the cells
  /// and faces of the accepted state; computed once per accepted state (at accept(), start() and
  /// read_state()), so asking again costs nothing.
  LiquidDiagnostics diagnostics() const override { return accepted_diagnostics_; }
  /// The accepted fluid fields (vof::write_checkpoint, hex-encoded) and frame motion.
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;

  /// Pressure pads read from the accepted state by pad_pressures() (none by default).
  void set_pads(vof::PadSampler pads) { pads_ = std::move(pads); }
  std::vector<double> pad_pressures() const override;
  /// With the momentum balance returned: the wall-integrated loads at the end of the accepted
  /// step, extrapolated from the step means as the returned loads are (cfd_plant.cpp), so the two
  /// compare sample by sample. None when the wall integral is the estimate returned.
  std::optional<SloshLoads> independent_loads() const override;

  const vof::FluidState& state() const { return accepted_; }
  const vof::FlowSolver& solver() const { return solver_; }
  /// Flow-solver sub-steps of the last trial step and of all accepted steps.
  long last_substeps() const { return trial_substeps_; }
  long total_substeps() const { return total_substeps_; }
  /// The flow steps of the accepted coupling steps (kept in the checkpoint).
  const FlowStepStatistics& flow_statistics() const { return statistics_; }
  /// Time means over the last trial step of the wall-integrated loads and of the chosen estimate
  /// (with their slosh parts), for comparing the two; trial_step returns the latter extrapolated to
  /// the end of the step.
  const SloshLoads& last_wall_loads() const { return last_wall_loads_; }
  const SloshLoads& last_mean_loads() const { return trial_mean_; }

 private:
  // The mass properties and momenta of one fluid state, the momenta with the rigid rotation of
  // one angular velocity w.
  struct FluidMassAndMomenta {
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero(); // w, rad/s
    FrozenLiquid mass_properties;
    vof::FluidMomenta momenta;
  };
  FluidMassAndMomenta mass_and_momenta(const vof::FluidState& state,
                                       const Eigen::Vector3d& angular_velocity) const;
  // Those of the accepted state under `angular_velocity`: the cached ones when w has the same bits.
  FluidMassAndMomenta accepted_mass_and_momenta(const Eigen::Vector3d& angular_velocity) const;
  // Caches diagnostics() of the accepted state under motion_, from `end_of_trial` (those of the
  // last trial's end state) when its w has the same bits as motion_'s.
  void update_accepted_diagnostics(const std::optional<FluidMassAndMomenta>& end_of_trial);

  // Sub-cycles the solver on `state` (the accepted state on entry) over [0, dt]; returns the mean
  // loads of the chosen estimate and the wall-integrated ones in `wall_mean`.
  SloshLoads advance(vof::FluidState& state, const vof::FrameMotion& start,
                     const vof::FrameMotion& end, double dt, SloshLoads& wall_mean);

  vof::FlowSolver solver_;
  vof::FluidState accepted_;
  vof::FluidState trial_;
  vof::FrameMotion motion_{};
  vof::FrameMotion trial_motion_{};
  FrozenLiquid frozen_;
  CfdLoadEstimate estimate_ = CfdLoadEstimate::momentum_balance;
  SloshLoads last_wall_loads_{};
  SloshLoads trial_mean_{};    // mean loads of the last trial step
  double trial_dt_ = 0.0;      // its length, s
  SloshLoads previous_{};      // mean of the last accepted step (or the start loads)
  double previous_lead_ = 0.0; // time from that sample to the accepted state, s
  // The wall integral beside a momentum balance: its mean over the last accepted step (or the
  // start loads) and its extrapolations to the end of the trial and of the accepted step.
  SloshLoads previous_wall_{};
  SloshLoads trial_wall_end_{};
  SloshLoads accepted_wall_end_{};
  long last_advance_substeps_ = 0;
  FlowStepStatistics statistics_{}; // accepted steps, and every computed one
  FlowStepStatistics trial_statistics_{};
  double initial_volume_ = 0.0;
  long trial_substeps_ = 0;
  long total_substeps_ = 0;
  std::optional<vof::PadSampler> pads_;
  FluidMassAndMomenta accepted_fluid_;                 // of accepted_ under motion_
  LiquidDiagnostics accepted_diagnostics_;             // of accepted_ under motion_
  std::optional<FluidMassAndMomenta> trial_end_fluid_; // of trial_'s end (momentum balance only)
};

} // namespace sloshkit::coupling
