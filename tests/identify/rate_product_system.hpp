#pragma once
// A slosh-like test system with the rotating-frame nonlinearity: two modes driven by a 3-axis body
// rate and by products of rates (as in the centrifugal load),
//   y_x'' + c_x y_x' + k_x y_x = -a Omega_x - b Omega_x' + e Omega_y Omega_z
//   y_z'' + c_z y_z' + k_z y_z = -b_z Omega_z' + e_z Omega_x^2,
// integrated by RK4 at a twentieth of the sample step with analytic rates
// Omega_j = A_j (1 - cos(w_j t)) (at rest at t = 0). Shared by the NARX and SINDy tests, which fit
// it from its samples.

#include "sloshkit/identify/narx.hpp"

#include <Eigen/Dense>

#include <array>
#include <cmath>

namespace sloshkit::identify::test {

constexpr double kDt = 0.01; // s, sample step
// Coefficients (SI): the SPICEsat mode (0.30 Hz, zeta 0.05) on x, a 0.45 Hz mode on z.
constexpr double kA = 0.02, kB = 0.05, kC = 0.1885, kK = 3.553, kE = 0.03;
constexpr double kBz = 0.03, kCz = 0.2, kKz = 8.0, kEz = 0.02;

struct Rates {
  std::array<double, 3> amplitude; // rad/s
  std::array<double, 3> frequency; // rad/s
};

// Omega_j = A_j (1 - cos(w_j t)): starts at rest with zero acceleration, as the models assume.
inline void rates_at(const Rates& r, double t, Eigen::Vector3d& omega, Eigen::Vector3d& omega_dot) {
  for (int j = 0; j < 3; ++j) {
    omega(j) = r.amplitude[j] * (1.0 - std::cos(r.frequency[j] * t));
    omega_dot(j) = r.amplitude[j] * r.frequency[j] * std::sin(r.frequency[j] * t);
  }
}

inline Eigen::Vector4d derivative(const Rates& r, double t, const Eigen::Vector4d& s) {
  Eigen::Vector3d w;
  Eigen::Vector3d wd;
  rates_at(r, t, w, wd);
  return {s(1), -kC * s(1) - kK * s(0) - kA * w(0) - kB * wd(0) + kE * w(1) * w(2), s(3),
          -kCz * s(3) - kKz * s(2) - kBz * wd(2) + kEz * w(0) * w(0)};
}

// Outputs (y_x, y_z) and their rates; inputs (Omega_x, Omega_y, Omega_z, Omega_x', Omega_y',
// Omega_z').
struct RateProductRecord {
  Eigen::VectorXd time;
  Eigen::MatrixXd outputs;
  Eigen::MatrixXd output_rates;
  Eigen::MatrixXd inputs;
};

inline RateProductRecord record_rate_product_system(const Rates& r, double duration) {
  const auto samples = static_cast<Eigen::Index>(std::lround(duration / kDt)) + 1;
  RateProductRecord h{Eigen::VectorXd(samples), Eigen::MatrixXd(samples, 2),
                      Eigen::MatrixXd(samples, 2), Eigen::MatrixXd(samples, 6)};
  Eigen::Vector4d s = Eigen::Vector4d::Zero();
  constexpr int kSubsteps = 20;
  const double step = kDt / kSubsteps;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    Eigen::Vector3d w;
    Eigen::Vector3d wd;
    rates_at(r, t, w, wd);
    h.time(k) = t;
    h.outputs.row(k) << s(0), s(2);
    h.output_rates.row(k) << s(1), s(3);
    h.inputs.row(k) << w.transpose(), wd.transpose();
    for (int n = 0; n < kSubsteps; ++n) {
      const double tn = t + n * step;
      const Eigen::Vector4d k1 = derivative(r, tn, s);
      const Eigen::Vector4d k2 = derivative(r, tn + step / 2, s + step / 2 * k1);
      const Eigen::Vector4d k3 = derivative(r, tn + step / 2, s + step / 2 * k2);
      const Eigen::Vector4d k4 = derivative(r, tn + step, s + step * k3);
      s += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return h;
}

inline NarxHistory simulate_rate_product_system(const Rates& r, double duration) {
  const RateProductRecord record = record_rate_product_system(r, duration);
  return {record.outputs, record.inputs};
}

inline const Rates kTrainA{{0.3, 0.2, 0.25}, {0.5, 0.9, 1.3}};
inline const Rates kTrainB{{0.15, 0.35, 0.2}, {1.1, 0.4, 0.7}};
inline const Rates kHeldOut{{0.25, 0.25, 0.3}, {0.8, 0.6, 1.0}};

} // namespace sloshkit::identify::test
