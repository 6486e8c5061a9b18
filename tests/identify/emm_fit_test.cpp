// The four-coefficient EMM recovered from synthetic bang-stop-bang
// histories (A = 0.02, B = 0.05, C = 0.1885, K = 3.553), two manoeuvres fitted jointly.
#include "synthetic_emm.hpp"

#include "sloshkit/identify/emm_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace sloshkit::identify {
namespace {

std::vector<EmmHistory> two_manoeuvres(double noise, double dt, unsigned seed = 1) {
  const test::EmmTruth truth;
  return {
      test::make_emm_history("bsb_4mNm_10s", {0.004, 10.0, 30.0}, truth, 70.0, dt, noise, seed),
      test::make_emm_history("bsb_3mNm_6s", {0.003, 6.0, 25.0}, truth, 60.0, dt, noise, seed + 1)};
}

Eigen::Vector4d truth_vector() {
  const test::EmmTruth truth;
  return {truth.a, truth.b, truth.c, truth.k};
}

TEST(IdentifyEmmFit, NoiseFreeRecoveryToOnePpm) {
  const EmmFitResult fit = fit_emm(two_manoeuvres(0.0, 0.02), {});
  const Eigen::Vector4d truth = truth_vector();
  const double error = ((fit.parameters - truth).cwiseQuotient(truth)).cwiseAbs().maxCoeff();
  std::cout << "EMM noise-free: A B C K = " << fit.parameters.transpose() << ", Ipopt "
            << fit.ipopt_status << ", " << fit.iterations << " iterations\n";
  std::cout << "EMM noise-free max relative coefficient error: measured " << error
            << ", tolerance 1e-6\n";
  EXPECT_TRUE(fit.converged);
  EXPECT_LT(error, 1e-6);
  EXPECT_NEAR(fit.natural_frequency, std::sqrt(truth(3)), 1e-6 * std::sqrt(truth(3)));
  EXPECT_LT(fit.nrmse[0], 1e-6);
}

// Three independent noise realisations: each must be within 3 % and within 3 standard errors of the
// truth (one realisation alone would test the luck of a seed, three test the standard errors).
TEST(IdentifyEmmFit, TwoPercentNoiseWithinThreePercentAndThreeSigma) {
  const Eigen::Vector4d truth = truth_vector();
  for (const unsigned seed : {7U, 14U, 21U}) {
    const EmmFitResult fit = fit_emm(two_manoeuvres(0.02, 0.02, seed), {});
    const Eigen::Vector4d relative = (fit.parameters - truth).cwiseQuotient(truth).cwiseAbs();
    const Eigen::Vector4d sigmas =
        (fit.parameters - truth).cwiseQuotient(fit.standard_errors).cwiseAbs();
    std::cout << "EMM 2% noise (seed " << seed << "): A B C K = " << fit.parameters.transpose()
              << "\n  standard errors " << fit.standard_errors.transpose()
              << "\n  equation-error start " << fit.equation_error_start.transpose() << "\n";
    std::cout << "EMM 2% noise max relative coefficient error: measured " << relative.maxCoeff()
              << ", tolerance 0.03\n";
    std::cout << "EMM 2% noise max |error| / standard error: measured " << sigmas.maxCoeff()
              << ", tolerance 3\n";
    std::cout << "EMM 2% noise fit NRMSE: measured " << fit.nrmse[0] << ", " << fit.nrmse[1]
              << ", expected about the noise level 0.02, tolerance 0.002\n";
    EXPECT_TRUE(fit.converged);
    EXPECT_LT(relative.maxCoeff(), 0.03);
    EXPECT_LT(sigmas.maxCoeff(), 3.0);
    // The residual is the noise: NRMSE close to 0.02 (a biased fit would leave model error on top).
    EXPECT_NEAR(fit.nrmse[0], 0.02, 0.002);
  }
}

TEST(IdentifyEmmFit, SpringMassRecoveredFromAnIndependentIntegrator) {
  // A physical point mass (m = 0.178 kg at L = 0.15 m, w = 1.885 rad/s, zeta = 0.05) on the body,
  // integrated in its own variables by the test's RK4 (synthetic_emm.hpp), not by the library's
  // simulator. The fit must return K = w^2, C = 2 zeta w, M = m L^2 and the mass m. Tolerance
  // 1e-6 relative, as for the four-coefficient model on the same samples: the data are exact to
  // ~1e-12, and the Hermite-Simpson collocation of the fit (fourth order) over the 0.04 s
  // intervals errs by about (w dt)^4 / 2880 = 1.1e-8 per interval, so 1e-6 leaves the
  // discretisation a factor of ~100 while any error in the model's equations (a sign, a factor of
  // L) is O(1).
  const test::PhysicalSpringMassSlosh slosh;
  const std::vector<EmmHistory> histories = {
      test::integrate_history("bsb_4mNm_10s", {0.004, 10.0, 30.0}, slosh, 70.0, 0.02, 0.0, 1),
      test::integrate_history("bsb_3mNm_6s", {0.003, 6.0, 25.0}, slosh, 60.0, 0.02, 0.0, 2)};
  const double inertia = slosh.mass * slosh.lever_arm * slosh.lever_arm;
  const Eigen::Vector3d truth(slosh.frequency * slosh.frequency,
                              2.0 * slosh.damping * slosh.frequency, inertia);
  EmmFitOptions options;
  options.kind = EmmKind::spring_mass;
  options.lever_arm = slosh.lever_arm;
  const EmmFitResult fit = fit_emm(histories, options);
  const double error = (fit.parameters - truth).cwiseQuotient(truth).cwiseAbs().maxCoeff();
  const double mass_error = std::abs(fit.slosh_mass / slosh.mass - 1.0);
  std::cout << "spring-mass from an independent RK4: K C M = " << fit.parameters.transpose()
            << " (truth " << truth.transpose() << "), mass " << fit.slosh_mass << " kg (truth "
            << slosh.mass << "), zeta " << fit.damping_ratio << "\n";
  std::cout << "spring-mass max relative coefficient error: measured " << error << ", mass "
            << mass_error << ", tolerance 1e-6\n";
  EXPECT_TRUE(fit.converged);
  EXPECT_LT(error, 1e-6);
  EXPECT_LT(mass_error, 1e-6);
  EXPECT_NEAR(fit.damping_ratio, slosh.damping, 1e-6 * slosh.damping);
  EXPECT_EQ(fit.degenerate, "");
}

// Ipopt relaxes a bound by bound_relax_factor = 1e-8 (absolute for a bound below 1): 2.2e-6 of the
// bounded slosh inertia m L^2 = 0.0045 N m s^2 of 0.2 kg at 0.15 m, and more below; 1e-5 relative.
constexpr double kBoundRelaxation = 1e-5;

// The slosh-mass bound (EmmFitOptions::maximum_slosh_mass): on the same exact data, a bound above
// the true 0.178 kg leaves the fit as it was (not on the bound), one below it (0.1 kg) holds the
// mass there and says so.
TEST(IdentifyEmmFit, SpringMassEndsOnItsSloshMassBound) {
  const test::PhysicalSpringMassSlosh slosh;
  const std::vector<EmmHistory> histories = {
      test::integrate_history("bsb_4mNm_10s", {0.004, 10.0, 30.0}, slosh, 70.0, 0.02, 0.0, 1)};
  EmmFitOptions options;
  options.kind = EmmKind::spring_mass;
  options.lever_arm = slosh.lever_arm;
  options.maximum_slosh_mass = 2.0 * slosh.mass;
  const EmmFitResult free_fit = fit_emm(histories, options);
  EXPECT_TRUE(free_fit.converged);
  EXPECT_NEAR(free_fit.slosh_mass, slosh.mass, 1e-6 * slosh.mass);
  EXPECT_FALSE(free_fit.slosh_mass_on_bound);
  options.maximum_slosh_mass = 0.1;
  const EmmFitResult bounded = fit_emm(histories, options);
  std::cout << "spring-mass bounded to 0.1 kg: mass " << bounded.slosh_mass << " kg, Ipopt "
            << bounded.ipopt_status << "\n";
  EXPECT_NEAR(bounded.slosh_mass, 0.1, 1e-4 * 0.1);
  EXPECT_LE(bounded.slosh_mass, 0.1 * (1.0 + kBoundRelaxation));
  EXPECT_TRUE(bounded.slosh_mass_on_bound);
}

// A spring-mass model cannot answer the four-coefficient model's Omega term (its torque follows
// Omega' through M s^2 / (s^2 + C s + K)); fitted to such data it ends with M = 0 at its bound,
// and that must be flagged, not reported as a slosh mass of zero kilograms.
// Two slosh modes at one lever arm, integrated here by RK4 (20 sub-steps per sample) with the
// analytic rate Omega = A (1 - cos(nu t)), and the torque written as the masses' reaction
// Gamma_s = -(z_1'' + z_2''): the two-mode fit must recover both modes. Hermite-Simpson on the
// 2-sample intervals (h = 0.04 s) is Simpson's rule, global error about (w h)^4 / 180 = 2.9e-6 of
// the torque at the faster mode (w = 3.77 rad/s); the weakly seen second mode's C_2 and M_2 carry a
// few times that, so 3e-5 relative (ten times the scheme's error) bounds the recovery. (Measured
// 7.4e-6, and 3.2e-6 at half the step: part of it is Ipopt's stopping point, not the scheme.)
EmmHistory two_mode_history(const std::string& name, double amplitude, double nu,
                            const Eigen::Matrix<double, 6, 1>& p) {
  constexpr double kDt = 0.02;
  constexpr int kSamples = 3001; // 60 s
  constexpr int kSubsteps = 20;
  using State = Eigen::Vector4d; // z_1, z_1', z_2, z_2'
  const auto omega_dot = [&](double t) { return amplitude * nu * std::sin(nu * t); };
  const auto rate = [&](const State& s, double t) {
    const double u = omega_dot(t);
    return State(s(1), -p(0) * s(0) - p(1) * s(1) - p(2) * u, s(3),
                 -p(3) * s(2) - p(4) * s(3) - p(5) * u);
  };
  EmmHistory h{name, Eigen::VectorXd(kSamples), Eigen::VectorXd(kSamples),
               Eigen::VectorXd(kSamples), Eigen::VectorXd(kSamples)};
  State s = State::Zero();
  const double step = kDt / kSubsteps;
  for (int k = 0; k < kSamples; ++k) {
    const double t = k * kDt;
    const State d = rate(s, t);
    h.time(k) = t;
    h.rate(k) = amplitude * (1.0 - std::cos(nu * t));
    h.rate_derivative(k) = omega_dot(t);
    h.torque(k) = -(d(1) + d(3));
    for (int n = 0; n < kSubsteps; ++n) {
      const double tn = t + n * step;
      const State k1 = rate(s, tn);
      const State k2 = rate(s + step / 2 * k1, tn + step / 2);
      const State k3 = rate(s + step / 2 * k2, tn + step / 2);
      const State k4 = rate(s + step * k3, tn + step);
      s += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return h;
}

TEST(IdentifyEmmFit, TwoModeSpringMassRecoversBothModes) {
  Eigen::Matrix<double, 6, 1> truth;
  truth << 3.553, 0.1885, 0.004, 14.2, 0.3, 0.0015; // 0.30 Hz and 0.60 Hz
  EmmFitOptions options;
  options.kind = EmmKind::two_mode_spring_mass;
  options.lever_arm = 0.15;
  const EmmFitResult fit = fit_emm(
      {two_mode_history("slow", 0.3, 0.4, truth), two_mode_history("fast", 0.5, 0.7, truth)},
      options);
  const double error = ((fit.parameters - truth).cwiseQuotient(truth)).cwiseAbs().maxCoeff();
  std::cout << "two-mode spring-mass: K_1 C_1 M_1 K_2 C_2 M_2 = " << fit.parameters.transpose()
            << ", Ipopt " << fit.ipopt_status << ", " << fit.iterations
            << " iterations; max relative error " << error << ", tolerance 3e-5\n";
  EXPECT_TRUE(fit.converged);
  EXPECT_LT(error, 3e-5);
  EXPECT_TRUE(fit.degenerate.empty());
  EXPECT_NEAR(fit.second_mode.natural_frequency, std::sqrt(truth(3)), 3e-5 * std::sqrt(truth(3)));
  EXPECT_NEAR(fit.second_mode.slosh_mass, truth(5) / (0.15 * 0.15), 3e-5 * truth(5) / 0.0225);
}

// Bounded in sum: the two modes' true masses are 0.178 + 0.067 kg; with the bound 0.2 kg their sum
// ends on it (each mode's own mass no longer the truth), flagged.
TEST(IdentifyEmmFit, TwoModeSpringMassIsBoundedInTheSumOfItsMasses) {
  Eigen::Matrix<double, 6, 1> truth;
  truth << 3.553, 0.1885, 0.004, 14.2, 0.3, 0.0015;
  EmmFitOptions options;
  options.kind = EmmKind::two_mode_spring_mass;
  options.lever_arm = 0.15;
  options.maximum_slosh_mass = 0.2;
  const EmmFitResult fit = fit_emm(
      {two_mode_history("slow", 0.3, 0.4, truth), two_mode_history("fast", 0.5, 0.7, truth)},
      options);
  const double total = fit.slosh_mass + fit.second_mode.slosh_mass;
  std::cout << "two-mode spring-mass bounded to 0.2 kg: masses " << fit.slosh_mass << " + "
            << fit.second_mode.slosh_mass << " kg, Ipopt " << fit.ipopt_status << "\n";
  EXPECT_NEAR(total, 0.2, 1e-4 * 0.2);
  EXPECT_LE(total, 0.2 * (1.0 + kBoundRelaxation));
  EXPECT_TRUE(fit.slosh_mass_on_bound);
}

TEST(IdentifyEmmFit, SpringMassOnFourCoefficientDataIsFlaggedDegenerate) {
  EmmFitOptions options;
  options.kind = EmmKind::spring_mass;
  const EmmFitResult fit = fit_emm(two_manoeuvres(0.0, 0.02), options);
  std::cout << "spring-mass on four-coefficient data: M = " << fit.parameters(2) << " +- "
            << fit.standard_errors(2) << ", Ipopt " << fit.ipopt_status << "; " << fit.degenerate
            << "\n";
  EXPECT_NE(fit.degenerate.find("within two standard errors of zero (M = "), std::string::npos)
      << fit.degenerate;
}

TEST(IdentifyEmmFit, ModelFileHasTheFourCoefficients) {
  const EmmFitResult fit = fit_emm(two_manoeuvres(0.0, 0.02), {});
  std::ostringstream out;
  write_emm_model_file(out, {{"x", fit}});
  const std::string text = out.str();
  EXPECT_NE(text.find("model = \"four_coefficient\""), std::string::npos);
  EXPECT_NE(text.find("[x]"), std::string::npos);
  EXPECT_NE(text.find("K_s = 3.55"), std::string::npos);
}

TEST(IdentifyEmmFit, BadInputIsRejectedWithAMessage) {
  std::vector<EmmHistory> histories = two_manoeuvres(0.0, 0.02);
  histories[0].torque.conservativeResize(10);
  EXPECT_THROW(fit_emm(histories, {}), std::invalid_argument);
  histories = two_manoeuvres(0.0, 0.02);
  histories[1].torque(5) = std::nan("");
  EXPECT_THROW(fit_emm(histories, {}), std::invalid_argument);
  EmmHistory tiny = histories[0];
  tiny.time.conservativeResize(9);
  tiny.rate.conservativeResize(9);
  tiny.rate_derivative.conservativeResize(9);
  tiny.torque.conservativeResize(9);
  try {
    fit_emm({tiny}, {});
    FAIL() << "too few samples accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least"), std::string::npos);
  }
}

} // namespace
} // namespace sloshkit::identify
