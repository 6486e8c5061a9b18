#pragma once
// The slosh plant: whatever turns the motion of the body frame into the liquid's loads on the tank.
// Implementations: EmmPlant (per-axis equivalent mechanical model), SpringMassPlant (classical
// spring-mass / pendulum analogue) and, as a thin adapter over vof_solver, the CFD plant.
//
// Loads follow docs/equations.md, "Frames and equations": F and M_O are the fluid's force on the
// tank and moment about O; the slosh part is what remains after removing the liquid frozen at rest,
//   F_s     = F   + m_l (a_O + w' x r_c0 + w x (w x r_c0))
//   Gamma_s = M_O + J_l0 w' + w x (J_l0 w) + m_l r_c0 x a_O.
// A plant computes one pair and the helpers below give the other.
//
// Contract (the coupled loop relies on it):
//  * start(motion) is called before any step with the frame motion at the start time and returns
//    the loads of the initial liquid state; it may be called several times (the loop iterates the
//    algebraic dependence of the loads on w' and a_O), each call replacing the previous one.
//  * trial_step(start, end, dt) advances a COPY of the last accepted state over [t, t + dt], with
//    the frame motion varying linearly from `start` to `end`, and returns the loads at t + dt. It
//    may be called several times per step (sub-iterations); every call starts again from the
//    accepted state. The plant may sub-cycle internally.
//  * accept() makes the most recent trial the accepted state. diagnostics() describes the
//    accepted state.
// The CFD plant fits this by keeping the fluid state as a copyable value: trial_step copies it and
// calls the vof_solver step repeatedly with interpolated FrameMotion; loads_from_total() turns its
// wall loads into slosh loads; accept() swaps the copy in (docs/coupling.md).

#include "sloshkit/coupling/rigid_body.hpp"
#include "sloshkit/vof_solver/frame_motion.hpp"

#include <Eigen/Core>

#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace sloshkit::coupling {

struct SloshLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();               ///< F, on the tank, B, N
  Eigen::Vector3d moment_about_origin = Eigen::Vector3d::Zero(); ///< M_O, B, N m
  Eigen::Vector3d slosh_force = Eigen::Vector3d::Zero();         ///< F_s, B, N
  Eigen::Vector3d slosh_torque = Eigen::Vector3d::Zero();        ///< Gamma_s, B, N m
};

/// Completes F, M_O from the slosh part (F_s, Gamma_s).
SloshLoads loads_from_slosh_part(const FrozenLiquid& liquid, const vof::FrameMotion& motion,
                                 const Eigen::Vector3d& slosh_force,
                                 const Eigen::Vector3d& slosh_torque);
/// Completes F_s, Gamma_s from the total wall loads (F, M_O), as the CFD plant needs.
SloshLoads loads_from_total(const FrozenLiquid& liquid, const vof::FrameMotion& motion,
                            const Eigen::Vector3d& force,
                            const Eigen::Vector3d& moment_about_origin);

/// Frame motion a fraction in [0, 1] of the way from a to b (componentwise linear).
vof::FrameMotion interpolate(const vof::FrameMotion& a, const vof::FrameMotion& b, double fraction);

struct LiquidDiagnostics {
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero(); ///< m from O, B
  double volume_error = 0.0;   ///< (V - V_0)/V_0; 0 for models that conserve it by construction
  double kinetic_energy = 0.0; ///< J, of the liquid's motion relative to B (0 if not modelled)
  /// True when the plant models the liquid's momentum; the fields below are then valid.
  bool has_momentum = false;
  /// integral of (w x r + u) dm: liquid momentum relative to O's velocity, B, kg m/s.
  Eigen::Vector3d linear_momentum = Eigen::Vector3d::Zero();
  /// integral of r x (w x r + u) dm: liquid angular momentum about O relative to O, B, N m s.
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();
};

class SloshPlant {
 public:
  virtual ~SloshPlant() = default;
  SloshPlant() = default;
  SloshPlant(const SloshPlant&) = delete;
  SloshPlant& operator=(const SloshPlant&) = delete;

  virtual std::string name() const = 0;
  /// The liquid frozen at rest (its inertia enters I_sat); zero mass for a pure torque model.
  virtual FrozenLiquid frozen_liquid() const = 0;
  virtual SloshLoads start(const vof::FrameMotion& motion) = 0;
  virtual SloshLoads trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                                double dt) = 0;
  virtual void accept() = 0;
  virtual LiquidDiagnostics diagnostics() const = 0;
  /// Mean wall pressure of each pressure pad in the accepted state, Pa (absolute, in the plant's
  /// pressure gauge; the loop subtracts the tare); empty for a plant that resolves no wall
  /// pressure (EMM, spring-mass).
  virtual std::vector<double> pad_pressures() const { return {}; }
  /// A second estimate of the loads at the end of the last accepted step (at the start state
  /// before the first), by a path independent of the returned loads, so that a user can check
  /// them: the CFD plant's wall integral of pressure, viscous stress and contact-line force beside
  /// its momentum balance. None for a plant with one estimate (the models).
  virtual std::optional<SloshLoads> independent_loads() const { return std::nullopt; }
  /// Checkpoint of the accepted state (checkpoint_io.hpp tokens); read_state restores it into a
  /// plant built with the same parameters.
  virtual void write_state(std::ostream& out) const = 0;
  virtual void read_state(std::istream& in) = 0;
};

} // namespace sloshkit::coupling
