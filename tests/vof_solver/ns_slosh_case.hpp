// The case of ns_slosh_test: 1-g lateral
// slosh in an upright cylinder (R = 45 mm, h/R = 1, water/air, free slip) started from the first
// antisymmetric mode, eta = A0 J1(xi1 r/R)/J1(xi1) cos(theta). Reference (docs/benchmarks.md 1.1):
// omega1^2 = g xi1/R tanh(xi1 h/R) -> f1 = 3.109 Hz; the lateral wall force of the mode is F0 = m1
// (xi1^2 - 1) g A0 / (2 R) with the modal mass m1 = m_F 2 tanh(xi1 h/R) / (xi1 (xi1^2 - 1) h/R)
// (equivalently rho pi R^2 g A0 tanh(xi1 h/R)/xi1, the liquid's centre-of-mass acceleration;
// potential theory, Abramson SP-106 ch. 6). Measured: the period from the zero crossings of F_x(t),
// the amplitude from a least-squares fit of c + exp(-s t)(a cos wt + b sin wt) at the measured w.

#pragma once
#include "ns_test_grids.hpp"

#include "sloshkit/vof_solver/flow_solver.hpp"

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace sloshkit::vof::test {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double xi1 = 1.841184;
inline constexpr double radius = 0.045;
inline constexpr double depth = 0.045;
inline constexpr double gravity = 9.81;

struct SloshResult {
  double frequency = 0.0;       // Hz
  double force_amplitude = 0.0; // N at t = 0
  double expected_frequency = 0.0;
  double expected_amplitude = 0.0;
};

// Least-squares fit of F(t) = c + exp(-s t) (a cos wt + b sin wt) for fixed w, s; returns |a, b|
// amplitude and the residual.
inline double fit_amplitude(const std::vector<double>& t, const std::vector<double>& f, double w,
                            double s, double* residual) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (std::size_t n = 0; n < t.size(); ++n) {
    const auto r = static_cast<Eigen::Index>(n);
    a(r, 0) = 1.0;
    a(r, 1) = std::exp(-s * t[n]) * std::cos(w * t[n]);
    a(r, 2) = std::exp(-s * t[n]) * std::sin(w * t[n]);
    b(r) = f[n];
  }
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  *residual = (a * x - b).norm();
  return std::hypot(x(1), x(2));
}

inline SloshResult run_slosh(int cells_per_radius, double periods) {
  const mesher::CutCellGrid grid =
      test::make_upright_cylinder_grid(radius, 1.5 * radius, cells_per_radius);
  const SolverOptions options = test_options(WallCondition::free_slip);
  FlowSolver solver(grid, Fluids{}, options);
  const double a0 = 0.02 * radius;
  const double j1 = std::cyl_bessel_j(1.0, xi1);
  FluidState state =
      solver.make_state(test::liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) {
        const double r = std::hypot(x.x(), x.y());
        const double cos_theta = r > 0.0 ? x.x() / r : 0.0;
        return x.z() - (depth + a0 * std::cyl_bessel_j(1.0, xi1 * r / radius) / j1 * cos_theta);
      }));
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -gravity);

  SloshResult result;
  const double x = xi1 * depth / radius;
  const double omega = std::sqrt(gravity * xi1 / radius * std::tanh(x));
  result.expected_frequency = omega / (2.0 * pi);
  const double liquid_mass = Fluids{}.liquid_density * solver.liquid_volume(state);
  const double modal_mass =
      liquid_mass * 2.0 * std::tanh(x) / (xi1 * (xi1 * xi1 - 1.0) * depth / radius);
  result.expected_amplitude = modal_mass * (xi1 * xi1 - 1.0) * gravity * a0 / (2.0 * radius);

  std::vector<double> t;
  std::vector<double> fx;
  const double end = periods / result.expected_frequency;
  while (state.time < end) {
    const StepReport report = solver.step(state, frame, 0.004);
    t.push_back(state.time - 0.5 * report.dt); // the loads act over the step
    fx.push_back(report.wall_loads.force.x());
  }
  // Period from the zero crossings of F_x - mean.
  double mean = 0.0;
  for (double f : fx) {
    mean += f / static_cast<double>(fx.size());
  }
  std::vector<double> crossings;
  for (std::size_t n = 1; n < fx.size(); ++n) {
    const double f0 = fx[n - 1] - mean;
    const double f1 = fx[n] - mean;
    if ((f0 < 0.0) != (f1 < 0.0)) {
      crossings.push_back(t[n - 1] + (t[n] - t[n - 1]) * f0 / (f0 - f1));
    }
  }
  if (crossings.size() >= 3) {
    const double half_periods = static_cast<double>(crossings.size() - 1);
    result.frequency = half_periods / (2.0 * (crossings.back() - crossings.front()));
  }
  // Amplitude at t = 0: best decay rate on a coarse scan.
  const double w = 2.0 * pi * result.frequency;
  double best = std::numeric_limits<double>::infinity();
  for (double s = 0.0; s <= 2.0; s += 0.01) {
    double residual = 0.0;
    const double amplitude = fit_amplitude(t, fx, w, s, &residual);
    if (residual < best) {
      best = residual;
      result.force_amplitude = amplitude;
    }
  }
  return result;
}

inline void report(const SloshResult& r, const char* name, double frequency_tolerance,
                   double amplitude_tolerance) {
  const double frequency_error = std::abs(r.frequency / r.expected_frequency - 1.0);
  const double amplitude_error = std::abs(r.force_amplitude / r.expected_amplitude - 1.0);
  std::printf("%s: f1 measured %.4f Hz (analytic %.4f Hz), error %.4f, tolerance %.3f\n", name,
              r.frequency, r.expected_frequency, frequency_error, frequency_tolerance);
  std::printf("%s: wall-force amplitude measured %.5e N (modal-mass formula %.5e N), error %.4f, "
              "tolerance %.3f\n",
              name, r.force_amplitude, r.expected_amplitude, amplitude_error, amplitude_tolerance);
  EXPECT_LT(frequency_error, frequency_tolerance);
  EXPECT_LT(amplitude_error, amplitude_tolerance);
}

} // namespace sloshkit::vof::test
