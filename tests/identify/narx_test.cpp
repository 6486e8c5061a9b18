// Polynomial NARX against an independent integrator (rate_product_system.hpp): fitted on two
// histories, scored in free run on a third with other amplitudes and frequencies.
#include "rate_product_system.hpp"

#include "sloshkit/identify/narx.hpp"
#include "sloshkit/identify/scoring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <string>

namespace sloshkit::identify {
namespace {

using namespace test;

NarxOptions options(int input_degree) {
  NarxOptions o;
  o.output_names = {"y_x", "y_z"};
  o.input_names = {"omega_x", "omega_y", "omega_z", "omega_dot_x", "omega_dot_y", "omega_dot_z"};
  o.input_degree = input_degree;
  return o;
}

// With one input lag, y_k = a_1 y_k-1 + a_2 y_k-2 + b . phi(u_k) represents the continuous system
// to first order in the step: it answers the input half a sample late, a phase error of w dt / 2 at
// the mode w, which leaves an NRMSE of about w dt / 2: 0.0094 on y_x (w = 1.885 rad/s) and 0.014
// on y_z (w = 2.83 rad/s). The bound is w dt per output, twice that.
const double kFreeRunNrmseBound[2] = {std::sqrt(kK) * kDt, std::sqrt(kKz) * kDt};

TEST(IdentifyNarx, FreeRunReproducesAnIndependentNonlinearIntegrator) {
  const NarxModel model = fit_narx(
      {simulate_rate_product_system(kTrainA, 40.0), simulate_rate_product_system(kTrainB, 40.0)},
      options(2));
  const NarxHistory held = simulate_rate_product_system(kHeldOut, 40.0);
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
  const NarxModel model = fit_narx(
      {simulate_rate_product_system(kTrainA, 40.0), simulate_rate_product_system(kTrainB, 40.0)},
      options(1));
  const NarxHistory held = simulate_rate_product_system(kHeldOut, 40.0);
  const Eigen::MatrixXd predicted = model.simulate(held.inputs);
  const double error = nrmse(predicted.col(1), held.outputs.col(1));
  std::cout << "measured: ARX (input degree 1) free-run NRMSE, output 1: " << error
            << " (must exceed 10 x the NARX bound)\n";
  EXPECT_GT(error, 10.0 * kFreeRunNrmseBound[1]);
}

TEST(IdentifyNarx, BadInputIsRejected) {
  NarxHistory h = simulate_rate_product_system(kTrainA, 1.0);
  h.inputs.conservativeResize(Eigen::NoChange, 5);
  EXPECT_THROW(fit_narx({h}, options(2)), std::invalid_argument);
  NarxHistory short_history = simulate_rate_product_system(kTrainA, 0.5);
  EXPECT_THROW(fit_narx({short_history}, options(2)), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::identify
