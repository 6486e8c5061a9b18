// The CFD slosh plant (cfd_plant.hpp): sub-cycled FlowSolver steps under linearly interpolated
// frame motion, time-averaged loads turned into slosh loads with loads_from_total
// (docs/equations.md, "Frames and equations"), and the fluid's mass properties m, r_c, J and
// momenta P, L_O as the solver holds the fluid (sloshkit/vof_solver/fluid_mass.hpp: the solver's
// cell masses m_c = (rho_g + (rho_l - rho_g) c) a_v h^3 at the cell centres, the face masses
// M_f = (m_L + m_R) / 2 carrying w x r + u).
// The loads returned by default are those of the fluid's momentum balance over each sub-step
// [t_a, t_b] (docs/coupling.md, "Loads of the CFD plant"): with P, L_O as above (inertial momentum
// relative to O, in B) and Newton-Euler about the accelerating point O,
//   F   = m g - m a_O - (P_b - P_a)/dt - (w_a x P_a + w_b x P_b)/2,
//   M_O = m r_c x (g - a_O) - (L_b - L_a)/dt - (w_a x L_a + w_b x L_b)/2,
// with r_c at t_b (the solver applies the body forces with the step-end masses),
// so that what the tank receives is exactly what the discrete fluid loses, and the total angular
// momentum of structure, wheels and fluid is conserved up to the time integration. The wall
// integral of pressure and stress (vof::WallLoads) is the independent estimate (last_wall_loads).
#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"
#include "sloshkit/vof_solver/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace sloshkit::coupling {

namespace {

std::string to_hex(const std::string& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * bytes.size());
  for (char ch : bytes) {
    const auto b = static_cast<unsigned char>(ch);
    hex.push_back(digits[b >> 4U]);
    hex.push_back(digits[b & 15U]);
  }
  return hex;
}

int hex_value(char ch) {
  if (ch >= '0' && ch <= '9') {
    return ch - '0';
  }
  if (ch >= 'a' && ch <= 'f') {
    return ch - 'a' + 10;
  }
  throw std::runtime_error("CFD plant checkpoint: invalid hex digit in the fluid state");
}

std::string from_hex(const std::string& hex) {
  if (hex.size() % 2 != 0) {
    throw std::runtime_error("CFD plant checkpoint: odd length of the hex-encoded fluid state");
  }
  std::string bytes(hex.size() / 2, '\0');
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    bytes[n] = static_cast<char>(16 * hex_value(hex[2 * n]) + hex_value(hex[2 * n + 1]));
  }
  return bytes;
}

// Equal bits, not ==: the momenta of w = -0 and +0 may differ in the sign of a zero.
bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

FrozenLiquid frozen_of(const vof::FluidMassProperties& p) {
  FrozenLiquid frozen;
  frozen.mass = p.mass;
  frozen.centre = p.centre;
  frozen.inertia = p.inertia;
  return frozen;
}

} // namespace

FrozenLiquid frozen_fluid(const mesher::CutCellGrid& grid, const std::vector<double>& cell_mass) {
  return frozen_of(vof::fluid_mass_properties(grid, cell_mass));
}

void FlowStepStatistics::add_accepted(const FlowStepStatistics& other) {
  steps += other.steps;
  time += other.time;
  min_dt = std::min(min_dt, other.min_dt);
  for (std::size_t limit = 0; limit < bound_by.size(); ++limit) {
    bound_by[limit] += other.bound_by[limit];
  }
}

CfdPlant::CfdPlant(vof::FlowSolver solver, std::vector<double> initial_volume_fraction,
                   CfdLoadEstimate estimate)
    : solver_(std::move(solver)), estimate_(estimate) {
  if (initial_volume_fraction.size() != solver_.grid().cell_count()) {
    throw std::invalid_argument("CFD plant: the initial volume fraction has " +
                                std::to_string(initial_volume_fraction.size()) +
                                " values, the grid has " +
                                std::to_string(solver_.grid().cell_count()) + " cells");
  }
  accepted_ = solver_.make_state(std::move(initial_volume_fraction));
  trial_ = accepted_;
  frozen_ = frozen_fluid(solver_.grid(), solver_.cell_masses(accepted_));
  initial_volume_ = solver_.liquid_volume(accepted_);
  if (!(initial_volume_ > 0.0)) {
    throw std::invalid_argument("CFD plant: the initial state holds no liquid");
  }
  update_accepted_diagnostics(std::nullopt);
}

CfdPlant::FluidMassAndMomenta
CfdPlant::mass_and_momenta(const vof::FluidState& state,
                           const Eigen::Vector3d& angular_velocity) const {
  const std::vector<double> mass = solver_.cell_masses(state);
  FluidMassAndMomenta fluid;
  fluid.angular_velocity = angular_velocity;
  fluid.momenta = solver_.momenta(state, mass, angular_velocity);
  fluid.mass_properties = frozen_of(fluid.momenta.mass_properties);
  return fluid;
}

CfdPlant::FluidMassAndMomenta
CfdPlant::accepted_mass_and_momenta(const Eigen::Vector3d& angular_velocity) const {
  return same_bits(accepted_fluid_.angular_velocity, angular_velocity)
             ? accepted_fluid_
             : mass_and_momenta(accepted_, angular_velocity);
}

void CfdPlant::update_accepted_diagnostics(const std::optional<FluidMassAndMomenta>& end_of_trial) {
  const Eigen::Vector3d& w = motion_.angular_velocity;
  accepted_fluid_ = end_of_trial && same_bits(end_of_trial->angular_velocity, w)
                        ? *end_of_trial
                        : mass_and_momenta(accepted_, w);
  LiquidDiagnostics& d = accepted_diagnostics_;
  d.centre_of_mass = accepted_fluid_.mass_properties.centre;
  d.volume_error = (solver_.liquid_volume(accepted_) - initial_volume_) / initial_volume_;
  d.has_momentum = true;
  d.kinetic_energy = accepted_fluid_.momenta.kinetic_energy;
  d.linear_momentum = accepted_fluid_.momenta.linear;
  d.angular_momentum = accepted_fluid_.momenta.angular;
}

SloshLoads CfdPlant::start(const vof::FrameMotion& motion) {
  motion_ = motion;
  trial_motion_ = motion;
  trial_end_fluid_.reset();
  update_accepted_diagnostics(std::nullopt);
  // The pressure responds at once to w' and a_O (added mass), so the initial loads are those of a
  // flow step short enough to leave the fluid where it is (1e-9 s moves it by ~1e-9 |u| m); the
  // step is not committed. Wall-integrated: over so short a step the momentum difference of the
  // balance estimate is round-off amplified by 1/dt, and the loop iterates start() to a fixed
  // point. The first step's extrapolation through this sample makes the impulse of that step
  // (the mean of its end values) the step's own mean whatever this sample's error.
  vof::FluidState probe = accepted_;
  const vof::StepReport report = solver_.step(probe, motion, 1e-9);
  previous_ = loads_from_total(frozen_, motion, report.wall_loads.force,
                               report.wall_loads.moment_about_origin);
  previous_lead_ = 0.0;
  previous_wall_ = previous_;
  accepted_wall_end_ = previous_;
  return previous_;
}

SloshLoads CfdPlant::advance(vof::FluidState& state, const vof::FrameMotion& start,
                             const vof::FrameMotion& end, double dt, SloshLoads& wall_mean) {
  SloshLoads mean;
  wall_mean = SloshLoads{};
  double t = 0.0;
  long substeps = 0;
  const bool balance = estimate_ == CfdLoadEstimate::momentum_balance;
  // The fluid at the start of the sub-step (momentum balance only).
  std::optional<FluidMassAndMomenta> fluid;
  if (balance) {
    fluid = accepted_mass_and_momenta(start.angular_velocity);
  }
  // Each flow sub-step is second order on its own (Strang-split sweeps), so the coupling step is
  // taken in as few sub-steps as the solver's stability limits allow: the first tries the whole
  // step; once a limit has cut one, the remainder is split evenly at that sub-step's length, so
  // no sliver of a step is left at the end. The last sub-step ends at dt up to a round-off below
  // 1e-12 dt.
  double stable_dt = std::numeric_limits<double>::infinity();
  trial_statistics_ = FlowStepStatistics{};
  while (dt - t > 1e-12 * dt) {
    const vof::FrameMotion motion = interpolate(start, end, t / dt);
    const double remainder = dt - t;
    const double dt_max =
        stable_dt < remainder ? remainder / std::ceil(remainder / stable_dt - 1e-9) : remainder;
    const vof::StepReport report = solver_.step(state, motion, dt_max);
    if (report.active_limit != vof::TimeStepLimit::caller_maximum) {
      stable_dt = report.dt;
    }
    trial_statistics_.steps += 1;
    trial_statistics_.time += report.dt;
    trial_statistics_.min_dt = std::min(trial_statistics_.min_dt, report.dt);
    trial_statistics_.bound_by[static_cast<std::size_t>(report.active_limit)] += 1;
    statistics_.computed_steps += 1;
    statistics_.solver_seconds += report.seconds.total;
    const double w = report.dt / dt;
    const SloshLoads wall = loads_from_total(frozen_, motion, report.wall_loads.force,
                                             report.wall_loads.moment_about_origin);
    Eigen::Vector3d force = wall.force;
    Eigen::Vector3d moment = wall.moment_about_origin;
    if (balance) {
      // Balance over the sub-step with the motion the solver used (held from its start), the
      // rigid-rotation parts of P and L with w at either end, w x (.) by the trapezoid rule.
      const vof::FrameMotion next = interpolate(start, end, (t + report.dt) / dt);
      const FluidMassAndMomenta after_step = mass_and_momenta(state, next.angular_velocity);
      const FrozenLiquid& after = after_step.mass_properties;
      const vof::FluidMomenta& momenta = fluid->momenta;
      const vof::FluidMomenta& next_momenta = after_step.momenta;
      const Eigen::Vector3d& w_a = motion.angular_velocity;
      const Eigen::Vector3d& w_b = next.angular_velocity;
      const Eigen::Vector3d body = motion.gravity - motion.origin_acceleration;
      force = after.mass * body - (next_momenta.linear - momenta.linear) / report.dt -
              0.5 * (w_a.cross(momenta.linear) + w_b.cross(next_momenta.linear));
      moment = after.mass * after.centre.cross(body) -
               (next_momenta.angular - momenta.angular) / report.dt -
               0.5 * (w_a.cross(momenta.angular) + w_b.cross(next_momenta.angular));
      fluid = after_step;
    }
    const SloshLoads loads = loads_from_total(frozen_, motion, force, moment);
    mean.force += w * loads.force;
    mean.moment_about_origin += w * loads.moment_about_origin;
    mean.slosh_force += w * loads.slosh_force;
    mean.slosh_torque += w * loads.slosh_torque;
    wall_mean.force += w * wall.force;
    wall_mean.moment_about_origin += w * wall.moment_about_origin;
    wall_mean.slosh_force += w * wall.slosh_force;
    wall_mean.slosh_torque += w * wall.slosh_torque;
    t += report.dt;
    ++substeps;
  }
  last_advance_substeps_ = substeps;
  trial_end_fluid_ = fluid;
  return mean;
}

SloshLoads CfdPlant::trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                                double dt) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument("CFD plant: the coupling step must be > 0 s, got " +
                                std::to_string(dt));
  }
  trial_ = accepted_;
  trial_mean_ = advance(trial_, start, end, dt, last_wall_loads_);
  trial_dt_ = dt;
  trial_substeps_ = last_advance_substeps_;
  trial_motion_ = end;
  // The mean over the step belongs to its midpoint; the loop wants the loads at t + dt (it
  // interpolates linearly between the ends of the step). Linear extrapolation of F, M_O through
  // the previous sample (the last step's mean, at its midpoint, or the start loads, at t0), and
  // the frozen-liquid part with the motion at t + dt itself, remove the half-step lag that
  // otherwise shows as a momentum drift of the coupled loop growing with t and proportional to dt.
  const double reach = 0.5 * dt / (0.5 * dt + previous_lead_);
  const auto at_end = [&](const SloshLoads& mean, const SloshLoads& previous) {
    return loads_from_total(frozen_, end, mean.force + reach * (mean.force - previous.force),
                            mean.moment_about_origin +
                                reach * (mean.moment_about_origin - previous.moment_about_origin));
  };
  trial_wall_end_ = at_end(last_wall_loads_, previous_wall_);
  return at_end(trial_mean_, previous_);
}

void CfdPlant::accept() {
  std::swap(accepted_, trial_);
  trial_ = accepted_;
  motion_ = trial_motion_;
  total_substeps_ += trial_substeps_;
  statistics_.add_accepted(trial_statistics_);
  previous_ = trial_mean_;
  previous_lead_ = 0.5 * trial_dt_;
  previous_wall_ = last_wall_loads_;
  accepted_wall_end_ = trial_wall_end_;
  update_accepted_diagnostics(trial_end_fluid_);
  trial_end_fluid_.reset();
}

std::optional<SloshLoads> CfdPlant::independent_loads() const {
  if (estimate_ != CfdLoadEstimate::momentum_balance) {
    return std::nullopt;
  }
  return accepted_wall_end_;
}

std::vector<double> CfdPlant::pad_pressures() const {
  return pads_ ? pads_->mean_pressures(accepted_, solver_.fluids(), motion_)
               : std::vector<double>{};
}

void CfdPlant::write_state(std::ostream& out) const {
  std::ostringstream fluid;
  vof::write_checkpoint(fluid, solver_.grid(), accepted_);
  checkpoint::put(out, std::string("cfd"));
  checkpoint::put(out, motion_);
  checkpoint::put(out, static_cast<long>(total_substeps_));
  checkpoint::put<3>(out, previous_.force);
  checkpoint::put<3>(out, previous_.moment_about_origin);
  checkpoint::put(out, previous_lead_);
  checkpoint::put<3>(out, previous_wall_.force);
  checkpoint::put<3>(out, previous_wall_.moment_about_origin);
  checkpoint::put<3>(out, accepted_wall_end_.force);
  checkpoint::put<3>(out, accepted_wall_end_.moment_about_origin);
  checkpoint::put(out, statistics_.steps);
  checkpoint::put(out, statistics_.computed_steps);
  checkpoint::put(out, statistics_.time);
  checkpoint::put(out, statistics_.steps > 0 ? statistics_.min_dt : 0.0); // no "inf" in the file
  for (const long count : statistics_.bound_by) {
    checkpoint::put(out, count);
  }
  checkpoint::put(out, statistics_.solver_seconds);
  checkpoint::put(out, to_hex(fluid.str()));
}

void CfdPlant::read_state(std::istream& in) {
  checkpoint::expect(in, "cfd");
  motion_ = checkpoint::get_motion(in);
  total_substeps_ = checkpoint::get_long(in);
  previous_.force = checkpoint::get_vector<3>(in);
  previous_.moment_about_origin = checkpoint::get_vector<3>(in);
  previous_lead_ = checkpoint::get_double(in);
  previous_wall_.force = checkpoint::get_vector<3>(in);
  previous_wall_.moment_about_origin = checkpoint::get_vector<3>(in);
  const Eigen::Vector3d wall_end_force = checkpoint::get_vector<3>(in);
  const Eigen::Vector3d wall_end_moment = checkpoint::get_vector<3>(in);
  statistics_.steps = checkpoint::get_long(in);
  statistics_.computed_steps = checkpoint::get_long(in);
  statistics_.time = checkpoint::get_double(in);
  statistics_.min_dt = checkpoint::get_double(in);
  if (statistics_.steps == 0) {
    statistics_.min_dt = std::numeric_limits<double>::infinity();
  }
  for (long& count : statistics_.bound_by) {
    count = checkpoint::get_long(in);
  }
  statistics_.solver_seconds = checkpoint::get_double(in);
  std::string hex;
  if (!(in >> hex)) {
    throw std::runtime_error("CFD plant checkpoint: the fluid state is missing");
  }
  std::istringstream fluid(from_hex(hex));
  accepted_ = vof::read_checkpoint(fluid, solver_.grid());
  trial_ = accepted_;
  trial_motion_ = motion_;
  trial_end_fluid_.reset();
  update_accepted_diagnostics(std::nullopt);
  // The slosh part as trial_step completed it, with the accepted step's end motion.
  accepted_wall_end_ = loads_from_total(frozen_, motion_, wall_end_force, wall_end_moment);
}

} // namespace sloshkit::coupling
