// Attitude controllers: open loop, PID with pole-placement gains, PID with EMM slosh compensation
// and a scalar reference governor (equations and references in the header).
#include "sloshkit/coupling/controller.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sloshkit::coupling {

OpenLoopController::OpenLoopController(std::function<Eigen::Vector3d(double)> profile)
    : profile_(std::move(profile)) {
  if (!profile_) {
    throw std::invalid_argument("open-loop controller: empty torque profile");
  }
}

Eigen::Vector3d OpenLoopController::command(const ControllerInput& input) {
  return profile_(input.time);
}

PidGains place_poles(const Eigen::Matrix3d& inertia, double natural_frequency, double damping_ratio,
                     double integral_pole_ratio) {
  if (!(natural_frequency > 0.0)) {
    throw std::invalid_argument("pole placement: natural_frequency must be > 0 rad/s, got " +
                                std::to_string(natural_frequency));
  }
  if (!(damping_ratio > 0.0)) {
    throw std::invalid_argument("pole placement: damping_ratio must be > 0, got " +
                                std::to_string(damping_ratio));
  }
  if (!(integral_pole_ratio >= 0.0)) {
    throw std::invalid_argument("pole placement: integral_pole_ratio must be >= 0, got " +
                                std::to_string(integral_pole_ratio));
  }
  const double wn = natural_frequency;
  const double zeta = damping_ratio;
  const double alpha = integral_pole_ratio;
  PidGains g;
  for (int axis = 0; axis < 3; ++axis) {
    const double i = inertia(axis, axis);
    if (!(i > 0.0)) {
      throw std::invalid_argument("pole placement: inertia diagonal must be > 0 kg m^2");
    }
    g.proportional(axis) = i * (1.0 + 2.0 * zeta * alpha) * wn * wn;
    g.derivative(axis) = i * (2.0 * zeta + alpha) * wn;
    g.integral(axis) = i * alpha * wn * wn * wn;
  }
  return g;
}

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  // The shorter of the two equivalent rotations; atan2 keeps small angles accurate.
  const Eigen::Quaterniond p = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  const double s = p.vec().norm();
  if (s == 0.0) {
    return Eigen::Vector3d::Zero();
  }
  const double angle = 2.0 * std::atan2(s, p.w());
  return (angle / s) * p.vec();
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0.0) {
    return Eigen::Quaterniond::Identity();
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

AttitudePidController::AttitudePidController(const PidGains& gains,
                                             const Eigen::Quaterniond& target)
    : gains_(gains), target_(target.normalized()) {
  if (!gains.proportional.allFinite() || !gains.derivative.allFinite() ||
      !gains.integral.allFinite() || gains.proportional.minCoeff() < 0.0 ||
      gains.derivative.minCoeff() < 0.0 || gains.integral.minCoeff() < 0.0) {
    throw std::invalid_argument("attitude PID: gains must be finite and >= 0");
  }
}

std::string AttitudePidController::name() const {
  return gains_.integral.isZero(0.0) ? "pd" : "pid";
}

Eigen::Vector3d AttitudePidController::integral_at(double time) const {
  return started_ ? Eigen::Vector3d(integral_ + (time - last_time_) * last_error_)
                  : Eigen::Vector3d::Zero();
}

Eigen::Vector3d AttitudePidController::command(const ControllerInput& input) {
  const Eigen::Vector3d error = rotation_vector(target_.conjugate() * input.attitude);
  integral_ = integral_at(input.time);
  last_error_ = error;
  last_time_ = input.time;
  started_ = true;
  return -gains_.proportional.cwiseProduct(error) -
         gains_.derivative.cwiseProduct(input.angular_velocity) -
         gains_.integral.cwiseProduct(integral_);
}

SloshCompensatedController::SloshCompensatedController(const PidGains& gains,
                                                       const Eigen::Quaterniond& target,
                                                       const EmmModel& estimator)
    : pid_(gains, target), estimator_(estimator) {}

Eigen::Vector3d SloshCompensatedController::command(const ControllerInput& input) {
  vof::FrameMotion motion;
  motion.angular_velocity = input.angular_velocity;
  if (!started_) {
    estimator_.start(motion);
    started_ = true;
  } else if (input.time > last_time_) {
    estimator_.trial_step(last_motion_, motion, input.time - last_time_);
    estimator_.accept();
  }
  last_motion_ = motion;
  last_time_ = input.time;
  estimate_ = estimator_.slosh_torque();
  return pid_.command(input) - estimate_;
}

ReferenceGovernor::ReferenceGovernor(const PidGains& gains, const Eigen::Quaterniond& target,
                                     const ReferenceGovernorParams& params)
    : gains_(gains), target_(target.normalized()), params_(params), pid_(gains, target) {
  if (!(params.torque_limit > 0.0) || !(params.horizon > 0.0) || !(params.sample_period > 0.0) ||
      !(params.inertia_diagonal.minCoeff() > 0.0) || !(params.pad_pressure_bound >= 0.0)) {
    throw std::invalid_argument("reference governor: torque_limit, horizon, sample_period and "
                                "the inertia diagonal must all be > 0, pad_pressure_bound >= 0");
  }
  const SecondOrderTransferFunction& f = params.wheel_filter;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    // Continuous model (theta, Omega, x_w1, x_w2), input u = Gamma_cmd, ZOH over the sample via
    // the exponential of the augmented matrix [[A, B], [0, 0]].
    Eigen::Matrix<double, 5, 5> augmented = Eigen::Matrix<double, 5, 5>::Zero();
    augmented(0, 1) = 1.0;
    augmented(1, 2) = 1.0 / params.inertia_diagonal(static_cast<int>(axis));
    augmented.block<2, 2>(2, 2) = f.state_matrix();
    augmented.block<2, 1>(2, 4) = f.input_vector();
    const Eigen::Matrix<double, 5, 5> e = (augmented * params.sample_period).exp();
    transition_[axis] = e.topLeftCorner<4, 4>();
    input_[axis] = e.block<4, 1>(0, 4);
  }
}

void ReferenceGovernor::advance_filter_model(double time) {
  // The wheel filter model follows the governor's own commands, each held until the next sample.
  if (!started_ || time <= last_time_) {
    return;
  }
  const DiscreteSecondOrder d = discretise(params_.wheel_filter, time - last_time_);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    filter_[axis] = d.step_zoh(filter_[axis], last_command_(static_cast<int>(axis)));
  }
}

double ReferenceGovernor::admissible_kappa(const Eigen::Vector3d& theta,
                                           const Eigen::Vector3d& rate,
                                           const Eigen::Vector3d& integral) const {
  // The command along the predicted trajectory is affine in kappa: a_k + kappa b_k, with a_k the
  // response from the present state to the present reference v and b_k the response from rest to
  // the reference increment r - v. Collect the interval of kappa keeping |a_k + kappa b_k| <= L.
  const double t = params_.sample_period;
  const int steps = std::max(1, static_cast<int>(std::ceil(params_.horizon / t)));
  const double limit = params_.torque_limit;
  double lower = 0.0;
  double upper = 1.0;
  // Keeps |a + kappa b| <= bound.
  const auto constrain = [&](double a, double b, double bound) {
    if (b > 0.0) {
      upper = std::min(upper, (bound - a) / b);
      lower = std::max(lower, (-bound - a) / b);
    } else if (b < 0.0) {
      upper = std::min(upper, (-bound - a) / b);
      lower = std::max(lower, (bound - a) / b);
    }
  };
  // Predicted angular acceleration w' = Gamma_rw / I (delivered torque = filter output x_w1),
  // affine in kappa like the command, for the pad-pressure bound.
  const bool pads = params_.pad_pressure_bound > 0.0 && !params_.pad_pressure_gains.empty();
  std::vector<Eigen::Vector3d> rate_a(pads ? static_cast<std::size_t>(steps) : 0U,
                                      Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> rate_b(rate_a.size(), Eigen::Vector3d::Zero());
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const int i = static_cast<int>(axis);
    const double kp = gains_.proportional(i);
    const double kd = gains_.derivative(i);
    const double ki = gains_.integral(i);
    Eigen::Vector4d xa(theta(i), rate(i), filter_[axis](0), filter_[axis](1));
    Eigen::Vector4d xb = Eigen::Vector4d::Zero();
    double in_a = integral(i);
    double in_b = 0.0;
    const double v = governed_(i);
    const double dv = desired_(i) - governed_(i);
    for (int k = 0; k < steps; ++k) {
      const double e_a = xa(0) - v;
      const double e_b = xb(0) - dv;
      const double a = -kp * e_a - kd * xa(1) - ki * in_a;
      const double b = -kp * e_b - kd * xb(1) - ki * in_b;
      constrain(a, b, limit);
      if (pads) {
        const double inertia = params_.inertia_diagonal(i);
        rate_a[static_cast<std::size_t>(k)](i) = xa(2) / inertia;
        rate_b[static_cast<std::size_t>(k)](i) = xb(2) / inertia;
      }
      xa = transition_[axis] * xa + input_[axis] * a;
      xb = transition_[axis] * xb + input_[axis] * b;
      in_a += t * e_a;
      in_b += t * e_b;
    }
  }
  for (std::size_t k = 0; k < rate_a.size(); ++k) {
    for (const Eigen::Vector3d& g : params_.pad_pressure_gains) {
      constrain(g.dot(rate_a[k]), g.dot(rate_b[k]), params_.pad_pressure_bound);
    }
  }
  // Infeasible (the present state already forces a violation): hold the reference.
  return upper >= lower ? std::clamp(upper, 0.0, 1.0) : 0.0;
}

Eigen::Vector3d ReferenceGovernor::command(const ControllerInput& input) {
  advance_filter_model(input.time);
  if (!started_) {
    initial_ = input.attitude.normalized();
    desired_ = rotation_vector(initial_.conjugate() * target_);
    governed_ = Eigen::Vector3d::Zero();
    started_ = true;
  }
  const Eigen::Vector3d theta = rotation_vector(initial_.conjugate() * input.attitude);
  kappa_ = admissible_kappa(theta, input.angular_velocity, pid_.integral_at(input.time));
  governed_ += kappa_ * (desired_ - governed_);
  pid_.set_target(initial_ * from_rotation_vector(governed_));
  last_command_ = pid_.command(input);
  last_time_ = input.time;
  return last_command_;
}

std::vector<Eigen::Vector3d> frozen_liquid_pad_gains(const std::vector<Eigen::Vector3d>& pad_points,
                                                     const Eigen::Vector3d& tank_centre,
                                                     double liquid_density) {
  std::vector<Eigen::Vector3d> gains;
  gains.reserve(pad_points.size());
  for (const Eigen::Vector3d& x : pad_points) {
    gains.push_back(-liquid_density * tank_centre.cross(x - tank_centre));
  }
  return gains;
}

void OpenLoopController::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("open_loop"));
}

void OpenLoopController::read_state(std::istream& in) {
  checkpoint::expect(in, "open_loop");
}

void AttitudePidController::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("pid"));
  checkpoint::put(out, target_);
  checkpoint::put<3>(out, integral_);
  checkpoint::put<3>(out, last_error_);
  checkpoint::put(out, last_time_);
  checkpoint::put(out, static_cast<long>(started_));
}

void AttitudePidController::read_state(std::istream& in) {
  checkpoint::expect(in, "pid");
  target_ = checkpoint::get_quaternion(in);
  integral_ = checkpoint::get_vector<3>(in);
  last_error_ = checkpoint::get_vector<3>(in);
  last_time_ = checkpoint::get_double(in);
  started_ = checkpoint::get_long(in) != 0;
}

void SloshCompensatedController::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("pid_slosh_compensated"));
  pid_.write_state(out);
  estimator_.write_state(out);
  checkpoint::put(out, last_motion_);
  checkpoint::put(out, last_time_);
  checkpoint::put(out, static_cast<long>(started_));
  checkpoint::put<3>(out, estimate_);
}

void SloshCompensatedController::read_state(std::istream& in) {
  checkpoint::expect(in, "pid_slosh_compensated");
  pid_.read_state(in);
  estimator_.read_state(in);
  last_motion_ = checkpoint::get_motion(in);
  last_time_ = checkpoint::get_double(in);
  started_ = checkpoint::get_long(in) != 0;
  estimate_ = checkpoint::get_vector<3>(in);
}

void ReferenceGovernor::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("reference_governor"));
  pid_.write_state(out);
  for (const Eigen::Vector2d& x : filter_) {
    checkpoint::put<2>(out, x);
  }
  checkpoint::put<3>(out, last_command_);
  checkpoint::put(out, last_time_);
  checkpoint::put(out, initial_);
  checkpoint::put<3>(out, desired_);
  checkpoint::put<3>(out, governed_);
  checkpoint::put(out, kappa_);
  checkpoint::put(out, static_cast<long>(started_));
}

void ReferenceGovernor::read_state(std::istream& in) {
  checkpoint::expect(in, "reference_governor");
  pid_.read_state(in);
  for (Eigen::Vector2d& x : filter_) {
    x = checkpoint::get_vector<2>(in);
  }
  last_command_ = checkpoint::get_vector<3>(in);
  last_time_ = checkpoint::get_double(in);
  initial_ = checkpoint::get_quaternion(in);
  desired_ = checkpoint::get_vector<3>(in);
  governed_ = checkpoint::get_vector<3>(in);
  kappa_ = checkpoint::get_double(in);
  started_ = checkpoint::get_long(in) != 0;
}

} // namespace sloshkit::coupling
