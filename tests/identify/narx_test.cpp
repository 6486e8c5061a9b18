// Polynomial NARX against an independent integrator: two slosh-like outputs driven by a 3-axis body
// rate with the rotating-frame nonlinearity (products of rates, as in the centrifugal load),
//   y_x'' + c_x y_x' + k_x y_x = -a Omega_x - b Omega_x' + e Omega_y Omega_z
//   y_z'' + c_z y_z' + k_z y_z = -b_z Omega_z' + e_z Omega_x^2,
// integrated by RK4 at a twentieth of the sample step with analytic rates. Fitted on two
// histories, scored in free run on a third with other amplitudes and frequencies.
#include "sloshkit/identify/narx.hpp"
#include "sloshkit/identify/scoring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <string>

namespace sloshkit::identify {
namespace {

constexpr double kDt = 0.01; // s, sample step
// Coefficients (SI): the SPICEsat mode (0.30 Hz, zeta 0.05) on x, a 0.45 Hz mode on z.
constexpr double kA = 0.02, kB = 0.05, kC = 0.1885, kK = 3.553, kE = 0.03;
constexpr double kBz = 0.03, kCz = 0.2, kKz = 8.0, kEz = 0.02;

struct Rates {
  std::array<double, 3> amplitude; // rad/s
  std::array<double, 3> frequency; // rad/s
};

// Omega_j = A_j (1 - cos(w_j t)): starts at rest with zero acceleration, as the model assumes.
void rates_at(const Rates& r, double t, Eigen::Vector3d& omega, Eigen::Vector3d& omega_dot) {
  for (int j = 0; j < 3; ++j) {
    omega(j) = r.amplitude[j] * (1.0 - std::cos(r.frequency[j] * t));
    omega_dot(j) = r.amplitude[j] * r.frequency[j] * std::sin(r.frequency[j] * t);
  }
}

Eigen::Vector4d derivative(const Rates& r, double t, const Eigen::Vector4d& s) {
  Eigen::Vector3d w;
  Eigen::Vector3d wd;
  rates_at(r, t, w, wd);
  return {s(1), -kC * s(1) - kK * s(0) - kA * w(0) - kB * wd(0) + kE * w(1) * w(2), s(3),
          -kCz * s(3) - kKz * s(2) - kBz * wd(2) + kEz * w(0) * w(0)};
}

NarxHistory simulate(const Rates& r, double duration) {
  const auto samples = static_cast<Eigen::Index>(std::lround(duration / kDt)) + 1;
  NarxHistory h{Eigen::MatrixXd(samples, 2), Eigen::MatrixXd(samples, 6)};
  Eigen::Vector4d s = Eigen::Vector4d::Zero();
  constexpr int kSubsteps = 20;
  const double step = kDt / kSubsteps;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    Eigen::Vector3d w;
    Eigen::Vector3d wd;
    rates_at(r, t, w, wd);
    h.outputs.row(k) << s(0), s(2);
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

NarxOptions options(int input_degree) {
  NarxOptions o;
  o.output_names = {"y_x", "y_z"};
  o.input_names = {"omega_x", "omega_y", "omega_z", "omega_dot_x", "omega_dot_y", "omega_dot_z"};
  o.input_degree = input_degree;
  return o;
}

const Rates kTrainA{{0.3, 0.2, 0.25}, {0.5, 0.9, 1.3}};
const Rates kTrainB{{0.15, 0.35, 0.2}, {1.1, 0.4, 0.7}};
const Rates kHeldOut{{0.25, 0.25, 0.3}, {0.8, 0.6, 1.0}};

// With one input lag, y_k = a_1 y_k-1 + a_2 y_k-2 + b . phi(u_k) represents the continuous system
// to first order in the step: it answers the input half a sample late, a phase error of w dt / 2 at
// the mode w, which leaves an NRMSE of about w dt / 2: 0.0094 on y_x (w = 1.885 rad/s) and 0.014
// on y_z (w = 2.83 rad/s). The bound is w dt per output, twice that.
const double kFreeRunNrmseBound[2] = {std::sqrt(kK) * kDt, std::sqrt(kKz) * kDt};

TEST(IdentifyNarx, FreeRunReproducesAnIndependentNonlinearIntegrator) {
  const NarxModel model = fit_narx({simulate(kTrainA, 40.0), simulate(kTrainB, 40.0)}, options(2));
  const NarxHistory held = simulate(kHeldOut, 40.0);
  const Eigen::MatrixXd predicted = model.simulate(held.inputs);
  std::cout << "NARX: " << model.terms() << " terms of " << model.coefficients.size()
            << ", spectral radius " << model.spectral_radius << "\n";
  // The input terms of the system, found among the 27 monomials: the one-lag model's input
  // coefficient is the continuous gain times dt^2 (y_k - 2 y_k-1 + y_k-2 = dt^2 y''), to first
  // order in w dt, so within 2 w dt = 3.8 % (x mode) relative.
  const auto coefficient = [&](const std::string& name, Eigen::Index output) {
    for (std::size_t j = 0; j < model.regressor_names.size(); ++j) {
      if (model.regressor_names[j] == name) {
        return model.coefficients(static_cast<Eigen::Index>(j), output);
      }
    }
    ADD_FAILURE() << "no regressor " << name;
    return 0.0;
  };
  const double dt2 = kDt * kDt;
  const struct {
    const char* name;
    Eigen::Index output;
    double expected;
  } terms[] = {{"omega_x[k]", 0, -kA * dt2},
               {"omega_dot_x[k]", 0, -kB * dt2},
               {"omega_y omega_z[k]", 0, kE * dt2},
               {"omega_dot_z[k]", 1, -kBz * dt2},
               {"omega_x^2[k]", 1, kEz * dt2}};
  for (const auto& term : terms) {
    const double fitted = coefficient(term.name, term.output);
    std::cout << "measured: " << term.name << " -> output " << term.output << ": " << fitted
              << ", gain x dt^2 " << term.expected << " (relative "
              << (fitted - term.expected) / term.expected << ", tolerance 0.038)\n";
    EXPECT_NEAR(fitted, term.expected, 2.0 * std::sqrt(kK) * kDt * std::abs(term.expected));
  }
  EXPECT_TRUE(model.stable());
  for (Eigen::Index c = 0; c < 2; ++c) {
    const double error = nrmse(predicted.col(c), held.outputs.col(c));
    std::cout << "measured: NARX free-run NRMSE on the held-out history, output " << c << ": "
              << error << " (bound " << kFreeRunNrmseBound[c] << ")\n";
    EXPECT_LT(error, kFreeRunNrmseBound[c]);
  }
}

// Without the products (input degree 1, an ARX model) the centrifugal terms cannot be represented:
// Omega_x^2 drives a large part of y_z.
TEST(IdentifyNarx, LinearInputsCannotRepresentTheRateProducts) {
  const NarxModel model = fit_narx({simulate(kTrainA, 40.0), simulate(kTrainB, 40.0)}, options(1));
  const NarxHistory held = simulate(kHeldOut, 40.0);
  const Eigen::MatrixXd predicted = model.simulate(held.inputs);
  const double error = nrmse(predicted.col(1), held.outputs.col(1));
  std::cout << "measured: ARX (input degree 1) free-run NRMSE, output 1: " << error
            << " (must exceed 10 x the NARX bound)\n";
  EXPECT_GT(error, 10.0 * kFreeRunNrmseBound[1]);
}

TEST(IdentifyNarx, BadInputIsRejected) {
  NarxHistory h = simulate(kTrainA, 1.0);
  h.inputs.conservativeResize(Eigen::NoChange, 5);
  EXPECT_THROW(fit_narx({h}, options(2)), std::invalid_argument);
  NarxHistory short_history = simulate(kTrainA, 0.5);
  EXPECT_THROW(fit_narx({short_history}, options(2)), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::identify
