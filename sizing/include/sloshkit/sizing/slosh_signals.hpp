#pragma once
// The slosh-induced signals each sensor sees, from a case's history:
//   Omega_s'(t) = I_sat^-1 Gamma_s(t)                      (slosh-induced angular acceleration)
//   Omega_s(t)  = integral_0^t Omega_s' dt                (slosh-induced rate disturbance,
//   trapezoid) a_s(t)      = F_s(t) / m_sat + Omega_s'(t) x r_a      (slosh acceleration at the
//   accelerometer r_a:
//                                                          translation plus tangential part)
// The centripetal term Omega x (Omega x r_a) is second order in the small rates and left out.

#include "sloshkit/sizing/sensor_suite.hpp"
#include "sloshkit/table/numeric_csv.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sloshkit::sizing {

struct SloshSignals {
  std::vector<double> time;                              ///< s
  std::vector<Eigen::Vector3d> rate_disturbance;         ///< Omega_s, rad/s
  std::vector<Eigen::Vector3d> angular_acceleration;     ///< Omega_s', rad/s^2
  std::vector<Eigen::Vector3d> accelerometer_signal;     ///< a_s at the mounting point, m/s^2
  std::vector<Eigen::Vector3d> tangential_acceleration;  ///< Omega_s' x r_a alone, m/s^2
  Eigen::Vector3d peak_force = Eigen::Vector3d::Zero();  ///< max |F_s| per axis, N
  Eigen::Vector3d peak_torque = Eigen::Vector3d::Zero(); ///< max |Gamma_s| per axis, N m
  std::string columns; ///< the history columns used and their unit conversions (units.hpp)
};

/// Builds the signals from a history with columns time, gamma_s_x/y/z (a torque) and (optional)
/// force_s_x/y/z (a force; the coupling's names, f_s_x/y/z also accepted), each converted to SI
/// from any unit table::convert_column accepts. Throws std::invalid_argument if the torque columns
/// are missing, a unit is not one of its quantity, time does not increase, or the spacecraft
/// inertia is not symmetric positive definite.
SloshSignals slosh_signals(const table::NumericTable& history, const SensorSuite& suite);

/// Per axis, max over time of |component|.
Eigen::Vector3d peak_per_axis(const std::vector<Eigen::Vector3d>& series);

/// Peak |p| over all pads and samples of a pads history (every column but time is a pad, Pa).
double peak_pad_pressure(const table::NumericTable& pads);

} // namespace sloshkit::sizing
