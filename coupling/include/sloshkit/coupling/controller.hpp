#pragma once
// Attitude controllers (docs/equations.md, "Manoeuvres and controllers"). Each returns the
// commanded wheel torque Gamma_cmd (body frame, N m) at its sample instants; the command is held
// until the next.
//  * OpenLoopController: Gamma_cmd = profile(t) (bang-stop-bang, torque table, ...).
//  * AttitudePidController: Gamma_cmd = -k_p theta - k_d Omega - k_i int theta dt, theta the
//    rotation vector of q_d^-1 q (body frame). Gains by pole placement on I_sat s^2 + k_d s + k_p
//    (PD) or I_sat s^3 + k_d s^2 + k_p s + k_i (PID), see place_poles().
//  * SloshCompensatedController: the PID command minus Gamma_s_hat, the slosh torque of an EMM
//    run alongside on the measured rate: Gamma_rw = -k_p (theta - theta_d) - k_d Omega -
//    Gamma_s_hat.
//  * ReferenceGovernor: scales the attitude reference of a PID so that the predicted command stays
//    within |Gamma| <= limit on every axis over a horizon (Gilbert & Kolmanovsky, "Nonlinear
//    tracking control in the presence of state and control constraints: a generalized reference
//    governor", Automatica 38 (2002); here the scalar form v+ = v + kappa (r - v), kappa in [0,
//    1]). Optionally also a pad-pressure bound on the proxy p_pad = G_pad . w' with the
//    predicted w'_i = Gamma_rw,i / I_ii: the pressure of the liquid frozen in the tank under the
//    uniform part of the Euler acceleration, -w' x r_c (r_c the tank centre from O),
//      p(x) - p(r_c) = -rho (w' x r_c) . (x - r_c) = G . w',  G = -rho r_c x (x - r_c)
//    (frozen_liquid_pad_gains). It leaves out the slosh pressure and the rotational part of the
//    Euler acceleration about the tank centre, so it bounds the rigid-body share of the pad load.

#include "sloshkit/coupling/emm_plant.hpp"
#include "sloshkit/coupling/second_order_lti.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <functional>
#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace sloshkit::coupling {

struct ControllerInput {
  double time = 0.0;                                            ///< s
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity(); ///< body -> inertial (estimate)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();   ///< measured w, rad/s
};

class Controller {
 public:
  virtual ~Controller() = default;
  Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  virtual std::string name() const = 0;
  /// Called at each controller sample, with non-decreasing time; returns Gamma_cmd, N m.
  virtual Eigen::Vector3d command(const ControllerInput& input) = 0;
  /// Checkpoint of the controller's memory (integrators, estimators, governed reference).
  virtual void write_state(std::ostream& out) const = 0;
  virtual void read_state(std::istream& in) = 0;
};

class OpenLoopController final : public Controller {
 public:
  explicit OpenLoopController(std::function<Eigen::Vector3d(double)> profile);
  std::string name() const override { return "open_loop"; }
  Eigen::Vector3d command(const ControllerInput& input) override;
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;

 private:
  std::function<Eigen::Vector3d(double)> profile_;
};

/// Per-axis gains, SI: k_p in N m/rad, k_d in N m s/rad, k_i in N m/(rad s).
struct PidGains {
  Eigen::Vector3d proportional = Eigen::Vector3d::Zero();
  Eigen::Vector3d derivative = Eigen::Vector3d::Zero();
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();
};

/// Places the closed-loop poles of each axis, I = I_sat(i, i):
///   integral_pole_ratio = 0 (PD): s^2 + 2 zeta wn s + wn^2 -> k_p = I wn^2, k_d = 2 zeta wn I;
///   alpha > 0 (PID): (s^2 + 2 zeta wn s + wn^2)(s + alpha wn) -> k_d = I (2 zeta + alpha) wn,
///   k_p = I (1 + 2 zeta alpha) wn^2, k_i = I alpha wn^3.
/// Throws std::invalid_argument for wn <= 0, zeta <= 0, alpha < 0 or a non-positive I_ii.
PidGains place_poles(const Eigen::Matrix3d& inertia, double natural_frequency, double damping_ratio,
                     double integral_pole_ratio = 0.0);

/// Rotation vector (axis * angle, angle in [0, pi]) of the rotation q.
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q);
/// Quaternion of the rotation vector v.
Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v);

class AttitudePidController final : public Controller {
 public:
  AttitudePidController(const PidGains& gains, const Eigen::Quaterniond& target);
  std::string name() const override;
  Eigen::Vector3d command(const ControllerInput& input) override;
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;

  void set_target(const Eigen::Quaterniond& target) { target_ = target.normalized(); }
  const Eigen::Quaterniond& target() const { return target_; }
  const PidGains& gains() const { return gains_; }
  /// int theta dt that a command at `time` will use (rectangle rule: each sample's error held
  /// until the next sample), rad s.
  Eigen::Vector3d integral_at(double time) const;

 private:
  PidGains gains_;
  Eigen::Quaterniond target_;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_error_ = Eigen::Vector3d::Zero();
  double last_time_ = 0.0;
  bool started_ = false;
};

class SloshCompensatedController final : public Controller {
 public:
  /// `estimator` is the EMM (coefficients from an identified model file) driven by the measured
  /// body rate, first-order hold between samples.
  SloshCompensatedController(const PidGains& gains, const Eigen::Quaterniond& target,
                             const EmmModel& estimator);
  std::string name() const override { return "pid_slosh_compensated"; }
  Eigen::Vector3d command(const ControllerInput& input) override;
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;
  /// Gamma_s_hat at the last sample.
  Eigen::Vector3d estimated_slosh_torque() const { return estimate_; }

 private:
  AttitudePidController pid_;
  EmmPlant estimator_;
  vof::FrameMotion last_motion_{};
  double last_time_ = 0.0;
  bool started_ = false;
  Eigen::Vector3d estimate_ = Eigen::Vector3d::Zero();
};

struct ReferenceGovernorParams {
  double torque_limit = 0.006; ///< N m, per axis
  double horizon = 20.0;       ///< prediction horizon, s
  double sample_period = 0.01; ///< controller sample period (command held over it), s
  Eigen::Vector3d inertia_diagonal = Eigen::Vector3d::Ones();         ///< I_sat(i, i), kg m^2
  SecondOrderTransferFunction wheel_filter = spicesat_wheel_filter(); ///< in the prediction
  double pad_pressure_bound = 0.0; ///< Pa on |G_pad . w'| of every pad; 0: no pad bound
  std::vector<Eigen::Vector3d> pad_pressure_gains; ///< G_pad per pad, Pa per rad/s^2
};

/// G_pad = -rho r_c x (x_pad - r_c) per pad (see the file comment): the frozen-liquid pad pressure
/// relative to the tank centre per unit angular acceleration, Pa per rad/s^2.
std::vector<Eigen::Vector3d> frozen_liquid_pad_gains(const std::vector<Eigen::Vector3d>& pad_points,
                                                     const Eigen::Vector3d& tank_centre,
                                                     double liquid_density);

class ReferenceGovernor final : public Controller {
 public:
  /// The governed reference starts at the attitude seen at the first sample and moves towards
  /// `target`. Prediction model per axis: the wheel filter (its state tracked from the governor's
  /// own commands) driving the rigid axis I theta'' = Gamma_rw, the command held over
  /// sample_period, propagated exactly (matrix exponential) under the PID law. Gyroscopic
  /// coupling and slosh are left out of the prediction. The delivered torque needs no separate
  /// bound: the SPICEsat filter's impulse response is positive with unit integral, so
  /// |Gamma_rw| never exceeds the largest |Gamma_cmd|.
  ReferenceGovernor(const PidGains& gains, const Eigen::Quaterniond& target,
                    const ReferenceGovernorParams& params);
  std::string name() const override { return "reference_governor"; }
  Eigen::Vector3d command(const ControllerInput& input) override;
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;
  /// The last kappa chosen (1: reference moved all the way to the target).
  double last_kappa() const { return kappa_; }
  /// Governed reference as a rotation vector from the initial attitude.
  const Eigen::Vector3d& governed_reference() const { return governed_; }

 private:
  double admissible_kappa(const Eigen::Vector3d& theta, const Eigen::Vector3d& rate,
                          const Eigen::Vector3d& integral) const;
  void advance_filter_model(double time);

  PidGains gains_;
  Eigen::Quaterniond target_;
  ReferenceGovernorParams params_;
  AttitudePidController pid_;
  /// Per axis, exact one-sample propagation of (theta, Omega, x_w1, x_w2) with u held.
  std::array<Eigen::Matrix4d, 3> transition_{};
  std::array<Eigen::Vector4d, 3> input_{};
  std::array<Eigen::Vector2d, 3> filter_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                         Eigen::Vector2d::Zero()};
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero();
  double last_time_ = 0.0;
  Eigen::Quaterniond initial_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d desired_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d governed_ = Eigen::Vector3d::Zero();
  double kappa_ = 0.0;
  bool started_ = false;
};

} // namespace sloshkit::coupling
