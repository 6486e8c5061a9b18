#pragma once
// The CFD slosh plant: the two-phase VOF flow solver (vof_solver, docs/vof_solver.md) behind the
// SloshPlant interface (slosh_plant.hpp, docs/coupling.md "The slosh plant interface").
//
// A coupling step [t, t + dt] sub-cycles FlowSolver::step with its own stability limits; each
// sub-step sees the frame motion interpolated linearly over the coupling step at the sub-step's
// start (the solver evaluates the motion there). The returned loads are the time averages over the
// sub-steps of the wall loads F, M_O and of the slosh part from loads_from_total (per sub-step,
// with that sub-step's motion):
//   F_s = F + m (a_O + w' x r_c0 + w x (w x r_c0)),  Gamma_s = M_O + J_0 w' + w x (J_0 w) + m r_c0
//   x a_O.
// The frozen part (m, r_c0, J_0 about O) is that of the whole fluid in the tank at t = 0 (cell
// masses (rho_g + (rho_l - rho_g) c) a_v h^3, the solver's own), so that the gas, which the
// solver also moves, is accounted for in the momentum; the gas is ~0.1 % of the mass for water
// and air.

#include "sloshkit/coupling/slosh_plant.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace sloshkit::coupling {

class CfdPlant final : public SloshPlant {
 public:
  /// `initial_volume_fraction`: c per cell of solver.grid(); the fluid starts at rest.
  CfdPlant(vof::FlowSolver solver, std::vector<double> initial_volume_fraction);

  std::string name() const override { return "cfd"; }
  FrozenLiquid frozen_liquid() const override { return frozen_; }
  /// The loads of the initial state under `motion`: those of an uncommitted 1e-9 s flow step (the
  /// pressure's instantaneous response to w' and a_O).
  SloshLoads start(const vof::FrameMotion& motion) override;
  SloshLoads trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                        double dt) override;
  void accept() override;
  /// Fluid centre of mass, liquid volume error (V - V_0)/V_0, kinetic energy relative to B and the
  /// momentum (linear, and angular about O) including the rigid rotation w x r, all from the cells
  /// and faces of the accepted state.
  LiquidDiagnostics diagnostics() const override;
  /// The accepted fluid fields (vof::write_checkpoint, hex-encoded) and frame motion.
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;

  /// Pressure pads read from the accepted state by pad_pressures() (none by default).
  void set_pads(vof::PadSampler pads) { pads_ = std::move(pads); }
  std::vector<double> pad_pressures() const override;

  const vof::FluidState& state() const { return accepted_; }
  const vof::FlowSolver& solver() const { return solver_; }
  /// Flow-solver sub-steps of the last trial step and of all accepted steps.
  long last_substeps() const { return trial_substeps_; }
  long total_substeps() const { return total_substeps_; }

 private:
  vof::FlowSolver solver_;
  vof::FluidState accepted_;
  vof::FluidState trial_;
  vof::FrameMotion motion_{};
  vof::FrameMotion trial_motion_{};
  FrozenLiquid frozen_;
  double initial_volume_ = 0.0;
  long trial_substeps_ = 0;
  long total_substeps_ = 0;
  std::optional<vof::PadSampler> pads_;
};

} // namespace sloshkit::coupling
