// Neural NARX against an independent integrator of a system the polynomial NARX cannot represent:
// a driven Duffing oscillator (cubic stiffness), integrated here by RK4. The polynomial NARX is
// linear in its lagged outputs, so no input degree gives it the output nonlinearity x^3.
// Also: the back-propagated gradient against central differences, bit-identical fits (repeated,
// and with one or two OpenMP threads), the refusal of a diverging free run, and bad input.
#include "sloshkit/identify/narx.hpp"
#include "sloshkit/identify/neural_narx.hpp"
#include "sloshkit/identify/scoring.hpp"

#include "lbfgs.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>

namespace sloshkit::identify {
namespace {

// x'' + 2 zeta w x' + w^2 x + kappa x^3 = u(t): the SPICEsat mode (0.30 Hz) with zeta 0.1, the
// cubic term doubling the stiffness at x = 1 (kappa = w^2); sampled every 0.05 s (w dt = 0.094).
constexpr double kW = 1.885, kZeta = 0.1, kKappa = kW * kW, kDt = 0.05;

// u(t) = a_1 sin(f_1 t) + a_2 sin(f_2 t): zero at t = 0, so the oscillator starts at rest.
struct Forcing {
  double a1, f1, a2, f2;
  double at(double t) const { return a1 * std::sin(f1 * t) + a2 * std::sin(f2 * t); }
};

Eigen::Vector2d duffing(const Forcing& u, double t, const Eigen::Vector2d& s, double kappa) {
  return {s(1), u.at(t) - 2.0 * kZeta * kW * s(1) - kW * kW * s(0) - kappa * std::pow(s(0), 3)};
}

// Samples of x and u, RK4 at a twentieth of the sample step.
NarxHistory simulate_duffing(const Forcing& u, double duration, double kappa = kKappa) {
  const auto samples = static_cast<Eigen::Index>(std::lround(duration / kDt)) + 1;
  NarxHistory h{Eigen::MatrixXd(samples, 1), Eigen::MatrixXd(samples, 1)};
  Eigen::Vector2d s = Eigen::Vector2d::Zero();
  constexpr int kSubsteps = 20;
  const double step = kDt / kSubsteps;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    h.outputs(k, 0) = s(0);
    h.inputs(k, 0) = u.at(t);
    for (int n = 0; n < kSubsteps; ++n) {
      const double tn = t + n * step;
      const Eigen::Vector2d k1 = duffing(u, tn, s, kappa);
      const Eigen::Vector2d k2 = duffing(u, tn + step / 2, s + step / 2 * k1, kappa);
      const Eigen::Vector2d k3 = duffing(u, tn + step / 2, s + step / 2 * k2, kappa);
      const Eigen::Vector2d k4 = duffing(u, tn + step, s + step * k3, kappa);
      s += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return h;
}

const Forcing kTrainA{3.0, 1.6, 1.5, 0.7};
const Forcing kTrainB{2.0, 2.3, 2.5, 1.1};
const Forcing kHeldOut{2.5, 1.9, 2.0, 0.9};
constexpr double kDuration = 120.0; // s

std::vector<NarxHistory> training() {
  return {simulate_duffing(kTrainA, kDuration), simulate_duffing(kTrainB, kDuration)};
}

// Two output lags and two input lags: y[k] - 2 y[k-1] + y[k-2] = dt^2 y''(t_k-1) + O(dt^4) needs
// u at k - 1, which a single input lag (u[k] only) would answer half a sample late.
NeuralNarxOptions options() {
  NeuralNarxOptions o;
  o.output_names = {"x"};
  o.input_names = {"u"};
  o.output_lags = 2;
  o.input_lags = 2;
  o.hidden_units = 10;
  return o;
}

// The bound: what a 5 % error in the cubic stiffness does to the held-out response, the smaller
// of the NRMSEs between the true response and those with kappa x 0.95 and x 1.05 (independent
// runs of the same integrator). A model below it reproduces the hardening better than a Duffing
// model whose kappa is off by 5 %. The cubic term as a whole (kappa = 0 against kappa) and the
// linear ARX of the same lags must both be far worse, and the ARX worse than the neural NARX.
TEST(IdentifyNeuralNarx, FreeRunReproducesADuffingOscillatorTheArxCannot) {
  const std::vector<NarxHistory> histories = training();
  const NarxHistory held = simulate_duffing(kHeldOut, kDuration);
  const NeuralNarxFit fit = fit_neural_narx(histories, options());
  ASSERT_TRUE(fit.failure.empty()) << fit.failure;
  const Eigen::MatrixXd run = fit.model.simulate(held.inputs);
  EXPECT_TRUE(fit.model.free_run_failure(run).empty());
  const double neural = nrmse(run.col(0), held.outputs.col(0));

  NarxOptions arx;
  arx.output_names = {"x"};
  arx.input_names = {"u"};
  arx.output_lags = 2;
  arx.input_lags = 2;
  arx.input_degree = 1; // linear in u too: ARX
  const NarxModel linear = fit_narx(histories, arx);
  const double arx_error = nrmse(linear.simulate(held.inputs).col(0), held.outputs.col(0));
  const auto response_change = [&](double kappa) {
    return nrmse(simulate_duffing(kHeldOut, kDuration, kappa).outputs.col(0), held.outputs.col(0));
  };
  const double bound = std::min(response_change(0.95 * kKappa), response_change(1.05 * kKappa));
  std::cout << "neural NARX: " << fit.iterations << " L-BFGS iterations (stop: " << fit.stop
            << "), kept iteration " << fit.best_iteration << ", validation RMS "
            << fit.linear_validation << " (linear start) -> " << fit.validation << "\n"
            << "measured: held-out free-run NRMSE neural NARX " << neural << ", ARX " << arx_error
            << ", kappa = 0 " << response_change(0.0) << " (bound: kappa off by 5 %, " << bound
            << ")\n";
  EXPECT_LT(neural, bound);
  EXPECT_LT(neural, arx_error);
}

// A deterministic perturbation of every parameter, so that no unit sits at the start's W2 = 0.
NeuralNarxModel perturbed_model() {
  const std::vector<NarxHistory> histories{simulate_duffing(kTrainA, 20.0)};
  NeuralNarxOptions o = options();
  o.max_iterations = 0; // the linear start
  NeuralNarxModel model = fit_neural_narx(histories, o).model;
  Eigen::VectorXd p = model.parameters();
  std::mt19937_64 generator(7);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    p(i) += 0.5 * (static_cast<double>(generator() >> 11) * 0x1.0p-53 - 0.5);
  }
  model.set_parameters(p);
  return model;
}

// Central differences, step h = 1e-5 on parameters of order one: truncation h^2 / 6 |J'''| and
// rounding eps |J| / h, each about 1e-11 of |grad J|_inf here, so the agreement expected is near
// 1e-10; the tolerance 1e-6 leaves room for the curvature of other data. A wrong term of the
// back-propagation (a sign, a missing factor) is an error of order one.
TEST(IdentifyNeuralNarx, GradientMatchesCentralDifferences) {
  const std::vector<NarxHistory> histories{simulate_duffing(kTrainB, 20.0)};
  NeuralNarxModel model = perturbed_model();
  constexpr double kDecay = 1e-3;
  Eigen::VectorXd gradient;
  neural_narx_loss(model, histories, kDecay, &gradient);
  const Eigen::VectorXd p = model.parameters();
  Eigen::VectorXd finite(p.size());
  constexpr double kStep = 1e-5;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Eigen::VectorXd q = p;
    q(i) = p(i) + kStep;
    model.set_parameters(q);
    const double plus = neural_narx_loss(model, histories, kDecay, nullptr);
    q(i) = p(i) - kStep;
    model.set_parameters(q);
    const double minus = neural_narx_loss(model, histories, kDecay, nullptr);
    finite(i) = (plus - minus) / (2.0 * kStep);
  }
  const double error =
      (gradient - finite).lpNorm<Eigen::Infinity>() / gradient.lpNorm<Eigen::Infinity>();
  std::cout << "measured: gradient of " << p.size() << " parameters, |analytic - central|_inf / "
            << "|analytic|_inf = " << error << " (|grad|_inf " << gradient.lpNorm<Eigen::Infinity>()
            << ", tolerance 1e-6)\n";
  EXPECT_LT(error, 1e-6);
}

// The same data and options give the same bits: twice, and with one and two OpenMP threads.
TEST(IdentifyNeuralNarx, FitsAreBitIdentical) {
  const std::vector<NarxHistory> histories{simulate_duffing(kTrainA, 40.0)};
  NeuralNarxOptions o = options();
  o.max_iterations = 60;
  omp_set_num_threads(1);
  const Eigen::VectorXd one = fit_neural_narx(histories, o).model.parameters();
  const Eigen::VectorXd again = fit_neural_narx(histories, o).model.parameters();
  omp_set_num_threads(2);
  const Eigen::VectorXd two = fit_neural_narx(histories, o).model.parameters();
  const auto same_bits = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() &&
           std::equal(a.data(), a.data() + a.size(), b.data(),
                      [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; });
  };
  std::cout << "measured: max |difference| repeated " << (one - again).lpNorm<Eigen::Infinity>()
            << ", 1 vs 2 threads " << (one - two).lpNorm<Eigen::Infinity>() << "\n";
  EXPECT_TRUE(same_bits(one, again)) << "two fits differ";
  EXPECT_TRUE(same_bits(one, two)) << "fits with 1 and 2 threads differ";
}

// A recursion with a pole outside the unit circle (y[k] = 1.5 y[k-1] through the skip term) grows
// without bound from the first nonzero input; such a free run is refused, and so is a NaN.
TEST(IdentifyNeuralNarx, DivergingFreeRunIsRefused) {
  NeuralNarxModel model = perturbed_model();
  model.output_weights.setZero();
  model.skip_weights.setZero();
  model.skip_weights(0, 0) = 1.5;
  model.skip_weights(0, 2) = 1.0;
  const Eigen::MatrixXd run = model.simulate(simulate_duffing(kHeldOut, 20.0).inputs);
  const std::string failure = model.free_run_failure(run);
  std::cout << "refused: " << failure << "\n";
  EXPECT_NE(failure.find("diverges"), std::string::npos);
  Eigen::MatrixXd not_finite = Eigen::MatrixXd::Zero(3, 1);
  not_finite(1, 0) = std::nan("");
  EXPECT_EQ(model.free_run_failure(not_finite), "the free run is not finite");
}

// The optimiser alone on the Rosenbrock function from (-1.2, 1) (Nocedal & Wright's test): the
// minimum is (1, 1), where the Hessian's eigenvalues are 0.4 and 1002, so stopping at
// |g|_inf <= 1e-10 leaves |x - (1, 1)| <= 1e-10 / 0.4; tolerance 1e-8.
TEST(IdentifyNeuralNarx, LbfgsFindsTheRosenbrockMinimum) {
  const auto rosenbrock = [](const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    const double a = x(1) - x(0) * x(0);
    g(0) = -400.0 * x(0) * a - 2.0 * (1.0 - x(0));
    g(1) = 200.0 * a;
    return 100.0 * a * a + (1.0 - x(0)) * (1.0 - x(0));
  };
  detail::LbfgsOptions o;
  o.relative_decrease = 0.0; // stop on the gradient alone
  const detail::LbfgsResult result = detail::minimise_lbfgs(
      rosenbrock, Eigen::Vector2d(-1.2, 1.0), o, [](int, const Eigen::VectorXd&) { return true; });
  const double error = (result.x - Eigen::Vector2d(1.0, 1.0)).lpNorm<Eigen::Infinity>();
  std::cout << "measured: L-BFGS on Rosenbrock: " << result.iterations
            << " iterations (stop: " << result.stop << "), |x - x*|_inf " << error
            << " (tolerance 1e-8)\n";
  EXPECT_EQ(result.stop, "gradient");
  EXPECT_LT(error, 1e-8);
}

TEST(IdentifyNeuralNarx, BadInputIsRejected) {
  NarxHistory h = simulate_duffing(kTrainA, 20.0);
  NarxHistory wrong = h;
  wrong.inputs.conservativeResize(Eigen::NoChange, 2);
  EXPECT_THROW(fit_neural_narx({wrong}, options()), std::invalid_argument);
  NarxHistory nan = h;
  nan.outputs(5, 0) = std::nan("");
  EXPECT_THROW(fit_neural_narx({nan}, options()), std::invalid_argument);
  EXPECT_THROW(fit_neural_narx({simulate_duffing(kTrainA, 1.0)}, options()),
               std::invalid_argument); // 17 training samples for 65 parameters
  NeuralNarxOptions o = options();
  o.hidden_units = 0;
  EXPECT_THROW(fit_neural_narx({h}, o), std::invalid_argument);
  o = options();
  o.validation_fraction = 0.0;
  EXPECT_THROW(fit_neural_narx({h}, o), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::identify
