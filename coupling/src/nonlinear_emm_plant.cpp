// The three-axis nonlinear EMM plant (equations in nonlinear_emm_plant.hpp): RK4 sub-steps with
// the frame motion linear in time; the loads from the spring and damper reaction.
#include "sloshkit/coupling/nonlinear_emm_plant.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"

#include "rk4_substeps.hpp"

#include <stdexcept>
#include <string>

namespace sloshkit::coupling {

NonlinearEmmPlant::NonlinearEmmPlant(const NonlinearEmmParams& params)
    : params_(params), stiffness_(params.natural_frequency.cwiseProduct(params.natural_frequency)),
      damping_(2.0 * params.damping_ratio.cwiseProduct(params.natural_frequency)) {
  if (!(params.slosh_mass > 0.0)) {
    throw std::invalid_argument("nonlinear EMM plant: slosh_mass must be > 0 kg, got " +
                                std::to_string(params.slosh_mass));
  }
  if (!(params.natural_frequency.minCoeff() > 0.0)) {
    throw std::invalid_argument("nonlinear EMM plant: every natural_frequency must be > 0 rad/s");
  }
  if (!(params.damping_ratio.minCoeff() >= 0.0)) {
    throw std::invalid_argument("nonlinear EMM plant: every damping_ratio must be >= 0");
  }
  if (!(params.non_rotating_inertia.minCoeff() >= 0.0)) {
    throw std::invalid_argument("nonlinear EMM plant: every non_rotating_inertia must be >= 0 kg "
                                "m^2");
  }
}

FrozenLiquid NonlinearEmmPlant::frozen_liquid() const {
  const Eigen::Vector3d& r = params_.rest_position;
  FrozenLiquid f;
  f.mass = params_.slosh_mass;
  f.centre = r;
  f.inertia =
      params_.slosh_mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  f.inertia.diagonal() += params_.non_rotating_inertia;
  return f;
}

NonlinearEmmPlant::State NonlinearEmmPlant::rate(const State& s, const vof::FrameMotion& m) const {
  const Eigen::Vector3d q = s.head<3>();
  const Eigen::Vector3d v = s.tail<3>();
  const Eigen::Vector3d r = params_.rest_position + q;
  const Eigen::Vector3d& w = m.angular_velocity;
  State d;
  d.head<3>() = v;
  d.tail<3>() = -stiffness_.cwiseProduct(q) - damping_.cwiseProduct(v) -
                (m.origin_acceleration + m.angular_acceleration.cross(r) + w.cross(w.cross(r)) +
                 2.0 * w.cross(v) - m.gravity);
  return d;
}

SloshLoads NonlinearEmmPlant::loads(const State& s, const vof::FrameMotion& m) const {
  const Eigen::Vector3d r = params_.rest_position + s.head<3>();
  const Eigen::Vector3d force = params_.slosh_mass * (stiffness_.cwiseProduct(s.head<3>()) +
                                                      damping_.cwiseProduct(s.tail<3>()));
  return loads_from_total(frozen_liquid(), m, force, r.cross(force));
}

SloshLoads NonlinearEmmPlant::start(const vof::FrameMotion& motion) {
  motion_ = motion;
  trial_motion_ = motion;
  trial_ = state_;
  return loads(state_, motion);
}

SloshLoads NonlinearEmmPlant::trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                                         double dt) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument("nonlinear EMM plant: time step must be > 0 s");
  }
  trial_ = detail::rk4_substeps(
      state_, start, end, dt, params_.natural_frequency.maxCoeff(),
      [this](const State& x, const vof::FrameMotion& m) { return rate(x, m); });
  trial_motion_ = end;
  return loads(trial_, end);
}

void NonlinearEmmPlant::accept() {
  state_ = trial_;
  motion_ = trial_motion_;
}

LiquidDiagnostics NonlinearEmmPlant::diagnostics() const {
  const Eigen::Vector3d r = params_.rest_position + state_.head<3>();
  const Eigen::Vector3d v = state_.tail<3>();
  const Eigen::Vector3d absolute = motion_.angular_velocity.cross(r) + v;
  LiquidDiagnostics d;
  d.centre_of_mass = r;
  d.kinetic_energy = 0.5 * params_.slosh_mass * v.squaredNorm();
  // D does not turn with the tank, so it carries no angular momentum.
  d.has_momentum = true;
  d.linear_momentum = params_.slosh_mass * absolute;
  d.angular_momentum = params_.slosh_mass * r.cross(absolute);
  return d;
}

void NonlinearEmmPlant::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("nonlinear_emm"));
  checkpoint::put<6>(out, state_);
  checkpoint::put(out, motion_);
}

void NonlinearEmmPlant::read_state(std::istream& in) {
  checkpoint::expect(in, "nonlinear_emm");
  state_ = checkpoint::get_vector<6>(in);
  motion_ = checkpoint::get_motion(in);
  trial_ = state_;
  trial_motion_ = motion_;
}

} // namespace sloshkit::coupling
