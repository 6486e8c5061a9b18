// The coupled stepping loop: sensors -> controller -> wheels -> rigid body (frozen liquid
// implicit, slosh load explicit) -> frame motion -> plant, with optional sub-iterations
// (algorithm in the header; partitioned coupling as in Felippa, Park & Farhat, "Partitioned
// analysis of coupled mechanical systems", CMAME 190 (2001)).
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace sloshkit::coupling {

namespace {

FrozenLiquid checked_frozen_liquid(const std::unique_ptr<SloshPlant>& plant) {
  if (!plant) {
    throw std::invalid_argument("coupled simulation: no slosh plant given");
  }
  return plant->frozen_liquid();
}

/// Throws std::runtime_error naming `quantity` when a component of `value` is NaN or infinite.
template <class Vector>
void require_finite(const Vector& value, const char* quantity, const char* unit, double time) {
  if (value.allFinite()) {
    return;
  }
  std::string components;
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    char text[32];
    std::snprintf(text, sizeof text, "%s%.3g", i == 0 ? "" : ", ", value[i]);
    components += text;
  }
  char text[320];
  std::snprintf(text, sizeof text,
                "coupled simulation: at t = %.6g s the %s is not finite: (%s)%s%s", time, quantity,
                components.c_str(), *unit != '\0' ? " " : "", unit);
  throw std::runtime_error(text);
}

/// Every quantity a step produces and the history records must be finite: a NaN or an overflow in
/// any plant or in the rigid body would otherwise run on silently into every later row.
void require_finite_state(const CoupledSimulation& sim) {
  const double t = sim.time();
  const RigidBodyState& s = sim.state();
  require_finite(s.angular_velocity, "angular velocity", "rad/s", t);
  require_finite(s.attitude.coeffs(), "attitude quaternion (x, y, z, w)", "", t);
  require_finite(s.wheel_momentum, "wheel momentum", "N m s", t);
  require_finite(s.origin_velocity, "velocity of O", "m/s", t);
  require_finite(s.origin_position, "position of O", "m", t);
  require_finite(s.transferred_slosh_momentum, "transferred slosh momentum", "N m s", t);
  require_finite(sim.motion().angular_acceleration, "angular acceleration", "rad/s^2", t);
  require_finite(sim.motion().origin_acceleration, "acceleration of O", "m/s^2", t);
  const SloshLoads& loads = sim.loads();
  const std::string plant = sim.plant().name();
  require_finite(loads.force, (plant + " plant's force on the tank").c_str(), "N", t);
  require_finite(loads.moment_about_origin, (plant + " plant's moment about O").c_str(), "N m", t);
  require_finite(loads.slosh_force, (plant + " plant's slosh force").c_str(), "N", t);
  require_finite(loads.slosh_torque, (plant + " plant's slosh torque").c_str(), "N m", t);
  if (const std::optional<SloshLoads> second = sim.plant().independent_loads()) {
    require_finite(second->force, (plant + " plant's independent force").c_str(), "N", t);
    require_finite(second->moment_about_origin,
                   (plant + " plant's independent moment about O").c_str(), "N m", t);
    require_finite(second->slosh_force, (plant + " plant's independent slosh force").c_str(), "N",
                   t);
    require_finite(second->slosh_torque, (plant + " plant's independent slosh torque").c_str(),
                   "N m", t);
  }
  const LiquidDiagnostics liquid = sim.plant().diagnostics();
  require_finite(liquid.centre_of_mass, (plant + " plant's liquid centre of mass").c_str(), "m", t);
  require_finite(Eigen::Vector2d(liquid.volume_error, liquid.kinetic_energy),
                 (plant + " plant's (volume error, kinetic energy)").c_str(), "(-, J)", t);
  const std::vector<double>& pads = sim.pad_pressures();
  require_finite(
      Eigen::Map<const Eigen::VectorXd>(pads.data(), static_cast<Eigen::Index>(pads.size())),
      "pad pressures", "Pa", t);
}

} // namespace

CoupledSimulation::CoupledSimulation(const SimulationConfig& config,
                                     std::unique_ptr<SloshPlant> plant,
                                     std::unique_ptr<Controller> controller,
                                     std::vector<Gyro> gyros,
                                     std::vector<Accelerometer> accelerometers,
                                     std::vector<PadSensor> pad_sensors)
    : config_(config), plant_(std::move(plant)), controller_(std::move(controller)),
      gyros_(std::move(gyros)), accelerometers_(std::move(accelerometers)),
      pad_sensors_(std::move(pad_sensors)), frozen_(checked_frozen_liquid(plant_)),
      body_(combine(config.dry_body, frozen_)), wheels_(config.wheels),
      state_(config.initial_state), time_(config.start_time) {
  if (!(config.time_step > 0.0) || !std::isfinite(config.time_step)) {
    throw std::invalid_argument("coupled simulation: time_step must be > 0 s, got " +
                                std::to_string(config.time_step));
  }
  if (!(config.end_time >= config.start_time)) {
    throw std::invalid_argument("coupled simulation: end_time must be >= start_time");
  }
  if (config.sub_iterations < 0 || config.history_interval < 1) {
    throw std::invalid_argument(
        "coupled simulation: sub_iterations must be >= 0 and history_interval >= 1");
  }
  if (!config.prescribed_rate && !controller_) {
    throw std::invalid_argument("coupled simulation: a controller is needed unless the motion "
                                "is prescribed");
  }
  if (config.control_gyro >= static_cast<int>(gyros_.size()) || config.control_gyro < -1) {
    throw std::invalid_argument("coupled simulation: control_gyro " +
                                std::to_string(config.control_gyro) + " but " +
                                std::to_string(gyros_.size()) + " gyros");
  }
  if (config.controller_period > 0.0) {
    controller_clock_.emplace(1.0 / config.controller_period, "controller");
  }
  state_.attitude.normalize();
  if (config_.prescribed_rate) {
    state_.angular_velocity = config_.prescribed_rate->angular_velocity(time_);
    motion_ = config_.prescribed_rate->motion(time_, true, config_.gravity);
    loads_ = plant_->start(motion_);
  } else {
    // The initial loads may depend on w' and a_O, which depend on the loads (added mass of the
    // sloshing liquid): iterate this algebraic fixed point, a contraction with factor about
    // m_s |r|^2 / I_sat for a plant of slosh mass m_s at distance |r|.
    const Eigen::Vector3d wheel = wheels_.delivered(state_.wheel_momentum);
    motion_ = motion_from(state_, wheel, SloshLoads{});
    for (int pass = 0; pass < 100; ++pass) {
      loads_ = plant_->start(motion_);
      const vof::FrameMotion updated = motion_from(state_, wheel, loads_);
      const double change = (updated.angular_acceleration - motion_.angular_acceleration).norm() +
                            (updated.origin_acceleration - motion_.origin_acceleration).norm();
      const double scale = updated.angular_acceleration.norm() + updated.origin_acceleration.norm();
      motion_ = updated;
      if (change <= 1e-14 * scale) {
        break;
      }
    }
    loads_ = plant_->start(motion_);
  }
  initial_momentum_ = total_angular_momentum();
  pad_pressures_.assign(plant_->pad_pressures().size(), 0.0);
  require_finite_state(*this);
}

void CoupledSimulation::update_pads() {
  const std::vector<double> raw = plant_->pad_pressures();
  if (raw.empty()) {
    return;
  }
  if (pad_tare_.empty()) {
    pad_tare_ = raw;
  }
  pad_pressures_.resize(raw.size());
  for (std::size_t p = 0; p < raw.size(); ++p) {
    pad_pressures_[p] = raw[p] - pad_tare_[p];
    if (std::abs(pad_pressures_[p]) > summary_.peak_pad_pressure) {
      summary_.peak_pad_pressure = std::abs(pad_pressures_[p]);
      summary_.peak_pad = static_cast<int>(p);
      summary_.peak_pad_time = time_;
    }
  }
}

vof::FrameMotion CoupledSimulation::motion_from(const RigidBodyState& s,
                                                const Eigen::Vector3d& wheel_torque,
                                                const SloshLoads& loads) const {
  const BodyAccelerations acc = body_.accelerations(
      s.angular_velocity, s.wheel_momentum,
      wheel_torque + loads.slosh_torque + config_.disturbance_torque, loads.slosh_force);
  vof::FrameMotion m;
  m.angular_velocity = s.angular_velocity;
  m.angular_acceleration = acc.angular;
  m.origin_acceleration = acc.origin;
  m.gravity = config_.gravity;
  return m;
}

bool CoupledSimulation::finished() const {
  return time_ >= config_.end_time - 1e-9 * config_.time_step;
}

void CoupledSimulation::sample_sensors() {
  for (std::size_t i = 0; i < gyros_.size(); ++i) {
    if (gyros_[i].due(time_)) {
      const SensorSample& sample = gyros_[i].sample(time_, state_.angular_velocity);
      if (static_cast<int>(i) == config_.control_gyro) {
        measured_rate_ = sample.value;
      }
    }
  }
  for (Accelerometer& a : accelerometers_) {
    if (a.due(time_)) {
      a.sample(time_, motion_);
    }
  }
  for (PadSensor& p : pad_sensors_) {
    if (p.due(time_)) {
      p.sample(time_, pad_pressures_);
    }
  }
}

Eigen::Vector3d CoupledSimulation::total_angular_momentum() const {
  const LiquidDiagnostics liquid = plant_->diagnostics();
  const Eigen::Vector3d& w = state_.angular_velocity;
  const Eigen::Matrix3d rotation = state_.attitude.toRotationMatrix();
  const DryBody& dry = config_.dry_body;
  Eigen::Vector3d liquid_angular = frozen_.inertia * w + state_.transferred_slosh_momentum;
  Eigen::Vector3d liquid_linear = w.cross(frozen_.mass * frozen_.centre);
  if (liquid.has_momentum) {
    liquid_angular = liquid.angular_momentum;
    liquid_linear = liquid.linear_momentum;
  }
  // L = R (L_rel) + r_O x (m v_O + R P_rel) + R c x v_O, with L_rel and P_rel relative to O.
  const Eigen::Vector3d dry_first_moment = dry.mass * dry.centre_of_mass;
  const Eigen::Vector3d relative_angular = dry.inertia * w + state_.wheel_momentum + liquid_angular;
  const Eigen::Vector3d relative_linear = w.cross(dry_first_moment) + liquid_linear;
  const Eigen::Vector3d first_moment = dry_first_moment + frozen_.mass * liquid.centre_of_mass;
  const double mass = dry.mass + frozen_.mass;
  const Eigen::Vector3d& r_o = state_.origin_position;
  const Eigen::Vector3d& v_o = state_.origin_velocity;
  return rotation * relative_angular + r_o.cross(mass * v_o + rotation * relative_linear) +
         (rotation * first_moment).cross(v_o);
}

void CoupledSimulation::record(const Eigen::Vector3d& wheel_torque) {
  const LiquidDiagnostics liquid = plant_->diagnostics();
  HistoryRow row;
  row.time = time_;
  row.attitude = state_.attitude;
  row.angular_velocity = state_.angular_velocity;
  row.angular_acceleration = motion_.angular_acceleration;
  row.commanded_torque = command_;
  row.wheel_torque = wheel_torque;
  row.wheel_momentum = state_.wheel_momentum;
  row.loads = loads_;
  row.liquid_centre_of_mass = liquid.centre_of_mass;
  row.volume_error = liquid.volume_error;
  row.kinetic_energy_rigid =
      0.5 * state_.angular_velocity.dot(body_.mass_properties().inertia * state_.angular_velocity);
  row.kinetic_energy_slosh = liquid.kinetic_energy;
  row.angular_momentum = total_angular_momentum();
  row.independent_loads = plant_->independent_loads();
  history_.push_back(row);
  pad_history_.push_back({time_, pad_pressures_});
}

void CoupledSimulation::update_summary() {
  summary_.peak_slosh_force = summary_.peak_slosh_force.cwiseMax(loads_.slosh_force.cwiseAbs());
  summary_.peak_slosh_torque = summary_.peak_slosh_torque.cwiseMax(loads_.slosh_torque.cwiseAbs());
  // Relative to the larger of |L(0)| and the largest structure + wheel momentum of the run (a
  // spacecraft starting at rest has L(0) = 0).
  momentum_scale_ = std::max({momentum_scale_, initial_momentum_.norm(),
                              (body_.mass_properties().inertia * state_.angular_velocity).norm() +
                                  state_.wheel_momentum.norm()});
  peak_momentum_drift_ =
      std::max(peak_momentum_drift_, (total_angular_momentum() - initial_momentum_).norm());
  summary_.peak_angular_momentum_drift =
      momentum_scale_ > 0.0 ? peak_momentum_drift_ / momentum_scale_ : peak_momentum_drift_;
  summary_.final_time = time_;
  summary_.steps = step_count_;
}

void CoupledSimulation::step() {
  if (finished()) {
    return;
  }
  // Step times are start + k dt (no accumulated round-off), the last one shortened to end_time.
  double next_time = config_.start_time + static_cast<double>(step_count_ + 1) * config_.time_step;
  if (next_time > config_.end_time - 1e-9 * config_.time_step) {
    next_time = config_.end_time;
  }
  const double dt = next_time - time_;
  if (step_count_ == 0) {
    update_summary();
  }
  sample_sensors();

  if (config_.prescribed_rate) {
    const PrescribedRate& rate = *config_.prescribed_rate;
    const vof::FrameMotion end = rate.motion(time_ + dt, false, config_.gravity);
    const vof::FrameMotion start = rate.motion(time_, true, config_.gravity);
    if (step_count_ % config_.history_interval == 0) {
      record(Eigen::Vector3d::Zero());
    }
    const SloshLoads next_loads = plant_->trial_step(start, end, dt);
    ++summary_.plant_steps;
    plant_->accept();
    // Attitude from the prescribed rate: RK4 on q' = q (x) (0, w(t)) / 2.
    const auto qdot = [&](const Eigen::Quaterniond& q, double t) {
      const Eigen::Vector3d w = rate.angular_velocity(t);
      return Eigen::Vector4d(0.5 * (q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z())).coeffs());
    };
    const Eigen::Quaterniond q0 = state_.attitude;
    const auto shifted = [&](const Eigen::Vector4d& k, double h) {
      Eigen::Quaterniond q;
      q.coeffs() = q0.coeffs() + h * k;
      return q;
    };
    const Eigen::Vector4d k1 = qdot(q0, time_);
    const Eigen::Vector4d k2 = qdot(shifted(k1, 0.5 * dt), time_ + 0.5 * dt);
    const Eigen::Vector4d k3 = qdot(shifted(k2, 0.5 * dt), time_ + 0.5 * dt);
    const Eigen::Vector4d k4 = qdot(shifted(k3, dt), time_ + dt);
    state_.attitude = shifted((k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0, dt).normalized();
    state_.angular_velocity = end.angular_velocity;
    motion_ = end;
    loads_ = next_loads;
    time_ = next_time;
    ++step_count_;
    update_pads();
    require_finite_state(*this);
    update_summary();
    return;
  }

  const bool control_due = !controller_clock_ || controller_clock_->due(time_);
  if (control_due) {
    ControllerInput input;
    input.time = time_;
    input.attitude = state_.attitude;
    input.angular_velocity = config_.control_gyro >= 0 ? measured_rate_ : state_.angular_velocity;
    command_ = controller_->command(input);
    if (controller_clock_) {
      controller_clock_->advance(time_);
    }
  }
  const WheelTorqueOverStep wheel = wheels_.preview(command_, state_.wheel_momentum, dt);
  if (step_count_ % config_.history_interval == 0) {
    record(wheel.torque[0]);
  }
  summary_.peak_wheel_torque = summary_.peak_wheel_torque.cwiseMax(wheel.torque[0].cwiseAbs());

  RigidBodyLoads body_loads;
  body_loads.wheel_torque = wheel.torque;
  body_loads.slosh_force_start = loads_.slosh_force;
  body_loads.slosh_torque_start = loads_.slosh_torque;
  body_loads.disturbance_torque = config_.disturbance_torque;
  SloshLoads end_estimate = loads_;
  if (config_.predictor == SloshLoadPredictor::linear && step_count_ > 0) {
    end_estimate.slosh_force = 2.0 * loads_.slosh_force - previous_loads_.slosh_force;
    end_estimate.slosh_torque = 2.0 * loads_.slosh_torque - previous_loads_.slosh_torque;
  }
  RigidBodyState next;
  vof::FrameMotion end_motion;
  SloshLoads next_loads;
  for (int pass = 0;; ++pass) {
    body_loads.slosh_force_end = end_estimate.slosh_force;
    body_loads.slosh_torque_end = end_estimate.slosh_torque;
    next = body_.step(state_, body_loads, dt);
    end_motion = motion_from(next, wheel.torque[2], end_estimate);
    next_loads = plant_->trial_step(motion_, end_motion, dt);
    ++summary_.plant_steps;
    const double change = (next_loads.slosh_torque - end_estimate.slosh_torque).norm() +
                          (next_loads.slosh_force - end_estimate.slosh_force).norm();
    if (pass >= config_.sub_iterations || change <= config_.sub_iteration_tolerance) {
      break;
    }
    end_estimate = next_loads;
  }
  plant_->accept();
  wheels_.step(command_, state_.wheel_momentum, dt);
  state_ = next;
  // w' and a_O at t + dt from the final loads, so that the recorded motion satisfies the
  // equations of motion with the recorded loads (the plant saw the last estimate).
  motion_ = motion_from(next, wheel.torque[2], next_loads);
  previous_loads_ = loads_;
  loads_ = next_loads;
  time_ = next_time;
  ++step_count_;
  update_pads();
  require_finite_state(*this);
  update_summary();
}

RunRecords CoupledSimulation::take_records() {
  RunRecords records;
  records.history = std::exchange(history_, {});
  records.pad_history = std::exchange(pad_history_, {});
  for (Gyro& g : gyros_) {
    records.gyros.push_back(g.take_samples());
  }
  for (Accelerometer& a : accelerometers_) {
    records.accelerometers.push_back(a.take_samples());
  }
  for (PadSensor& p : pad_sensors_) {
    records.pad_sensors.push_back(p.take_samples());
  }
  return records;
}

void CoupledSimulation::run(const std::function<void(const CoupledSimulation&)>& progress) {
  // A restarted run adds to the wall time of the runs before it (kept in the checkpoint).
  const double wall_time_before = summary_.wall_time;
  const auto begin = std::chrono::steady_clock::now();
  while (!finished()) {
    step();
    summary_.wall_time =
        wall_time_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (progress) {
      progress(*this);
    }
  }
  sample_sensors();
  record(config_.prescribed_rate ? Eigen::Vector3d::Zero()
                                 : wheels_.delivered(state_.wheel_momentum));
  summary_.wall_time =
      wall_time_before +
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

namespace {

constexpr const char* kCheckpointHeader = "sloshkit-coupling-checkpoint-5";

void put_loads(std::ostream& out, const SloshLoads& l) {
  checkpoint::put<3>(out, l.force);
  checkpoint::put<3>(out, l.moment_about_origin);
  checkpoint::put<3>(out, l.slosh_force);
  checkpoint::put<3>(out, l.slosh_torque);
}

SloshLoads get_loads(std::istream& in) {
  SloshLoads l;
  l.force = checkpoint::get_vector<3>(in);
  l.moment_about_origin = checkpoint::get_vector<3>(in);
  l.slosh_force = checkpoint::get_vector<3>(in);
  l.slosh_torque = checkpoint::get_vector<3>(in);
  return l;
}

void put_state(std::ostream& out, const RigidBodyState& s) {
  checkpoint::put(out, s.attitude);
  checkpoint::put<3>(out, s.angular_velocity);
  checkpoint::put<3>(out, s.origin_velocity);
  checkpoint::put<3>(out, s.origin_position);
  checkpoint::put<3>(out, s.wheel_momentum);
  checkpoint::put<3>(out, s.transferred_slosh_momentum);
}

void put_values(std::ostream& out, const std::vector<double>& values) {
  checkpoint::put(out, static_cast<long>(values.size()));
  for (const double v : values) {
    checkpoint::put(out, v);
  }
}

std::vector<double> get_values(std::istream& in) {
  std::vector<double> values(static_cast<std::size_t>(std::max(0L, checkpoint::get_long(in))));
  for (double& v : values) {
    v = checkpoint::get_double(in);
  }
  return values;
}

RigidBodyState get_state(std::istream& in) {
  RigidBodyState s;
  s.attitude = checkpoint::get_quaternion(in);
  s.angular_velocity = checkpoint::get_vector<3>(in);
  s.origin_velocity = checkpoint::get_vector<3>(in);
  s.origin_position = checkpoint::get_vector<3>(in);
  s.wheel_momentum = checkpoint::get_vector<3>(in);
  s.transferred_slosh_momentum = checkpoint::get_vector<3>(in);
  return s;
}

} // namespace

void CoupledSimulation::write_checkpoint(std::ostream& out) const {
  checkpoint::put(out, std::string(kCheckpointHeader));
  checkpoint::put(out, time_);
  checkpoint::put(out, step_count_);
  put_state(out, state_);
  checkpoint::put(out, motion_);
  put_loads(out, loads_);
  put_loads(out, previous_loads_);
  checkpoint::put<3>(out, command_);
  checkpoint::put<3>(out, measured_rate_);
  checkpoint::put<3>(out, initial_momentum_);
  checkpoint::put(out, momentum_scale_);
  checkpoint::put(out, peak_momentum_drift_);
  checkpoint::put(out, std::string("summary"));
  checkpoint::put<3>(out, summary_.peak_slosh_force);
  checkpoint::put<3>(out, summary_.peak_slosh_torque);
  checkpoint::put<3>(out, summary_.peak_wheel_torque);
  checkpoint::put(out, summary_.peak_angular_momentum_drift);
  checkpoint::put(out, summary_.plant_steps);
  checkpoint::put(out, summary_.wall_time);
  checkpoint::put(out, static_cast<long>(controller_clock_.has_value()));
  if (controller_clock_) {
    controller_clock_->write_state(out);
  }
  wheels_.write_state(out);
  plant_->write_state(out);
  checkpoint::put(out, static_cast<long>(controller_ != nullptr));
  if (controller_) {
    controller_->write_state(out);
  }
  checkpoint::put(out, static_cast<long>(gyros_.size()));
  for (const Gyro& g : gyros_) {
    g.write_state(out);
  }
  checkpoint::put(out, static_cast<long>(accelerometers_.size()));
  for (const Accelerometer& a : accelerometers_) {
    a.write_state(out);
  }
  checkpoint::put(out, std::string("pads"));
  checkpoint::put(out, static_cast<long>(pad_sensors_.size()));
  for (const PadSensor& p : pad_sensors_) {
    p.write_state(out);
  }
  put_values(out, pad_tare_);
  put_values(out, pad_pressures_);
  checkpoint::put(out, summary_.peak_pad_pressure);
  checkpoint::put(out, static_cast<long>(summary_.peak_pad));
  checkpoint::put(out, summary_.peak_pad_time);
  checkpoint::put(out, std::string("history"));
  checkpoint::put(out, static_cast<long>(history_.size()));
  for (const HistoryRow& r : history_) {
    checkpoint::put(out, std::string("row"));
    checkpoint::put(out, r.time);
    checkpoint::put(out, r.attitude);
    checkpoint::put<3>(out, r.angular_velocity);
    checkpoint::put<3>(out, r.angular_acceleration);
    checkpoint::put<3>(out, r.commanded_torque);
    checkpoint::put<3>(out, r.wheel_torque);
    checkpoint::put<3>(out, r.wheel_momentum);
    put_loads(out, r.loads);
    checkpoint::put<3>(out, r.liquid_centre_of_mass);
    checkpoint::put(out, r.volume_error);
    checkpoint::put(out, r.kinetic_energy_rigid);
    checkpoint::put(out, r.kinetic_energy_slosh);
    checkpoint::put<3>(out, r.angular_momentum);
    checkpoint::put(out, static_cast<long>(r.independent_loads.has_value()));
    if (r.independent_loads) {
      put_loads(out, *r.independent_loads);
    }
  }
  for (const PadSample& p : pad_history_) {
    put_values(out, p.values);
  }
  checkpoint::put(out, std::string("end"));
  out << '\n';
}

void CoupledSimulation::read_checkpoint(std::istream& in) {
  checkpoint::expect(in, kCheckpointHeader);
  time_ = checkpoint::get_double(in);
  step_count_ = checkpoint::get_long(in);
  state_ = get_state(in);
  motion_ = checkpoint::get_motion(in);
  loads_ = get_loads(in);
  previous_loads_ = get_loads(in);
  command_ = checkpoint::get_vector<3>(in);
  measured_rate_ = checkpoint::get_vector<3>(in);
  initial_momentum_ = checkpoint::get_vector<3>(in);
  momentum_scale_ = checkpoint::get_double(in);
  peak_momentum_drift_ = checkpoint::get_double(in);
  checkpoint::expect(in, "summary");
  summary_.peak_slosh_force = checkpoint::get_vector<3>(in);
  summary_.peak_slosh_torque = checkpoint::get_vector<3>(in);
  summary_.peak_wheel_torque = checkpoint::get_vector<3>(in);
  summary_.peak_angular_momentum_drift = checkpoint::get_double(in);
  summary_.plant_steps = checkpoint::get_long(in);
  summary_.wall_time = checkpoint::get_double(in);
  summary_.steps = step_count_;
  summary_.final_time = time_;
  if ((checkpoint::get_long(in) != 0) != controller_clock_.has_value()) {
    throw std::runtime_error("checkpoint: controller period differs from the configuration");
  }
  if (controller_clock_) {
    controller_clock_->read_state(in);
  }
  wheels_.read_state(in);
  plant_->read_state(in);
  if ((checkpoint::get_long(in) != 0) != (controller_ != nullptr)) {
    throw std::runtime_error("checkpoint: controller presence differs from the configuration");
  }
  if (controller_) {
    controller_->read_state(in);
  }
  if (checkpoint::get_long(in) != static_cast<long>(gyros_.size())) {
    throw std::runtime_error("checkpoint: number of gyros differs from the configuration");
  }
  for (Gyro& g : gyros_) {
    g.read_state(in);
  }
  if (checkpoint::get_long(in) != static_cast<long>(accelerometers_.size())) {
    throw std::runtime_error("checkpoint: number of accelerometers differs");
  }
  for (Accelerometer& a : accelerometers_) {
    a.read_state(in);
  }
  checkpoint::expect(in, "pads");
  if (checkpoint::get_long(in) != static_cast<long>(pad_sensors_.size())) {
    throw std::runtime_error("checkpoint: number of pad sensors differs");
  }
  for (PadSensor& p : pad_sensors_) {
    p.read_state(in);
  }
  pad_tare_ = get_values(in);
  pad_pressures_ = get_values(in);
  summary_.peak_pad_pressure = checkpoint::get_double(in);
  summary_.peak_pad = static_cast<int>(checkpoint::get_long(in));
  summary_.peak_pad_time = checkpoint::get_double(in);
  checkpoint::expect(in, "history");
  const long rows = checkpoint::get_long(in);
  history_.assign(static_cast<std::size_t>(std::max(0L, rows)), HistoryRow{});
  for (HistoryRow& r : history_) {
    checkpoint::expect(in, "row");
    r.time = checkpoint::get_double(in);
    r.attitude = checkpoint::get_quaternion(in);
    r.angular_velocity = checkpoint::get_vector<3>(in);
    r.angular_acceleration = checkpoint::get_vector<3>(in);
    r.commanded_torque = checkpoint::get_vector<3>(in);
    r.wheel_torque = checkpoint::get_vector<3>(in);
    r.wheel_momentum = checkpoint::get_vector<3>(in);
    r.loads = get_loads(in);
    r.liquid_centre_of_mass = checkpoint::get_vector<3>(in);
    r.volume_error = checkpoint::get_double(in);
    r.kinetic_energy_rigid = checkpoint::get_double(in);
    r.kinetic_energy_slosh = checkpoint::get_double(in);
    r.angular_momentum = checkpoint::get_vector<3>(in);
    if (checkpoint::get_long(in) != 0) {
      r.independent_loads = get_loads(in);
    }
  }
  pad_history_.assign(history_.size(), PadSample{});
  for (std::size_t n = 0; n < history_.size(); ++n) {
    pad_history_[n].time = history_[n].time;
    pad_history_[n].values = get_values(in);
  }
  checkpoint::expect(in, "end");
}

void write_history_csv_header(std::ostream& out) {
  const auto vec = [&](const char* name, const char* unit) {
    for (const char axis : {'x', 'y', 'z'}) {
      out << ',' << name << '_' << axis << " [" << unit << ']';
    }
  };
  out << "time [s],q_w [-],q_x [-],q_y [-],q_z [-]";
  vec("omega", "rad/s");
  vec("omega_dot", "rad/s^2");
  vec("gamma_cmd", "N m");
  vec("gamma_rw", "N m");
  vec("h_w", "N m s");
  vec("force", "N");
  vec("moment", "N m");
  vec("force_s", "N");
  vec("gamma_s", "N m");
  vec("liquid_com", "m");
  out << ",volume_error [-],kinetic_energy_rigid [J],kinetic_energy_slosh [J]";
  vec("angular_momentum", "N m s");
  out << '\n';
}

void write_history_csv_rows(std::ostream& out, const std::vector<HistoryRow>& rows) {
  out << std::setprecision(17);
  const auto put = [&](const Eigen::Vector3d& v) {
    out << ',' << v.x() << ',' << v.y() << ',' << v.z();
  };
  for (const HistoryRow& r : rows) {
    out << r.time << ',' << r.attitude.w() << ',' << r.attitude.x() << ',' << r.attitude.y() << ','
        << r.attitude.z();
    put(r.angular_velocity);
    put(r.angular_acceleration);
    put(r.commanded_torque);
    put(r.wheel_torque);
    put(r.wheel_momentum);
    put(r.loads.force);
    put(r.loads.moment_about_origin);
    put(r.loads.slosh_force);
    put(r.loads.slosh_torque);
    put(r.liquid_centre_of_mass);
    out << ',' << r.volume_error << ',' << r.kinetic_energy_rigid << ',' << r.kinetic_energy_slosh;
    put(r.angular_momentum);
    out << '\n';
  }
}

void write_independent_loads_csv_header(std::ostream& out) {
  out << "time [s]";
  for (const auto& [name, unit] : {std::pair{"force", "N"}, std::pair{"moment", "N m"},
                                   std::pair{"force_s", "N"}, std::pair{"gamma_s", "N m"}}) {
    for (const char axis : {'x', 'y', 'z'}) {
      out << ',' << name << '_' << axis << " [" << unit << ']';
    }
  }
  out << '\n';
}

void write_independent_loads_csv_rows(std::ostream& out, const std::vector<HistoryRow>& rows) {
  out << std::setprecision(17);
  for (const HistoryRow& r : rows) {
    if (!r.independent_loads) {
      continue;
    }
    out << r.time;
    for (const Eigen::Vector3d& v :
         {r.independent_loads->force, r.independent_loads->moment_about_origin,
          r.independent_loads->slosh_force, r.independent_loads->slosh_torque}) {
      out << ',' << v.x() << ',' << v.y() << ',' << v.z();
    }
    out << '\n';
  }
}

void write_history_csv(std::ostream& out, const std::vector<HistoryRow>& rows) {
  write_history_csv_header(out);
  write_history_csv_rows(out, rows);
}

} // namespace sloshkit::coupling
