// SINDy on the Lorenz system and SINDy with control on a forced
// damped oscillator (derivatives exact, by finite differences, and the weak form on noisy data).
#include "rate_product_system.hpp"

#include "sloshkit/identify/sindy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>

namespace sloshkit::identify {
namespace {

Eigen::Vector3d lorenz(const Eigen::Vector3d& s) {
  return {10.0 * (s(1) - s(0)), s(0) * (28.0 - s(2)) - s(1), s(0) * s(1) - 8.0 / 3.0 * s(2)};
}

// Lorenz from x0 = (-8, 8, 27), dt = 0.002, t in [0, 10], RK4 with 10 substeps per sample.
SindyHistory lorenz_history(bool exact_derivatives) {
  const double dt = 0.002;
  const int samples = 5001;
  SindyHistory h;
  h.time.resize(samples);
  h.states.resize(samples, 3);
  h.inputs.resize(samples, 0);
  if (exact_derivatives) {
    h.state_derivatives.resize(samples, 3);
  }
  Eigen::Vector3d s(-8.0, 8.0, 27.0);
  const double step = dt / 10.0;
  for (int i = 0; i < samples; ++i) {
    h.time(i) = dt * i;
    h.states.row(i) = s.transpose();
    if (exact_derivatives) {
      h.state_derivatives.row(i) = lorenz(s).transpose();
    }
    for (int j = 0; j < 10; ++j) {
      const Eigen::Vector3d k1 = lorenz(s);
      const Eigen::Vector3d k2 = lorenz(s + 0.5 * step * k1);
      const Eigen::Vector3d k3 = lorenz(s + 0.5 * step * k2);
      const Eigen::Vector3d k4 = lorenz(s + step * k3);
      s += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return h;
}

// True Lorenz coefficients in the degree-2 library of (x, y, z):
// 1, x, y, z, x^2, x y, x z, y^2, y z, z^2.
Eigen::MatrixXd lorenz_truth() {
  Eigen::MatrixXd xi = Eigen::MatrixXd::Zero(10, 3);
  xi(1, 0) = -10.0;
  xi(2, 0) = 10.0;
  xi(1, 1) = 28.0;
  xi(2, 1) = -1.0;
  xi(6, 1) = -1.0;
  xi(3, 2) = -8.0 / 3.0;
  xi(5, 2) = 1.0;
  return xi;
}

// Largest coefficient error relative to the largest true coefficient of the same equation.
double relative_error(const Eigen::MatrixXd& fitted, const Eigen::MatrixXd& truth) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < truth.cols(); ++i) {
    const double scale = truth.col(i).cwiseAbs().maxCoeff();
    worst = std::max(worst, (fitted.col(i) - truth.col(i)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

SindyOptions lorenz_options() {
  SindyOptions options;
  options.state_names = {"x", "y", "z"};
  options.library.polynomial_degree = 2;
  return options;
}

TEST(IdentifySindy, LorenzExactDerivatives) {
  const SindyModel model = fit_sindy({lorenz_history(true)}, lorenz_options());
  const double error = relative_error(model.coefficients, lorenz_truth());
  std::cout << model.equations();
  std::cout
      << "SINDy Lorenz exact derivatives, max coefficient error / max |coefficient|: measured "
      << error << ", tolerance 1e-6\n";
  EXPECT_LT(error, 1e-6);
  EXPECT_NE(model.equations().find("x' = -10.000 x + 10.000 y"), std::string::npos);
}

TEST(IdentifySindy, LorenzFiniteDifferences) {
  SindyOptions options = lorenz_options();
  options.derivative.method = DerivativeMethod::finite_difference;
  options.derivative.finite_difference_order = 2;
  const SindyModel model = fit_sindy({lorenz_history(false)}, options);
  const double error = relative_error(model.coefficients, lorenz_truth());
  std::cout << model.equations();
  std::cout << "SINDy Lorenz 2nd-order finite differences, max coefficient error / max "
               "|coefficient|: measured "
            << error << ", tolerance 1e-3\n";
  EXPECT_LT(error, 1e-3);
}

TEST(IdentifySindy, LorenzSr3CrossValidationAndEnsemble) {
  SindyOptions options = lorenz_options();
  options.optimizer = SindyOptimizer::sr3;
  options.cross_validation_folds = 4;
  options.ensemble_models = 20;
  const SindyModel model = fit_sindy({lorenz_history(true)}, options);
  const double error = relative_error(model.coefficients, lorenz_truth());
  std::cout << "SINDy Lorenz SR3 + CV threshold " << model.threshold
            << " + 20-model ensemble, max relative coefficient error: measured " << error
            << ", tolerance 1e-6\n";
  EXPECT_LT(error, 1e-6);
  // Every true term is always included, every other term never.
  const Eigen::MatrixXd truth = lorenz_truth();
  for (Eigen::Index j = 0; j < truth.rows(); ++j) {
    for (Eigen::Index i = 0; i < truth.cols(); ++i) {
      EXPECT_EQ(model.inclusion_probability(j, i), truth(j, i) != 0.0 ? 1.0 : 0.0);
    }
  }
}

// Forced damped oscillator x'' + 2 zeta w x' + w^2 x = b u, states (x, v), u a sum of sines.
constexpr double kOmega = 2.0, kZeta = 0.1, kGain = 1.5;

double forcing(double t) {
  return std::sin(1.3 * t) + 0.5 * std::sin(3.1 * t + 0.4);
}

Eigen::Vector2d oscillator(const Eigen::Vector2d& s, double u) {
  return {s(1), -kOmega * kOmega * s(0) - 2.0 * kZeta * kOmega * s(1) + kGain * u};
}

SindyHistory oscillator_history(double relative_noise, unsigned seed) {
  const double dt = 0.01;
  const int samples = 4001;
  SindyHistory h;
  h.time.resize(samples);
  h.states.resize(samples, 2);
  h.inputs.resize(samples, 1);
  Eigen::Vector2d s(1.0, 0.0);
  const double step = dt / 10.0;
  for (int i = 0; i < samples; ++i) {
    const double t = dt * i;
    h.time(i) = t;
    h.states.row(i) = s.transpose();
    h.inputs(i, 0) = forcing(t);
    for (int j = 0; j < 10; ++j) {
      const double tj = t + step * j;
      const Eigen::Vector2d k1 = oscillator(s, forcing(tj));
      const Eigen::Vector2d k2 = oscillator(s + 0.5 * step * k1, forcing(tj + 0.5 * step));
      const Eigen::Vector2d k3 = oscillator(s + 0.5 * step * k2, forcing(tj + 0.5 * step));
      const Eigen::Vector2d k4 = oscillator(s + step * k3, forcing(tj + step));
      s += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  if (relative_noise > 0.0) {
    std::mt19937_64 generator(seed);
    for (Eigen::Index c = 0; c < 2; ++c) {
      const double rms = h.states.col(c).norm() / std::sqrt(static_cast<double>(samples));
      std::normal_distribution<double> normal(0.0, relative_noise * rms);
      for (Eigen::Index i = 0; i < samples; ++i) {
        h.states(i, c) += normal(generator);
      }
    }
  }
  return h;
}

// Library of degree 2 in (x, v, u): 1, x, v, u, x^2, x v, x u, v^2, v u, u^2.
Eigen::MatrixXd oscillator_truth() {
  Eigen::MatrixXd xi = Eigen::MatrixXd::Zero(10, 2);
  xi(2, 0) = 1.0;
  xi(1, 1) = -kOmega * kOmega;
  xi(2, 1) = -2.0 * kZeta * kOmega;
  xi(3, 1) = kGain;
  return xi;
}

SindyOptions oscillator_options() {
  SindyOptions options;
  options.state_names = {"x", "v"};
  options.input_names = {"u"};
  options.library.polynomial_degree = 2;
  return options;
}

TEST(IdentifySindy, ForcedOscillatorSavitzkyGolay) {
  SindyOptions options = oscillator_options();
  options.derivative.method = DerivativeMethod::savitzky_golay;
  options.derivative.half_window = 5;
  options.derivative.polynomial_order = 4;
  const SindyModel model = fit_sindy({oscillator_history(0.0, 0)}, options);
  const double error = relative_error(model.coefficients, oscillator_truth());
  std::cout << model.equations();
  std::cout << "SINDYc forced oscillator (Savitzky-Golay), max relative coefficient error: "
               "measured "
            << error << ", tolerance 1e-5\n";
  EXPECT_LT(error, 1e-5);
  // The identified model reproduces the trajectory.
  const SindyHistory h = oscillator_history(0.0, 0);
  const Eigen::MatrixXd simulated = model.simulate(h.states.row(0).transpose(), h.time, h.inputs);
  const double drift =
      (simulated - h.states).cwiseAbs().maxCoeff() / h.states.cwiseAbs().maxCoeff();
  std::cout << "SINDYc simulated trajectory max error / max |state|: measured " << drift
            << ", tolerance 1e-4\n";
  EXPECT_LT(drift, 1e-4);
}

TEST(IdentifySindy, ForcedOscillatorWeakFormTwoPercentNoise) {
  SindyOptions options = oscillator_options();
  options.weak_form = true;
  options.weak_window_samples = 201;
  options.threshold = 0.05;
  const SindyModel model = fit_sindy({oscillator_history(0.02, 3)}, options);
  const Eigen::MatrixXd truth = oscillator_truth();
  double worst = 0.0;
  for (Eigen::Index j = 0; j < truth.rows(); ++j) {
    for (Eigen::Index i = 0; i < truth.cols(); ++i) {
      if (truth(j, i) != 0.0) {
        worst = std::max(worst, std::abs(model.coefficients(j, i) / truth(j, i) - 1.0));
      } else {
        EXPECT_EQ(model.coefficients(j, i), 0.0) << "spurious term " << model.feature_names[j];
      }
    }
  }
  std::cout << model.equations();
  std::cout << "SINDYc weak form, 2% noise, max relative error of the true coefficients: measured "
            << worst << ", tolerance 0.02\n";
  EXPECT_LT(worst, 0.02);
  // For information: the same data through second-order finite differences.
  const SindyModel differenced = fit_sindy({oscillator_history(0.02, 3)}, oscillator_options());
  std::cout << "  finite differences on the same data:\n" << differenced.equations();
}

// A user term: the quadratic drag v' = -0.3 |v| v + u is found only with the term "abs(v)*v".
TEST(IdentifySindy, UserTermQuadraticDrag) {
  SindyHistory h;
  const int samples = 3001;
  const double dt = 0.01;
  h.time.resize(samples);
  h.states.resize(samples, 1);
  h.inputs.resize(samples, 1);
  h.state_derivatives.resize(samples, 1);
  double v = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double t = dt * i;
    const double u = 2.0 * std::sin(0.7 * t) + std::sin(2.3 * t);
    h.time(i) = t;
    h.states(i, 0) = v;
    h.inputs(i, 0) = u;
    h.state_derivatives(i, 0) = -0.3 * std::abs(v) * v + u;
    v += dt * h.state_derivatives(i, 0); // any trajectory will do: derivatives are exact
  }
  SindyOptions options;
  options.state_names = {"v"};
  options.input_names = {"u"};
  options.library.polynomial_degree = 1;
  options.library.custom_terms.push_back(parse_custom_term("abs(v)*v", {"v", "u"}));
  const SindyModel model = fit_sindy({h}, options);
  std::cout << model.equations();
  const double error = std::abs(model.coefficients(3, 0) + 0.3) / 0.3;
  std::cout << "SINDy user term abs(v)*v coefficient relative error: measured " << error
            << ", tolerance 1e-9\n";
  EXPECT_LT(error, 1e-9);
  EXPECT_NE(model.equations().find("abs(v)*v"), std::string::npos);
  EXPECT_THROW(parse_custom_term("w*v", {"v", "u"}), std::invalid_argument);
  EXPECT_THROW(parse_custom_term("tan(v)", {"v", "u"}), std::invalid_argument);
  EXPECT_THROW(parse_custom_term("v^0", {"v", "u"}), std::invalid_argument);
}

// SINDy with control with the rotating-frame library: the two-mode system of
// rate_product_system.hpp (an independent RK4 integrator) on states (y_x, y_z, y_x', y_z') and
// inputs Omega, Omega' about x, y, z, all monomials up to degree 2 (65 terms, the products
// Omega_i Omega_j among them), derivatives by Savitzky-Golay cubics over 21 samples. Their
// truncation error is of relative order (w M dt)^4 for the fastest signal, the product
// Omega_x^2 at w = 2 x 1.3 rad/s: (2.6 x 10 x 0.01)^4 = 4.6e-3, which bounds the coefficient errors
// (relative) and the NRMSE of the RK4 simulation of a held-out history from rest.
TEST(IdentifySindy, RateProductLibraryRecoversTheRotatingFrameTerms) {
  std::vector<SindyHistory> training;
  for (const test::Rates& rates : {test::kTrainA, test::kTrainB}) {
    const test::RateProductRecord r = test::record_rate_product_system(rates, 40.0);
    SindyHistory h;
    h.time = r.time;
    h.states.resize(r.time.size(), 4);
    h.states << r.outputs, r.output_rates;
    h.inputs = r.inputs;
    training.push_back(h);
  }
  SindyOptions options;
  options.state_names = {"y_x", "y_z", "v_x", "v_z"};
  options.input_names = {"omega_x",     "omega_y",     "omega_z",
                         "omega_dot_x", "omega_dot_y", "omega_dot_z"};
  options.library.polynomial_degree = 2;
  options.library.include_constant = false;
  options.derivative.method = DerivativeMethod::savitzky_golay;
  const SindyModel model = fit_sindy(training, options);
  std::cout << model.equations(6);
  const double bound = std::pow(2.6 * 10 * test::kDt, 4);
  const auto coefficient = [&](const std::string& feature, Eigen::Index state) {
    for (std::size_t j = 0; j < model.feature_names.size(); ++j) {
      if (model.feature_names[j] == feature) {
        return model.coefficients(static_cast<Eigen::Index>(j), state);
      }
    }
    ADD_FAILURE() << "no feature " << feature;
    return 0.0;
  };
  const struct {
    const char* feature;
    Eigen::Index state;
    double expected;
  } terms[] = {{"y_x", 2, -test::kK},
               {"v_x", 2, -test::kC},
               {"omega_x", 2, -test::kA},
               {"omega_dot_x", 2, -test::kB},
               {"omega_y omega_z", 2, test::kE},
               {"y_z", 3, -test::kKz},
               {"v_z", 3, -test::kCz},
               {"omega_dot_z", 3, -test::kBz},
               {"omega_x^2", 3, test::kEz}};
  for (const auto& term : terms) {
    const double fitted = coefficient(term.feature, term.state);
    std::cout << "measured: " << term.feature << " in " << options.state_names[term.state]
              << "': " << fitted << " (true " << term.expected << ", relative "
              << (fitted - term.expected) / term.expected << ", tolerance " << bound << ")\n";
    EXPECT_NEAR(fitted, term.expected, bound * std::abs(term.expected));
  }
  const test::RateProductRecord held = test::record_rate_product_system(test::kHeldOut, 40.0);
  const Eigen::MatrixXd simulated =
      model.simulate(Eigen::VectorXd::Zero(4), held.time, held.inputs);
  for (Eigen::Index c = 0; c < 2; ++c) {
    const double error =
        (simulated.col(c) - held.outputs.col(c)).norm() / held.outputs.col(c).norm();
    std::cout << "measured: SINDy held-out simulation NRMSE, output " << c << ": " << error
              << " (bound " << bound << ")\n";
    EXPECT_LT(error, bound);
  }
}

TEST(IdentifySindy, BadInputIsRejected) {
  SindyHistory h = oscillator_history(0.0, 0);
  h.states(10, 1) = std::nan("");
  EXPECT_THROW(fit_sindy({h}, oscillator_options()), std::invalid_argument);
  h = oscillator_history(0.0, 0);
  h.inputs.conservativeResize(100, 1);
  EXPECT_THROW(fit_sindy({h}, oscillator_options()), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::identify
