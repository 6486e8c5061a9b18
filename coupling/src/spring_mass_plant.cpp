// Spring-mass slosh analogue in the rotating, accelerating body frame (equations in the header;
// Abramson, NASA SP-106, ch. 6). RK4 sub-steps (order 4) with the frame motion linear in time.
#include "sloshkit/coupling/spring_mass_plant.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"

#include "rk4_substeps.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::coupling {

SpringMassPlant::SpringMassPlant(const SpringMassParams& params) : params_(params) {
  if (!(params.mass > 0.0)) {
    throw std::invalid_argument("spring-mass plant: mass must be > 0 kg, got " +
                                std::to_string(params.mass));
  }
  if (!(params.natural_frequency > 0.0)) {
    throw std::invalid_argument("spring-mass plant: natural_frequency must be > 0 rad/s, got " +
                                std::to_string(params.natural_frequency));
  }
  if (!(params.damping_ratio >= 0.0)) {
    throw std::invalid_argument("spring-mass plant: damping_ratio must be >= 0, got " +
                                std::to_string(params.damping_ratio));
  }
  if (!(params.normal_axis.norm() > 0.0)) {
    throw std::invalid_argument("spring-mass plant: normal_axis must be a non-zero vector");
  }
  const Eigen::Vector3d n = params.normal_axis.normalized();
  // e1: the body axis least aligned with n, made normal to it.
  Eigen::Vector3d seed = Eigen::Vector3d::Zero();
  Eigen::Index least = 0;
  n.cwiseAbs().minCoeff(&least);
  seed(least) = 1.0;
  const Eigen::Vector3d e1 = (seed - seed.dot(n) * n).normalized();
  basis_.col(0) = e1;
  basis_.col(1) = n.cross(e1);
}

void SpringMassPlant::set_initial_condition(const Eigen::Vector2d& displacement,
                                            const Eigen::Vector2d& velocity) {
  state_ << displacement, velocity;
  trial_ = state_;
}

FrozenLiquid SpringMassPlant::frozen_liquid() const {
  const Eigen::Vector3d& r = params_.attachment_point;
  FrozenLiquid f;
  f.mass = params_.mass;
  f.centre = r;
  f.inertia = params_.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  return f;
}

SpringMassPlant::State SpringMassPlant::rate(const State& s, const vof::FrameMotion& m) const {
  const double omega = params_.natural_frequency;
  const Eigen::Vector3d r = params_.attachment_point + basis_ * s.head<2>();
  const Eigen::Vector3d v = basis_ * s.tail<2>();
  const Eigen::Vector3d& w = m.angular_velocity;
  const Eigen::Vector3d inertial = m.origin_acceleration + m.angular_acceleration.cross(r) +
                                   w.cross(w.cross(r)) + 2.0 * w.cross(v) - m.gravity;
  State d;
  d.head<2>() = s.tail<2>();
  d.tail<2>() = -omega * omega * s.head<2>() - 2.0 * params_.damping_ratio * omega * s.tail<2>() -
                basis_.transpose() * inertial;
  return d;
}

SloshLoads SpringMassPlant::loads(const State& s, const vof::FrameMotion& m) const {
  const Eigen::Vector3d r = params_.attachment_point + basis_ * s.head<2>();
  const Eigen::Vector3d v = basis_ * s.tail<2>();
  const Eigen::Vector3d relative_acceleration = basis_ * rate(s, m).tail<2>();
  const Eigen::Vector3d& w = m.angular_velocity;
  const Eigen::Vector3d force =
      -params_.mass * (m.origin_acceleration + m.angular_acceleration.cross(r) +
                       w.cross(w.cross(r)) + 2.0 * w.cross(v) + relative_acceleration - m.gravity);
  return loads_from_total(frozen_liquid(), m, force, r.cross(force));
}

SloshLoads SpringMassPlant::start(const vof::FrameMotion& motion) {
  motion_ = motion;
  trial_motion_ = motion;
  trial_ = state_;
  return loads(state_, motion);
}

SloshLoads SpringMassPlant::trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                                       double dt) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument("spring-mass plant: time step must be > 0 s");
  }
  const State s = detail::rk4_substeps(
      state_, start, end, dt, params_.natural_frequency,
      [this](const State& x, const vof::FrameMotion& m) { return rate(x, m); });
  trial_ = s;
  trial_motion_ = end;
  return loads(s, end);
}

void SpringMassPlant::accept() {
  state_ = trial_;
  motion_ = trial_motion_;
}

LiquidDiagnostics SpringMassPlant::diagnostics() const {
  const Eigen::Vector3d r = params_.attachment_point + basis_ * state_.head<2>();
  const Eigen::Vector3d v = basis_ * state_.tail<2>();
  const Eigen::Vector3d absolute = motion_.angular_velocity.cross(r) + v;
  LiquidDiagnostics d;
  d.centre_of_mass = r;
  d.kinetic_energy = 0.5 * params_.mass * v.squaredNorm();
  d.has_momentum = true;
  d.linear_momentum = params_.mass * absolute;
  d.angular_momentum = params_.mass * r.cross(absolute);
  return d;
}

void SpringMassPlant::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("spring_mass"));
  checkpoint::put<4>(out, state_);
  checkpoint::put(out, motion_);
}

void SpringMassPlant::read_state(std::istream& in) {
  checkpoint::expect(in, "spring_mass");
  state_ = checkpoint::get_vector<4>(in);
  motion_ = checkpoint::get_motion(in);
  trial_ = state_;
  trial_motion_ = motion_;
}

} // namespace sloshkit::coupling
