// Gyro (Farrenkopf model, Crassidis & Junkins 2012 section 7.2.1), accelerometer and pressure pad
// sampling (12-bit unipolar converter with an activation threshold, sensors.hpp) with
// portable seeded noise (mt19937_64 + Box-Muller, Box & Muller 1958).
#include "sloshkit/coupling/sensors.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace sloshkit::coupling {

constexpr double kPi = 3.14159265358979323846;

double NormalSource::uniform_open() {
  // 53 random bits mapped into (0, 1): never 0, so the logarithm below is finite.
  const std::uint64_t bits = engine_() >> 11;
  return (static_cast<double>(bits) + 0.5) / 9007199254740992.0;
}

double NormalSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double radius = std::sqrt(-2.0 * std::log(uniform_open()));
  const double angle = 2.0 * kPi * uniform_open();
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

namespace {

Eigen::Vector3d quantise(const Eigen::Vector3d& v, double lsb) {
  if (lsb <= 0.0) {
    return v;
  }
  return (v / lsb).array().round().matrix() * lsb;
}

} // namespace

SampleClock::SampleClock(double rate, const std::string& who) {
  if (!(rate > 0.0) || !std::isfinite(rate)) {
    throw std::invalid_argument(who + ": sample rate must be > 0 Hz, got " + std::to_string(rate));
  }
  period_ = 1.0 / rate;
}

bool SampleClock::due(double time) const {
  // Round-off in the accumulated loop time must not skip a sample: allow a 1e-9 period slack.
  return !started_ || time >= next_ - 1e-9 * period_;
}

void SampleClock::advance(double time) {
  if (!started_) {
    next_ = time;
    started_ = true;
  }
  while (next_ <= time + 1e-9 * period_) {
    next_ += period_;
  }
}

Gyro::Gyro(const GyroParams& params)
    : params_(params), clock_(params.rate, "gyro '" + params.name + "'"), noise_(params.seed),
      bias_(params.initial_bias) {
  if (!(params.angle_random_walk >= 0.0) || !(params.bias_instability >= 0.0) ||
      !(params.quantisation >= 0.0)) {
    throw std::invalid_argument(
        "gyro '" + params.name +
        "': angle_random_walk, bias_instability, quantisation must be >= 0");
  }
}

const SensorSample& Gyro::sample(double time, const Eigen::Vector3d& angular_velocity) {
  const double dt = clock_.period();
  const double sigma_v = params_.angle_random_walk;
  const double sigma_u = params_.bias_instability;
  const Eigen::Vector3d next_bias = bias_ + sigma_u * std::sqrt(dt) * noise_.next_vector();
  const double white = std::sqrt(sigma_v * sigma_v / dt + sigma_u * sigma_u * dt / 12.0);
  const Eigen::Vector3d measured =
      angular_velocity + 0.5 * (next_bias + bias_) + white * noise_.next_vector();
  bias_ = next_bias;
  clock_.advance(time);
  samples_.push_back({time, quantise(measured, params_.quantisation)});
  return samples_.back();
}

Accelerometer::Accelerometer(const AccelerometerParams& params)
    : params_(params), clock_(params.rate, "accelerometer '" + params.name + "'"),
      noise_(params.seed) {
  if (!(params.noise_density >= 0.0) || !(params.quantisation >= 0.0)) {
    throw std::invalid_argument("accelerometer '" + params.name +
                                "': noise_density and quantisation must be >= 0");
  }
}

const SensorSample& Accelerometer::sample(double time, const vof::FrameMotion& motion) {
  const Eigen::Vector3d& r = params_.mounting_point;
  const Eigen::Vector3d& w = motion.angular_velocity;
  const Eigen::Vector3d specific_force = motion.origin_acceleration +
                                         motion.angular_acceleration.cross(r) +
                                         w.cross(w.cross(r)) - motion.gravity;
  const double sigma = params_.noise_density * std::sqrt(params_.rate);
  const Eigen::Vector3d measured = specific_force + params_.bias + sigma * noise_.next_vector();
  clock_.advance(time);
  samples_.push_back({time, quantise(measured, params_.quantisation)});
  return samples_.back();
}

PadSensor::PadSensor(const PadSensorParams& params)
    : params_(params), clock_(params.rate, "pad sensor '" + params.name + "'"),
      noise_(params.seed) {
  if (!(params.full_scale > 0.0) || params.resolution_bits < 1 || params.resolution_bits > 30 ||
      !(params.activation_threshold >= 0.0) || !(params.noise >= 0.0)) {
    throw std::invalid_argument("pad sensor '" + params.name +
                                "': full_scale > 0, resolution_bits in 1..30, "
                                "activation_threshold >= 0 and noise >= 0 are required");
  }
  lsb_ = params.full_scale / (std::ldexp(1.0, params.resolution_bits) - 1.0);
}

const PadSample& PadSensor::sample(double time, const std::vector<double>& tared_pressure) {
  const double top_code = std::ldexp(1.0, params_.resolution_bits) - 1.0;
  PadSample s;
  s.time = time;
  s.values.reserve(tared_pressure.size());
  for (const double p : tared_pressure) {
    const double v = p + (params_.noise > 0.0 ? params_.noise * noise_.next() : 0.0);
    const double code =
        v < params_.activation_threshold ? 0.0 : std::clamp(std::round(v / lsb_), 0.0, top_code);
    s.values.push_back(code * lsb_);
  }
  clock_.advance(time);
  samples_.push_back(std::move(s));
  return samples_.back();
}

void write_pad_csv_header(std::ostream& out, const std::vector<std::string>& pad_names) {
  out << "time [s]";
  for (const std::string& name : pad_names) {
    out << ',' << name << " [Pa]";
  }
  out << '\n';
}

void write_pad_csv_rows(std::ostream& out, const std::vector<PadSample>& samples,
                        std::size_t pads) {
  out << std::setprecision(17);
  for (const PadSample& s : samples) {
    if (s.values.size() != pads) {
      throw std::invalid_argument("write_pad_csv: a sample has " + std::to_string(s.values.size()) +
                                  " values for " + std::to_string(pads) + " pads");
    }
    out << s.time;
    for (const double v : s.values) {
      out << ',' << v;
    }
    out << '\n';
  }
}

void write_pad_csv(std::ostream& out, const std::vector<PadSample>& samples,
                   const std::vector<std::string>& pad_names) {
  write_pad_csv_header(out, pad_names);
  write_pad_csv_rows(out, samples, pad_names.size());
}

void write_sensor_csv_header(std::ostream& out, const std::string& quantity,
                             const std::string& unit) {
  out << "time [s]," << quantity << "_x [" << unit << "]," << quantity << "_y [" << unit << "],"
      << quantity << "_z [" << unit << "]\n";
}

void write_sensor_csv_rows(std::ostream& out, const std::vector<SensorSample>& samples) {
  out << std::setprecision(17);
  for (const SensorSample& s : samples) {
    out << s.time << ',' << s.value.x() << ',' << s.value.y() << ',' << s.value.z() << '\n';
  }
}

void write_sensor_csv(std::ostream& out, const std::vector<SensorSample>& samples,
                      const std::string& quantity, const std::string& unit) {
  write_sensor_csv_header(out, quantity, unit);
  write_sensor_csv_rows(out, samples);
}

void NormalSource::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("normal"));
  out << engine_ << ' ';
  checkpoint::put(out, spare_);
  checkpoint::put(out, static_cast<long>(has_spare_));
}

void NormalSource::read_state(std::istream& in) {
  checkpoint::expect(in, "normal");
  in >> engine_;
  if (!in) {
    throw std::runtime_error("checkpoint: bad noise generator state");
  }
  spare_ = checkpoint::get_double(in);
  has_spare_ = checkpoint::get_long(in) != 0;
}

void SampleClock::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("clock"));
  checkpoint::put(out, next_);
  checkpoint::put(out, static_cast<long>(started_));
}

void SampleClock::read_state(std::istream& in) {
  checkpoint::expect(in, "clock");
  next_ = checkpoint::get_double(in);
  started_ = checkpoint::get_long(in) != 0;
}

namespace {

void put_samples(std::ostream& out, const std::vector<SensorSample>& samples) {
  checkpoint::put(out, std::string("samples"));
  checkpoint::put(out, static_cast<long>(samples.size()));
  for (const SensorSample& s : samples) {
    checkpoint::put(out, s.time);
    checkpoint::put<3>(out, s.value);
  }
}

std::vector<SensorSample> get_samples(std::istream& in) {
  checkpoint::expect(in, "samples");
  const long n = checkpoint::get_long(in);
  std::vector<SensorSample> samples(static_cast<std::size_t>(std::max(0L, n)));
  for (SensorSample& s : samples) {
    s.time = checkpoint::get_double(in);
    s.value = checkpoint::get_vector<3>(in);
  }
  return samples;
}

} // namespace

void Gyro::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("gyro"));
  clock_.write_state(out);
  noise_.write_state(out);
  checkpoint::put<3>(out, bias_);
  put_samples(out, samples_);
}

void Gyro::read_state(std::istream& in) {
  checkpoint::expect(in, "gyro");
  clock_.read_state(in);
  noise_.read_state(in);
  bias_ = checkpoint::get_vector<3>(in);
  samples_ = get_samples(in);
}

void Accelerometer::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("accelerometer"));
  clock_.write_state(out);
  noise_.write_state(out);
  put_samples(out, samples_);
}

namespace {

void put_pad_samples(std::ostream& out, const std::vector<PadSample>& samples) {
  checkpoint::put(out, std::string("pad_samples"));
  checkpoint::put(out, static_cast<long>(samples.size()));
  for (const PadSample& s : samples) {
    checkpoint::put(out, s.time);
    checkpoint::put(out, static_cast<long>(s.values.size()));
    for (const double v : s.values) {
      checkpoint::put(out, v);
    }
  }
}

std::vector<PadSample> get_pad_samples(std::istream& in) {
  checkpoint::expect(in, "pad_samples");
  const long n = checkpoint::get_long(in);
  std::vector<PadSample> samples(static_cast<std::size_t>(std::max(0L, n)));
  for (PadSample& s : samples) {
    s.time = checkpoint::get_double(in);
    s.values.resize(static_cast<std::size_t>(std::max(0L, checkpoint::get_long(in))));
    for (double& v : s.values) {
      v = checkpoint::get_double(in);
    }
  }
  return samples;
}

} // namespace

void PadSensor::write_state(std::ostream& out) const {
  checkpoint::put(out, std::string("pad_sensor"));
  clock_.write_state(out);
  noise_.write_state(out);
  put_pad_samples(out, samples_);
}

void PadSensor::read_state(std::istream& in) {
  checkpoint::expect(in, "pad_sensor");
  clock_.read_state(in);
  noise_.read_state(in);
  samples_ = get_pad_samples(in);
}

void Accelerometer::read_state(std::istream& in) {
  checkpoint::expect(in, "accelerometer");
  clock_.read_state(in);
  noise_.read_state(in);
  samples_ = get_samples(in);
}

} // namespace sloshkit::coupling
