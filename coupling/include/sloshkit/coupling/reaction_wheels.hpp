#pragma once
// Three reaction wheels along the body axes (docs/equations.md, "Reaction wheel"): per axis the
// delivered torque is the commanded torque through H(s) = (1.2 s + 0.76)/(s^2 + 2.4 s + 0.76), then
// limited to |Gamma| <= torque_limit (BCT XACT-50: 0.006 N m) and cut to zero on an axis whose
// wheel momentum is at its limit and would grow further. The command is held constant over a step
// (the controller is digital), so the filter is propagated exactly with a zero-order hold. An ideal
// wheel (no filter) delivers the limited command itself. Sign convention (docs/rigid_body.md):
// Gamma_rw is the torque on the structure, dh_w/dt = -Gamma_rw.

#include "sloshkit/coupling/second_order_lti.hpp"

#include <Eigen/Core>

#include <array>
#include <istream>
#include <ostream>

namespace sloshkit::coupling {

struct ReactionWheelParams {
  SecondOrderTransferFunction filter = spicesat_wheel_filter();
  double torque_limit = 0.006;  ///< N m, per axis
  double momentum_limit = 0.05; ///< N m s, per axis (XACT-50: 50 mN m s)
  /// true: no filter, the delivered torque is the (limited) command itself.
  bool ideal = false;
};

/// Delivered torque at the start, middle and end of one step (what RK4 needs).
struct WheelTorqueOverStep {
  std::array<Eigen::Vector3d, 3> torque; ///< N m at t, t + dt/2, t + dt
};

class ReactionWheels {
 public:
  /// Throws std::invalid_argument for a non-positive limit or an unstable filter.
  explicit ReactionWheels(const ReactionWheelParams& params);

  /// Delivered torque now (filter output, limited), for momentum h_w.
  Eigen::Vector3d delivered(const Eigen::Vector3d& wheel_momentum) const;
  /// Propagates the filters over dt with the command held, and returns the delivered torque at
  /// t, t + dt/2 and t + dt. The momentum limit is judged on h_w at the start of the step.
  WheelTorqueOverStep step(const Eigen::Vector3d& commanded, const Eigen::Vector3d& wheel_momentum,
                           double dt);
  /// Same as step() without changing the filter state.
  WheelTorqueOverStep preview(const Eigen::Vector3d& commanded,
                              const Eigen::Vector3d& wheel_momentum, double dt) const;

  const ReactionWheelParams& params() const { return params_; }
  const std::array<Eigen::Vector2d, 3>& filter_state() const { return state_; }
  void set_filter_state(const std::array<Eigen::Vector2d, 3>& state) { state_ = state; }
  /// Checkpoint of the filter states and the last command.
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  Eigen::Vector3d limit(const Eigen::Vector3d& raw, const Eigen::Vector3d& wheel_momentum) const;
  void ensure_discretised(double dt) const;

  ReactionWheelParams params_;
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero(); ///< the ideal wheel's output
  std::array<Eigen::Vector2d, 3> state_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                        Eigen::Vector2d::Zero()};
  mutable DiscreteSecondOrder full_step_;
  mutable DiscreteSecondOrder half_step_;
};

} // namespace sloshkit::coupling
