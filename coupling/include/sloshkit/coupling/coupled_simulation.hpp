#pragma once
// The coupled step (docs/coupling.md), from t to t + dt:
//   1. sensors sample the state at t (each at its own rate);
//   2. the controller (at its own period) turns the measured attitude and rate into Gamma_cmd;
//   3. the wheels propagate H(s) with Gamma_cmd held and give the delivered torque over the step;
//   4. the rigid body (frozen-liquid inertia in I_sat, implicit) takes an RK4 step with the slosh
//      load explicit, linear between the loads at t and an estimate at t + dt: on the first pass
//      the loads of t and t - dt extrapolated (`SloshLoadPredictor::linear`) or those of t held,
//      on a sub-iteration the latest plant result;
//   5. the frame motion at t + dt (w, w', a_O) follows from the new state;
//   6. the plant advances over [t, t + dt] with that motion and returns the loads at t + dt.
// Pad pressures (plants that resolve wall pressure): after each accepted step the plant's pad
// means less each pad's tare, the reading after the first step (the state at the start time has
// no pressure yet: the flow solver computes it in its first step); zero before that.
// Steps 4-6 repeat `sub_iterations` more times (or until Gamma_s and F_s change by less than the
// tolerance); then the plant and the wheels accept the step. With no sub-iteration the
// partitioned scheme is second order with the linear predictor (one plant pass per step) and first
// order with the held one; one sub-iteration makes it trapezoidal (Felippa, Park & Farhat 2001:
// last-solution and linear predictors of staggered schemes).
// Prescribed-motion mode replaces 2-5 by a given w(t); the loads do not act on the spacecraft.

#include "sloshkit/coupling/controller.hpp"
#include "sloshkit/coupling/prescribed_motion.hpp"
#include "sloshkit/coupling/reaction_wheels.hpp"
#include "sloshkit/coupling/rigid_body.hpp"
#include "sloshkit/coupling/sensors.hpp"
#include "sloshkit/coupling/slosh_plant.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

namespace sloshkit::coupling {

/// The first pass's estimate of the slosh load at t + dt (step 4 above).
enum class SloshLoadPredictor {
  held,  ///< the load at t (first order in dt without a sub-iteration)
  linear ///< 2 L(t) - L(t - dt), the load at t on the first step (second order)
};

struct SimulationConfig {
  DryBody dry_body;
  ReactionWheelParams wheels;
  double start_time = 0.0;        ///< s
  double end_time = 0.0;          ///< s
  double time_step = 0.01;        ///< coupling step dt, s
  double controller_period = 0.0; ///< s; <= 0: every step
  int sub_iterations = 0;         ///< extra rigid-body/plant passes per step
  SloshLoadPredictor predictor = SloshLoadPredictor::linear; ///< first pass's load at t + dt
  double sub_iteration_tolerance = 0.0; ///< stop early when |delta Gamma_s| + |delta F_s| below
  Eigen::Vector3d disturbance_torque = Eigen::Vector3d::Zero(); ///< Gamma_d, B, N m
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();            ///< g, B, m/s^2
  RigidBodyState initial_state;
  /// Index into the gyros whose samples the controller uses; -1: the true rate.
  int control_gyro = -1;
  std::optional<PrescribedRate> prescribed_rate; ///< set: prescribed-motion mode
  int history_interval = 1;                      ///< record every n-th step
};

/// One history sample; units as in write_history_csv().
struct HistoryRow {
  double time = 0.0;
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d commanded_torque = Eigen::Vector3d::Zero();
  Eigen::Vector3d wheel_torque = Eigen::Vector3d::Zero();
  Eigen::Vector3d wheel_momentum = Eigen::Vector3d::Zero();
  SloshLoads loads;
  Eigen::Vector3d liquid_centre_of_mass = Eigen::Vector3d::Zero();
  double volume_error = 0.0;
  double kinetic_energy_rigid = 0.0; ///< (1/2) w^T I_sat w, J
  double kinetic_energy_slosh = 0.0; ///< liquid motion relative to B (plant), J
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero(); ///< total, inertial, N m s
  /// The plant's independent estimate of `loads` (SloshPlant::independent_loads), if it has one.
  std::optional<SloshLoads> independent_loads;
};

struct SimulationSummary {
  Eigen::Vector3d peak_slosh_force = Eigen::Vector3d::Zero();  ///< max_t |F_s,i|, N
  Eigen::Vector3d peak_slosh_torque = Eigen::Vector3d::Zero(); ///< max_t |Gamma_s,i|, N m
  Eigen::Vector3d peak_wheel_torque = Eigen::Vector3d::Zero(); ///< max_t |Gamma_rw,i|, N m
  /// max_t |L(t) - L(0)| / max(|L(0)|, max_t (|I_sat w| + |h_w|)): total angular momentum drift
  double peak_angular_momentum_drift = 0.0;
  double peak_pad_pressure = 0.0; ///< max over pads and time of |p - p_tare|, Pa (0: no pads)
  int peak_pad = -1;              ///< index of the pad that saw it (-1: no pads)
  double peak_pad_time = 0.0;     ///< s
  double wall_time = 0.0;         ///< s spent in run(), the runs before a restart included
  long steps = 0;
  long plant_steps = 0; ///< trial steps including sub-iterations
  double final_time = 0.0;
};

/// The records of a run taken out of the simulation (CoupledSimulation::take_records).
struct RunRecords {
  std::vector<HistoryRow> history;
  std::vector<PadSample> pad_history;                    ///< same instants as `history`
  std::vector<std::vector<SensorSample>> gyros;          ///< per gyro
  std::vector<std::vector<SensorSample>> accelerometers; ///< per accelerometer
  std::vector<std::vector<PadSample>> pad_sensors;       ///< per pad sensor
};

class CoupledSimulation {
 public:
  /// Throws std::invalid_argument for bad timing (dt <= 0, end before start), a missing
  /// controller in coupled mode, or a control_gyro index out of range.
  CoupledSimulation(const SimulationConfig& config, std::unique_ptr<SloshPlant> plant,
                    std::unique_ptr<Controller> controller, std::vector<Gyro> gyros = {},
                    std::vector<Accelerometer> accelerometers = {},
                    std::vector<PadSensor> pad_sensors = {});

  bool finished() const;
  /// One coupled step (the last one is shortened to land on end_time).
  void step();
  /// Steps to end_time; `progress` (optional) is called after every step.
  void run(const std::function<void(const CoupledSimulation&)>& progress = {});

  double time() const { return time_; }
  const SimulationConfig& config() const { return config_; }
  const RigidBodyState& state() const { return state_; }
  const vof::FrameMotion& motion() const { return motion_; }
  const SloshLoads& loads() const { return loads_; }
  const RigidBody& body() const { return body_; }
  const SloshPlant& plant() const { return *plant_; }
  const std::vector<HistoryRow>& history() const { return history_; }
  const std::vector<Gyro>& gyros() const { return gyros_; }
  const std::vector<Accelerometer>& accelerometers() const { return accelerometers_; }
  const std::vector<PadSensor>& pad_sensors() const { return pad_sensors_; }
  /// Tared pad pressures at the history instants (same times as history()), Pa; empty rows
  /// when the plant has no pads.
  const std::vector<PadSample>& pad_history() const { return pad_history_; }
  /// Tared pad pressures now, Pa.
  const std::vector<double>& pad_pressures() const { return pad_pressures_; }
  SimulationSummary summary() const { return summary_; }
  /// The history rows, pad history and sensor samples recorded since the last call, moved out of
  /// the simulation, which then holds none: a caller that writes them to files as the run goes
  /// keeps the run's memory independent of its length. The summary's peaks and drift are kept up
  /// to date step by step and do not need them.
  RunRecords take_records();

  /// Checkpoint of the whole coupled state (rigid body, wheels, plant, controller, sensors,
  /// records not yet taken, summary). read_checkpoint restores it into a simulation constructed
  /// with the same configuration, plant, controller and sensors; the continued run then reproduces
  /// the uninterrupted one bit for bit. Throws std::runtime_error on a mismatched checkpoint.
  void write_checkpoint(std::ostream& out) const;
  void read_checkpoint(std::istream& in);

  /// Total angular momentum of structure, wheels and liquid about the inertial origin, in the
  /// inertial frame (docs/rigid_body.md, "Momentum bookkeeping").
  Eigen::Vector3d total_angular_momentum() const;

 private:
  vof::FrameMotion motion_from(const RigidBodyState& s, const Eigen::Vector3d& wheel_torque,
                               const SloshLoads& loads) const;
  void sample_sensors();
  void record(const Eigen::Vector3d& wheel_torque);
  void update_summary();
  void update_pads();

  SimulationConfig config_;
  std::unique_ptr<SloshPlant> plant_;
  std::unique_ptr<Controller> controller_;
  std::vector<Gyro> gyros_;
  std::vector<Accelerometer> accelerometers_;
  std::vector<PadSensor> pad_sensors_;
  FrozenLiquid frozen_;
  RigidBody body_;
  ReactionWheels wheels_;
  std::optional<SampleClock> controller_clock_;
  RigidBodyState state_;
  vof::FrameMotion motion_{};
  SloshLoads loads_;
  SloshLoads previous_loads_; // the loads at t - dt (the linear predictor's second point)
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  /// The control gyro's latest sample, the rate the controller sees (kept here, not looked up
  /// in the gyro's samples, which take_records empties).
  Eigen::Vector3d measured_rate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_momentum_ = Eigen::Vector3d::Zero();
  double momentum_scale_ = 0.0;
  double peak_momentum_drift_ = 0.0;
  double time_ = 0.0;
  long step_count_ = 0;
  std::vector<HistoryRow> history_;
  std::vector<double> pad_tare_;      ///< Pa; empty until the first accepted step
  std::vector<double> pad_pressures_; ///< tared, Pa
  std::vector<PadSample> pad_history_;
  SimulationSummary summary_;
};

/// History CSV (docs/coupling.md, "Outputs"): header of `name [unit]` columns, one row per sample,
/// full double precision. Columns: time, q_w..q_z, omega_*, omega_dot_*, gamma_cmd_*, gamma_rw_*,
/// h_w_*, force_*, moment_*, force_s_*, gamma_s_*, liquid_com_*, volume_error,
/// kinetic_energy_rigid, kinetic_energy_slosh, angular_momentum_*. The header line and the rows
/// can also be written apart (a history streamed to its file as the run goes).
void write_history_csv(std::ostream& out, const std::vector<HistoryRow>& rows);
void write_history_csv_header(std::ostream& out);
void write_history_csv_rows(std::ostream& out, const std::vector<HistoryRow>& rows);

/// The independent loads of the history's rows (HistoryRow::independent_loads; the CFD plant's
/// wall integral): time, force_*, moment_*, force_s_*, gamma_s_*, named as in the history so that
/// the tools that read one read the other. Rows without them are skipped (a history has them in
/// every row or in none: they come from the plant).
void write_independent_loads_csv_header(std::ostream& out);
void write_independent_loads_csv_rows(std::ostream& out, const std::vector<HistoryRow>& rows);

} // namespace sloshkit::coupling
