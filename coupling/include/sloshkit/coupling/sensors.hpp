#pragma once
// Motion sensors of the SPICEsat MSS (docs/equations.md, "Sensors and sizing"), each sampled at its
// own rate with timestamps and deterministic seeded noise.
//  * Gyro (Farrenkopf model; Crassidis & Junkins, "Optimal Estimation of Dynamic Systems",
//    2nd ed. 2012, section 7.2.1, discrete form):
//      w_m(k+1) = w(k+1) + (beta(k+1) + beta(k))/2 + sqrt(sigma_v^2/dt + sigma_u^2 dt/12) N_v
//      beta(k+1) = beta(k) + sigma_u sqrt(dt) N_u
//    sigma_v: angle random walk, rad/sqrt(s); sigma_u: bias instability (rate random walk),
//    rad/s^(3/2); then quantised to the LSB. The per-sample noise without bias drift is
//    sigma_v/sqrt(dt): Epson M-G364, 0.09 deg/sqrt(h) at 100 Hz -> 0.015 deg/s.
//  * Accelerometer at mounting point r_m (B): specific force
//      f = a_O + w' x r_m + w x (w x r_m) - g + bias + (noise density) sqrt(rate) N, quantised.
// Noise: std::mt19937_64 (its sequence is fixed by the standard) with Box-Muller, so a seed gives
// the same samples on every platform.

#include "sloshkit/vof_solver/frame_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <istream>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace sloshkit::coupling {

/// Portable standard-normal source.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}
  double next();
  Eigen::Vector3d next_vector() { return {next(), next(), next()}; }
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  double uniform_open();
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

struct SensorSample {
  double time = 0.0;                               ///< s
  Eigen::Vector3d value = Eigen::Vector3d::Zero(); ///< rad/s (gyro) or m/s^2 (accelerometer)
};

struct GyroParams {
  std::string name = "gyro";
  double rate = 100.0;                                    ///< samples per second, Hz
  double angle_random_walk = 0.0;                         ///< sigma_v, rad/sqrt(s)
  double bias_instability = 0.0;                          ///< sigma_u, rad/s^(3/2)
  Eigen::Vector3d initial_bias = Eigen::Vector3d::Zero(); ///< rad/s
  double quantisation = 0.0;                              ///< LSB, rad/s (0: none)
  std::uint64_t seed = 1;
};

struct AccelerometerParams {
  std::string name = "accelerometer";
  double rate = 100.0;                                      ///< Hz
  Eigen::Vector3d mounting_point = Eigen::Vector3d::Zero(); ///< r_m, m from O, B
  double noise_density = 0.0;                               ///< m/s^2/sqrt(Hz)
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();           ///< m/s^2
  double quantisation = 0.0;                                ///< LSB, m/s^2 (0: none)
  std::uint64_t seed = 2;
};

struct PadSensorParams {
  std::string name = "pads";
  double rate = 10.0;                           ///< Hz
  double full_scale = 6894.757293168;           ///< Pa at the top code (1 psi)
  int resolution_bits = 12;                     ///< converter bits, 1..30
  double activation_threshold = 68.94757293168; ///< Pa (0.01 psi)
  double noise = 0.0;                           ///< 1-sigma per sample, Pa
  std::uint64_t seed = 3;
};

/// One sample of every pad, Pa.
struct PadSample {
  double time = 0.0;          ///< s
  std::vector<double> values; ///< per pad
};

/// Sampling schedule shared by the sensors: sample k is due at t_0 + k/rate; the loop takes it at
/// the first step time at or after that instant and records that time as the timestamp.
class SampleClock {
 public:
  SampleClock(double rate, const std::string& who);
  bool due(double time) const;
  void advance(double time);
  double period() const { return period_; }
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  double period_;
  double next_ = 0.0;
  bool started_ = false;
};

class Gyro {
 public:
  explicit Gyro(const GyroParams& params);
  bool due(double time) const { return clock_.due(time); }
  /// Takes a sample of the true rate w (B) at `time` and records it.
  const SensorSample& sample(double time, const Eigen::Vector3d& angular_velocity);
  const std::vector<SensorSample>& samples() const { return samples_; }
  /// The samples taken since the last call, moved out: a run that streams them to a file as it
  /// goes holds none (samples() is then empty after each call).
  std::vector<SensorSample> take_samples() { return std::exchange(samples_, {}); }
  const GyroParams& params() const { return params_; }
  /// Checkpoint: noise generator, bias, schedule and the samples taken so far.
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  GyroParams params_;
  SampleClock clock_;
  NormalSource noise_;
  Eigen::Vector3d bias_;
  std::vector<SensorSample> samples_;
};

class Accelerometer {
 public:
  explicit Accelerometer(const AccelerometerParams& params);
  bool due(double time) const { return clock_.due(time); }
  const SensorSample& sample(double time, const vof::FrameMotion& motion);
  const std::vector<SensorSample>& samples() const { return samples_; }
  /// The samples taken since the last call, moved out: a run that streams them to a file as it
  /// goes holds none (samples() is then empty after each call).
  std::vector<SensorSample> take_samples() { return std::exchange(samples_, {}); }
  const AccelerometerParams& params() const { return params_; }
  /// Checkpoint: noise generator, bias, schedule and the samples taken so far.
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  AccelerometerParams params_;
  SampleClock clock_;
  NormalSource noise_;
  std::vector<SensorSample> samples_;
};

class PadSensor {
 public:
  /// Throws std::invalid_argument for rate <= 0, full_scale <= 0, bits outside 1..30 or a negative
  /// threshold or noise.
  explicit PadSensor(const PadSensorParams& params);
  bool due(double time) const { return clock_.due(time); }
  /// Reads the tared pad pressures (Pa) at `time` and records the sample.
  const PadSample& sample(double time, const std::vector<double>& tared_pressure);
  const std::vector<PadSample>& samples() const { return samples_; }
  /// The samples taken since the last call, moved out: a run that streams them to a file as it
  /// goes holds none (samples() is then empty after each call).
  std::vector<PadSample> take_samples() { return std::exchange(samples_, {}); }
  const PadSensorParams& params() const { return params_; }
  double lsb() const { return lsb_; } ///< Pa per code
  void write_state(std::ostream& out) const;
  void read_state(std::istream& in);

 private:
  PadSensorParams params_;
  SampleClock clock_;
  NormalSource noise_;
  double lsb_ = 0.0;
  std::vector<PadSample> samples_;
};

/// CSV with header `time [s],<name_0> [Pa],<name_1> [Pa],...`, one row per sample: the header
/// line and the rows, which a file streamed as a run goes appends in pieces.
void write_pad_csv(std::ostream& out, const std::vector<PadSample>& samples,
                   const std::vector<std::string>& pad_names);
void write_pad_csv_header(std::ostream& out, const std::vector<std::string>& pad_names);
/// Throws std::invalid_argument when a sample does not hold one value per pad.
void write_pad_csv_rows(std::ostream& out, const std::vector<PadSample>& samples, std::size_t pads);

/// CSV with header `time [s],<quantity>_x [unit],<quantity>_y [unit],<quantity>_z [unit]`; the
/// header line and the rows also apart.
void write_sensor_csv(std::ostream& out, const std::vector<SensorSample>& samples,
                      const std::string& quantity, const std::string& unit);
void write_sensor_csv_header(std::ostream& out, const std::string& quantity,
                             const std::string& unit);
void write_sensor_csv_rows(std::ostream& out, const std::vector<SensorSample>& samples);

} // namespace sloshkit::coupling
