// Hankel DMD with control against linear oscillators integrated here by RK4, independently of the
// model: the eigenvalues against exp(s dt) of the continuous poles, the free run on a held-out
// input against the integrator, the delays a partially observed state needs, and the refusal of an
// unstable fit.
#include "sloshkit/identify/hankel_dmdc.hpp"

#include "sloshkit/identify/scoring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

namespace sloshkit::identify {
namespace {

constexpr double kDt = 0.01;         // s, the sample step
constexpr int kSubsteps = 10;        // RK4 steps per sample
constexpr double kKnotSpacing = 0.5; // s, between the kinks of the input

struct Mode {
  double frequency_hz;
  double damping_ratio;
  double gain; // x'' + 2 zeta w x' + w^2 x = gain u
};

// A rate-like input: piecewise linear between knots every 0.5 s (on samples) with values drawn in
// [-1, 1], zero at t = 0 (from rest). Sampled at kDt.
Eigen::VectorXd rate_like_input(double duration, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const auto samples = static_cast<Eigen::Index>(std::lround(duration / kDt)) + 1;
  const auto per_knot = static_cast<Eigen::Index>(std::lround(kKnotSpacing / kDt));
  Eigen::VectorXd u(samples);
  double left = 0.0;
  double right = value(generator);
  for (Eigen::Index k = 0; k < samples; ++k) {
    if (k > 0 && k % per_knot == 0) {
      left = right;
      right = value(generator);
    }
    const double fraction = static_cast<double>(k % per_knot) / static_cast<double>(per_knot);
    u(k) = left + fraction * (right - left);
  }
  return u;
}

// Output y = sum of the modes' positions, every mode at rest at t = 0, the input linear between
// samples; RK4 with kSubsteps steps per sample.
Eigen::MatrixXd integrate(const std::vector<Mode>& modes, const Eigen::VectorXd& u) {
  const double h = kDt / kSubsteps;
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(u.size(), 1);
  for (const Mode& mode : modes) {
    const double w = 2.0 * M_PI * mode.frequency_hz;
    const double c = 2.0 * mode.damping_ratio * w;
    double x = 0.0;
    double v = 0.0;
    for (Eigen::Index k = 0; k + 1 < u.size(); ++k) {
      const auto input = [&](double tau) { return u(k) + (u(k + 1) - u(k)) * tau / kDt; };
      const auto acceleration = [&](double tau, double position, double velocity) {
        return mode.gain * input(tau) - c * velocity - w * w * position;
      };
      for (int i = 0; i < kSubsteps; ++i) {
        const double tau = i * h;
        const double k1x = v;
        const double k1v = acceleration(tau, x, v);
        const double k2x = v + 0.5 * h * k1v;
        const double k2v = acceleration(tau + 0.5 * h, x + 0.5 * h * k1x, k2x);
        const double k3x = v + 0.5 * h * k2v;
        const double k3v = acceleration(tau + 0.5 * h, x + 0.5 * h * k2x, k3x);
        const double k4x = v + h * k3v;
        const double k4v = acceleration(tau + h, x + h * k3x, k4x);
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      }
      y(k + 1, 0) += x;
    }
  }
  return y;
}

HankelDmdcHistory history(const std::vector<Mode>& modes, double duration, unsigned seed) {
  const Eigen::VectorXd u = rate_like_input(duration, seed);
  return {integrate(modes, u), u};
}

// The discrete poles of the modes, exp(s dt) with s = -zeta w +- i w sqrt(1 - zeta^2).
std::vector<std::complex<double>> analytic_eigenvalues(const std::vector<Mode>& modes) {
  std::vector<std::complex<double>> out;
  for (const Mode& mode : modes) {
    const double w = 2.0 * M_PI * mode.frequency_hz;
    const double sigma = -mode.damping_ratio * w;
    const double wd = w * std::sqrt(1.0 - mode.damping_ratio * mode.damping_ratio);
    out.push_back(std::exp(std::complex<double>(sigma, wd) * kDt));
    out.push_back(std::exp(std::complex<double>(sigma, -wd) * kDt));
  }
  return out;
}

// Distance of each analytic eigenvalue from the nearest fitted one, the largest.
double eigenvalue_error(const HankelDmdcModel& model, const std::vector<Mode>& modes) {
  double worst = 0.0;
  for (const std::complex<double>& expected : analytic_eigenvalues(modes)) {
    double nearest = INFINITY;
    for (Eigen::Index i = 0; i < model.eigenvalues.size(); ++i) {
      nearest = std::min(nearest, std::abs(model.eigenvalues(i) - expected));
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

HankelDmdcOptions with_delays(int delays) {
  HankelDmdcOptions options;
  options.delays = delays;
  return options;
}

const std::vector<Mode> kSloshMode{{0.3, 0.05, 1.0}};

// A piecewise-linear input is a first-order hold, for which the sampled equation of a second-order
// system, y_k+1 = a_1 y_k + a_2 y_k-1 + b_0 u_k+1 + b_1 u_k + b_2 u_k-1, is exact: two delays and
// three input samples represent the integrator's data exactly, and A's eigenvalues are exp(s dt).
// What is left is the RK4 error, (w h)^5 / 120 = 2e-16 per step at h = 1 ms (rounding level), and
// rounding amplified by the least squares of a consistent system, eps cond: the scaled [X; V] has a
// condition number of about 1 / (w dt)^2 = 2.8e3 (its second-difference direction), so 6e-13; 1e-8
// on the eigenvalues leaves four decades for the integrator. The free run multiplies a coefficient
// error by the recursion's static gain, about 1 / (w dt)^2 = 2.8e3 again: 1e-8 x 2.8e3 ~ 3e-5.
TEST(IdentifyHankelDmdc, EigenvaluesAndHeldOutFreeRunOfAnIndependentIntegrator) {
  const HankelDmdcModel model = fit_hankel_dmdc(
      {history(kSloshMode, 60.0, 1), history(kSloshMode, 60.0, 2)}, kDt, with_delays(2));
  ASSERT_EQ(model.failure(), "");
  EXPECT_EQ(model.rank, 5) << "the energy criterion keeps every direction of exact data";
  const double error = eigenvalue_error(model, kSloshMode);
  std::cout << "measured: rank " << model.rank << ", eigenvalues " << model.eigenvalues.transpose()
            << ", frequencies " << model.frequencies_hz().transpose() << " Hz, damping "
            << model.damping_ratios().transpose() << "; max |lambda - exp(s dt)| " << error
            << " (tolerance 1e-8)\n";
  EXPECT_LT(error, 1e-8);
  // The damped frequency w sqrt(1 - zeta^2) / 2 pi.
  EXPECT_NEAR(model.frequencies_hz()(0), 0.3 * std::sqrt(1.0 - 0.05 * 0.05), 1e-6);
  EXPECT_NEAR(model.damping_ratios()(0), 0.05, 1e-6);

  const HankelDmdcHistory held = history(kSloshMode, 60.0, 3);
  const double free_run = nrmse(model.simulate(held.inputs).col(0), held.outputs.col(0));
  std::cout << "measured: held-out free-run NRMSE " << free_run << " (bound 3e-5)\n";
  EXPECT_LT(free_run, 3e-5);
}

// Two modes (0.3 and 0.8 Hz) seen only through the sum of their positions: a fourth-order system
// with one output, whose sampled equation needs four output delays. With one or two delays the
// model cannot hold both modes: its free run misses the response (NRMSE of order one; it must
// exceed 0.5). With four the data are represented exactly: the scaled [X; V] has a condition number
// of 4e5 (its smallest singular value, 2.4e-6 of the largest, the fourth-difference direction), so
// rounding leaves a coefficient error of eps cond = 1e-10, which the free run amplifies by the
// static gain of the 0.3 Hz mode, 2.8e3: 3e-7; bound 1e-5. The default energy keeps that direction
// (energy 4e-12 of the total); dropping it (rank 8) loses the model: NRMSE above 0.5 again.
const std::vector<Mode> kTwoModes{{0.3, 0.05, 1.0}, {0.8, 0.03, 4.0}};

TEST(IdentifyHankelDmdc, PartiallyObservedStateNeedsDelays) {
  const std::vector<HankelDmdcHistory> training{history(kTwoModes, 60.0, 4),
                                                history(kTwoModes, 60.0, 5)};
  const HankelDmdcHistory held = history(kTwoModes, 60.0, 6);
  const auto free_run_nrmse = [&](const HankelDmdcModel& model) {
    const Eigen::MatrixXd run = model.simulate(held.inputs);
    return run.allFinite() ? nrmse(run.col(0), held.outputs.col(0)) : INFINITY;
  };
  double nrmse_by_delays[5] = {};
  for (const int delays : {1, 2, 4}) {
    const HankelDmdcModel model = fit_hankel_dmdc(training, kDt, with_delays(delays));
    const Eigen::MatrixXd run = model.simulate(held.inputs);
    nrmse_by_delays[delays] = run.allFinite() ? nrmse(run.col(0), held.outputs.col(0)) : INFINITY;
    std::cout << "measured: " << delays << " delay(s): rank " << model.rank << " of "
              << model.singular_values.size() << ", spectral radius " << model.spectral_radius()
              << ", failure '" << model.failure() << "', held-out free-run NRMSE "
              << nrmse_by_delays[delays];
    if (delays == 4) {
      const double error = eigenvalue_error(model, kTwoModes);
      std::cout << ", max |lambda - exp(s dt)| " << error << " (tolerance 1e-8)";
      EXPECT_LT(error, 1e-8); // eps cond = 1e-10 as the coefficients, with margin
    }
    std::cout << "\n";
  }
  EXPECT_GT(nrmse_by_delays[1], 0.5);
  EXPECT_GT(nrmse_by_delays[2], 0.5);
  EXPECT_LT(nrmse_by_delays[4], 1e-5);
  HankelDmdcOptions truncated = with_delays(4);
  truncated.rank = 8;
  const double truncated_nrmse = free_run_nrmse(fit_hankel_dmdc(training, kDt, truncated));
  std::cout << "measured: 4 delays at rank 8: held-out free-run NRMSE " << truncated_nrmse << "\n";
  EXPECT_GT(truncated_nrmse, 0.5);
}

// A growing oscillation (damping ratio -0.02) is fitted faithfully, and so refused: its spectral
// radius is exp(0.02 w dt) > 1. Outputs that never move, and non-finite data, are bad input.
TEST(IdentifyHankelDmdc, UnstableOrDegenerateFitIsRefused) {
  const std::vector<Mode> growing{{0.3, -0.02, 1.0}};
  const HankelDmdcModel model = fit_hankel_dmdc({history(growing, 60.0, 7)}, kDt, with_delays(2));
  const double expected = std::exp(0.02 * 2.0 * M_PI * 0.3 * kDt);
  std::cout << "measured: growing oscillation: spectral radius " << model.spectral_radius()
            << " (analytic " << expected << "), failure: " << model.failure() << "\n";
  EXPECT_NEAR(model.spectral_radius(), expected, 1e-8);
  EXPECT_NE(model.failure().find("unstable"), std::string::npos);

  HankelDmdcHistory still = history(kSloshMode, 10.0, 8);
  still.outputs.setZero();
  EXPECT_THROW(fit_hankel_dmdc({still}, kDt, with_delays(2)), std::invalid_argument);
  HankelDmdcHistory broken = history(kSloshMode, 10.0, 8);
  broken.outputs(10, 0) = NAN;
  EXPECT_THROW(fit_hankel_dmdc({broken}, kDt, with_delays(2)), std::invalid_argument);
  HankelDmdcModel diverged = fit_hankel_dmdc({history(kSloshMode, 10.0, 8)}, kDt, with_delays(2));
  diverged.state_matrix(0, 0) = NAN;
  EXPECT_NE(diverged.failure().find("not finite"), std::string::npos);
}

} // namespace
} // namespace sloshkit::identify
