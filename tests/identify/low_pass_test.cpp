// The zero-phase low-pass filter against the analytic response of the bilinear-transform
// Butterworth section: passed twice, a sinusoid of frequency f comes out scaled by
// 1 / (1 + (tan(pi f dt) / tan(pi f_c dt))^4) with no phase shift.

#include "sloshkit/identify/low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double dt = 0.01;    // s: the history interval of the shipped cases
constexpr double cutoff = 2.0; // Hz: the band of the grid study

Eigen::VectorXd sampled(Eigen::Index n, double (*f)(double)) {
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = f(static_cast<double>(i) * dt);
  }
  return x;
}

double analytic_gain(double frequency) {
  const double ratio = std::tan(pi * frequency * dt) / std::tan(pi * cutoff * dt);
  return 1.0 / (1.0 + std::pow(ratio, 4));
}

// Amplitude and phase of the output against the input sinusoid, by projection on sin and cos over
// the middle of the record (whole periods, away from the padded ends).
void expect_gain_and_zero_phase(double frequency) {
  const Eigen::Index n = 6000; // 60 s
  Eigen::VectorXd x(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i) = std::sin(2.0 * pi * frequency * static_cast<double>(i) * dt);
  }
  const Eigen::VectorXd y = zero_phase_low_pass(x, dt, cutoff);
  double in_phase = 0.0, quadrature = 0.0;
  const Eigen::Index first = 1000, count = 4000; // 40 s: whole periods of 0.3 Hz and 8 Hz
  for (Eigen::Index i = first; i < first + count; ++i) {
    const double arg = 2.0 * pi * frequency * static_cast<double>(i) * dt;
    in_phase += 2.0 * y(i) * std::sin(arg) / static_cast<double>(count);
    quadrature += 2.0 * y(i) * std::cos(arg) / static_cast<double>(count);
  }
  const double expected = analytic_gain(frequency);
  std::printf("%.2f Hz: gain %.6e, analytic %.6e; out-of-phase part %.2e\n", frequency, in_phase,
              expected, quadrature);
  // 1e-4 of the gain: the projection over whole periods is exact for a pure sinusoid, so what is
  // left is the round-off of 6000 recursions and the start-up transient, decayed by exp(-13).
  EXPECT_NEAR(in_phase, expected, 1e-4 * expected);
  // Zero phase: no cosine part (a one-sample delay at 0.3 Hz would give 1.9e-2, at 8 Hz 0.5 of
  // the gain).
  EXPECT_LT(std::abs(quadrature), 1e-4 * expected);
}

TEST(ZeroPhaseLowPass, PassesTheSloshBand) {
  expect_gain_and_zero_phase(0.3);
}

TEST(ZeroPhaseLowPass, AttenuatesTheGridScaleBandAsTheButterworthPair) {
  expect_gain_and_zero_phase(8.0);
}

TEST(ZeroPhaseLowPass, KeepsARampAndItsEnds) {
  // Odd reflection continues a ramp exactly, and a zero-phase filter with gain 1 at 0 Hz passes
  // it unchanged: any end effect shows at the first and last samples.
  const Eigen::VectorXd x = sampled(500, [](double t) { return 0.2 + 3.0 * t; });
  const Eigen::VectorXd y = zero_phase_low_pass(x, dt, cutoff);
  const double error = (y - x).cwiseAbs().maxCoeff();
  std::printf("ramp 0.2 + 3 t over 5 s: max |y - x| %.2e (range 15)\n", error);
  EXPECT_LT(error, 1e-6 * 15.0); // the start-up transient after three cut-off periods: 1.6e-6
}

TEST(ZeroPhaseLowPass, RefusesWhatItCannotFilter) {
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(100);
  EXPECT_THROW(zero_phase_low_pass(x.head(3), dt, cutoff), std::invalid_argument);
  EXPECT_THROW(zero_phase_low_pass(x, 0.0, cutoff), std::invalid_argument);
  EXPECT_THROW(zero_phase_low_pass(x, dt, 50.0), std::invalid_argument); // the Nyquist frequency
  EXPECT_THROW(zero_phase_low_pass(x, dt, -1.0), std::invalid_argument);
  Eigen::VectorXd bad = x;
  bad(7) = std::nan("");
  EXPECT_THROW(zero_phase_low_pass(bad, dt, cutoff), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::identify
