// Slosh-induced sensor signals from a history (see slosh_signals.hpp for the equations). The slosh
// torque Gamma_s is what the liquid adds to the rigid satellite with its frozen liquid
// (I_sat Omega' + ... = Gamma_rw + Gamma_s + Gamma_d, docs/equations.md), so Omega_s' = I_sat^-1
// Gamma_s is the part of the measured angular acceleration the gyro must resolve, and its time
// integral the part of the measured rate.
#include "sloshkit/sizing/slosh_signals.hpp"

#include "sloshkit/table/units.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::sizing {

Eigen::Vector3d peak_per_axis(const std::vector<Eigen::Vector3d>& series) {
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& sample : series) {
    peak = peak.cwiseMax(sample.cwiseAbs());
  }
  return peak;
}

SloshSignals slosh_signals(const table::NumericTable& given, const SensorSuite& suite) {
  table::NumericTable history = given; // converted to SI column by column
  std::vector<table::ColumnReading> readings{
      table::convert_column(history, "time", table::Quantity::time)};
  table::require_increasing(history, "time");
  const std::vector<double>& time = history.column("time");
  std::array<const std::vector<double>*, 3> torque{};
  std::array<const std::vector<double>*, 3> force{};
  bool has_force = true;
  for (int axis = 0; axis < 3; ++axis) {
    const std::string suffix(1, "xyz"[axis]);
    readings.push_back(
        table::convert_column(history, "gamma_s_" + suffix, table::Quantity::torque));
    torque[static_cast<std::size_t>(axis)] = &history.column("gamma_s_" + suffix);
    std::string force_name = "force_s_" + suffix;
    if (history.find(force_name) < 0) {
      force_name = "f_s_" + suffix;
    }
    has_force = has_force && history.find(force_name) >= 0;
    if (history.find(force_name) >= 0) {
      readings.push_back(table::convert_column(history, force_name, table::Quantity::force));
      force[static_cast<std::size_t>(axis)] = &history.column(force_name);
    }
  }
  const Eigen::Matrix3d& inertia = suite.spacecraft.inertia;
  const Eigen::LLT<Eigen::Matrix3d> inertia_factor(inertia);
  if (inertia_factor.info() != Eigen::Success || !inertia.isApprox(inertia.transpose(), 1e-12)) {
    throw std::invalid_argument("spacecraft inertia must be symmetric positive definite");
  }
  if (!(suite.spacecraft.mass > 0.0)) {
    throw std::invalid_argument("spacecraft mass must be > 0 kg");
  }

  SloshSignals signals;
  signals.columns = table::describe(readings);
  signals.time = time;
  const std::size_t rows = time.size();
  signals.rate_disturbance.resize(rows);
  signals.angular_acceleration.resize(rows);
  signals.accelerometer_signal.resize(rows);
  signals.tangential_acceleration.resize(rows);
  const Eigen::Vector3d& mounting_point = suite.accelerometer.mounting_point;
  for (std::size_t row = 0; row < rows; ++row) {
    Eigen::Vector3d gamma_s;
    Eigen::Vector3d f_s = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      gamma_s(axis) = (*torque[static_cast<std::size_t>(axis)])[row];
      if (has_force) {
        f_s(axis) = (*force[static_cast<std::size_t>(axis)])[row];
      }
    }
    signals.peak_torque = signals.peak_torque.cwiseMax(gamma_s.cwiseAbs());
    signals.peak_force = signals.peak_force.cwiseMax(f_s.cwiseAbs());
    const Eigen::Vector3d omega_s_dot = inertia_factor.solve(gamma_s);
    signals.angular_acceleration[row] = omega_s_dot;
    signals.tangential_acceleration[row] = omega_s_dot.cross(mounting_point);
    signals.accelerometer_signal[row] =
        f_s / suite.spacecraft.mass + signals.tangential_acceleration[row];
    signals.rate_disturbance[row] =
        row == 0 ? Eigen::Vector3d::Zero()
                 : Eigen::Vector3d(signals.rate_disturbance[row - 1] +
                                   0.5 * (time[row] - time[row - 1]) *
                                       (signals.angular_acceleration[row - 1] + omega_s_dot));
  }
  return signals;
}

double peak_pad_pressure(const table::NumericTable& pads) {
  double peak = 0.0;
  for (std::size_t c = 1; c < pads.columns.size(); ++c) {
    for (const double p : pads.columns[c]) {
      peak = std::max(peak, std::abs(p));
    }
  }
  return peak;
}

} // namespace sloshkit::sizing
