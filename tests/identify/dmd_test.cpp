// DMD on damped standing and travelling waves (noise-free and noisy)
// and DMDc recovering the discrete A and B of a linear system.
#include "sloshkit/identify/dmd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>
#include <random>

namespace sloshkit::identify {
namespace {

// u(x, t) = sin(2 pi x) cos(w1 t) exp(-s1 t) + 0.7 cos(4 pi x - w2 t) exp(-s2 t) on 64 points.
constexpr double kW1 = 2.0 * M_PI * 0.5, kS1 = 0.1, kW2 = 2.0 * M_PI * 1.2, kS2 = 0.25;
constexpr double kDt = 0.02;

Eigen::MatrixXd waves(double noise, unsigned seed) {
  const int samples = 500;
  const int points = 64;
  Eigen::MatrixXd data(samples, points);
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, noise);
  for (int k = 0; k < samples; ++k) {
    const double t = kDt * k;
    for (int j = 0; j < points; ++j) {
      const double x = static_cast<double>(j) / points;
      data(k, j) = std::sin(2.0 * M_PI * x) * std::cos(kW1 * t) * std::exp(-kS1 * t) +
                   0.7 * std::cos(4.0 * M_PI * x - kW2 * t) * std::exp(-kS2 * t) +
                   (noise > 0.0 ? normal(generator) : 0.0);
    }
  }
  return data;
}

// True discrete eigenvalues in the model's order (by frequency, negative imaginary part first).
Eigen::VectorXcd true_eigenvalues() {
  Eigen::VectorXcd s(4);
  s << std::complex<double>(-kS1, -kW1), std::complex<double>(-kS1, kW1),
      std::complex<double>(-kS2, -kW2), std::complex<double>(-kS2, kW2);
  return (s * kDt).array().exp().matrix();
}

double damping_ratio(double sigma, double omega) {
  return sigma / std::hypot(sigma, omega);
}

TEST(IdentifyDmd, ExactDmdNoiseFreeEigenvaluesToOneE8) {
  DmdOptions options;
  options.delays = 2; // the standing wave alone is rank one: one delay makes it a pair
  const DmdModel model = fit_dmd(waves(0.0, 0), kDt, options);
  ASSERT_EQ(model.rank, 4) << "optimal hard threshold rank";
  const double error = (model.eigenvalues - true_eigenvalues()).cwiseAbs().maxCoeff();
  std::cout << "DMD noise-free: rank " << model.rank << " (Gavish-Donoho), frequencies "
            << model.frequencies_hz().transpose() << " Hz, damping "
            << model.damping_ratios().transpose() << "\n";
  std::cout << "DMD noise-free max |eigenvalue error|: measured " << error << ", tolerance 1e-8\n";
  std::cout << "DMD noise-free reconstruction error: measured " << model.reconstruction_error
            << ", tolerance 1e-8\n";
  EXPECT_LT(error, 1e-8);
  EXPECT_LT(model.reconstruction_error, 1e-8);
  const Eigen::MatrixXd back = model.reconstruct(100);
  EXPECT_LT((back - waves(0.0, 0).topRows(100)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(IdentifyDmd, NoisyDampingForwardBackwardAndTotalLeastSquares) {
  const Eigen::MatrixXd data = waves(0.2, 11);
  const double zeta1 = damping_ratio(kS1, kW1);
  const double zeta2 = damping_ratio(kS2, kW2);
  double worst_unbiased = 0.0;
  for (const DmdVariant variant :
       {DmdVariant::exact, DmdVariant::forward_backward, DmdVariant::total_least_squares}) {
    DmdOptions options;
    options.variant = variant;
    options.delays = 25; // a quarter period of the standing wave: its pair stands out of the noise
    options.rank = 4;
    const DmdModel model = fit_dmd(data, kDt, options);
    const Eigen::VectorXd zeta = model.damping_ratios();
    const double error =
        std::max({std::abs(zeta(0) / zeta1 - 1.0), std::abs(zeta(1) / zeta1 - 1.0),
                  std::abs(zeta(2) / zeta2 - 1.0), std::abs(zeta(3) / zeta2 - 1.0)});
    const char* name = variant == DmdVariant::exact              ? "exact"
                       : variant == DmdVariant::forward_backward ? "forward-backward"
                                                                 : "TLS";
    std::cout << "DMD noise 0.2 (" << name << "): damping " << zeta.transpose() << " (true "
              << zeta1 << ", " << zeta2 << "), frequencies " << model.frequencies_hz().transpose()
              << " Hz\n";
    std::cout << "DMD noise 0.2 " << name << " max relative damping error: measured " << error
              << (variant == DmdVariant::exact ? " (for comparison)" : ", tolerance 0.05") << "\n";
    if (variant != DmdVariant::exact) {
      worst_unbiased = std::max(worst_unbiased, error);
    }
  }
  EXPECT_LT(worst_unbiased, 0.05);
}

TEST(IdentifyDmd, GavishDonohoRankOnNoisyLowRankData) {
  const Eigen::MatrixXd data = waves(0.05, 5);
  DmdOptions options;
  options.delays = 2;
  const DmdModel model = fit_dmd(data, kDt, options);
  std::cout << "Gavish-Donoho rank with noise 0.05: measured " << model.rank << ", expected 4\n";
  EXPECT_EQ(model.rank, 4);
}

TEST(IdentifyDmd, HankelSingleChannel) {
  // One channel x(t) = exp(-0.1 t) cos(3 t): needs a delay embedding to show its oscillation.
  Eigen::MatrixXd signal(400, 1);
  for (int k = 0; k < 400; ++k) {
    signal(k, 0) = std::exp(-0.1 * kDt * k) * std::cos(3.0 * kDt * k);
  }
  DmdOptions options;
  options.delays = 20;
  const DmdModel model = fit_dmd(signal, kDt, options);
  ASSERT_EQ(model.rank, 2);
  const std::complex<double> s = model.continuous_eigenvalues()(1);
  const double error = std::abs(s - std::complex<double>(-0.1, 3.0));
  std::cout << "Hankel DMD single channel |s - s_true|: measured " << error << ", tolerance 1e-8\n";
  EXPECT_LT(error, 1e-8);
}

TEST(IdentifyDmd, DmdcRecoversAAndBToOneE12) {
  std::mt19937_64 generator(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int n = 6;
  const int q = 2;
  Eigen::MatrixXd a(n, n);
  Eigen::MatrixXd b(n, q);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      a(i, j) = normal(generator);
    }
    for (int j = 0; j < q; ++j) {
      b(i, j) = normal(generator);
    }
  }
  a *= 0.9 / a.eigenvalues().cwiseAbs().maxCoeff(); // spectral radius 0.9
  const int samples = 200;
  Eigen::MatrixXd x(samples, n);
  Eigen::MatrixXd u(samples, q);
  Eigen::VectorXd state = Eigen::VectorXd::Ones(n);
  for (int k = 0; k < samples; ++k) {
    for (int j = 0; j < q; ++j) {
      u(k, j) = normal(generator);
    }
    x.row(k) = state.transpose();
    state = a * state + b * u.row(k).transpose();
  }
  const DmdcModel model = fit_dmdc(x, u, 0.1);
  const double error_a = (model.state_matrix - a).norm() / a.norm();
  const double error_b = (model.input_matrix - b).norm() / b.norm();
  std::cout << "DMDc |A - A_true|/|A_true|: measured " << error_a << ", tolerance 1e-12\n";
  std::cout << "DMDc |B - B_true|/|B_true|: measured " << error_b << ", tolerance 1e-12\n";
  EXPECT_LT(error_a, 1e-12);
  EXPECT_LT(error_b, 1e-12);
  EXPECT_LT((model.simulate(x.row(0).transpose(), u) - x).norm() / x.norm(), 1e-10);
}

TEST(IdentifyDmd, BadInputIsRejected) {
  Eigen::MatrixXd data = waves(0.0, 0);
  data(3, 3) = std::nan("");
  EXPECT_THROW(fit_dmd(data, kDt, {}), std::invalid_argument);
  EXPECT_THROW(fit_dmdc(Eigen::MatrixXd::Ones(10, 3), Eigen::MatrixXd::Ones(9, 1), kDt),
               std::invalid_argument);
  EXPECT_THROW(fit_dmdc(Eigen::MatrixXd::Ones(4, 3), Eigen::MatrixXd::Ones(4, 2), kDt),
               std::invalid_argument);
}

// Forward-backward DMD at a rank beyond the data's (the clean waves have rank 4): the backward
// operator is near singular and the fit returns eigenvalues of order 1e21 and a NaN
// reconstruction. It must be reported as failed; the rank-4 fit of the same data must not.
TEST(IdentifyDmd, ForwardBackwardBeyondTheDataRankIsReportedAsFailed) {
  DmdOptions options;
  options.variant = DmdVariant::forward_backward;
  options.delays = 2;
  options.rank = 6;
  const DmdModel bad = fit_dmd(waves(0.0, 0), kDt, options);
  std::cout << "forward-backward DMD rank 6: |eigenvalues| "
            << bad.eigenvalues.cwiseAbs().transpose() << ", reconstruction error "
            << bad.reconstruction_error << ": " << bad.failure() << "\n";
  EXPECT_NE(bad.failure().find("not finite"), std::string::npos) << bad.failure();
  options.rank = 4;
  const DmdModel good = fit_dmd(waves(0.0, 0), kDt, options);
  EXPECT_EQ(good.failure(), "");
  // An eigenvalue that grows threefold over the record is unstable; one that holds is not.
  Eigen::VectorXcd growing(2);
  growing << std::complex<double>(std::pow(3.0, 1.0 / 99.0), 0.0), std::complex<double>(0.5, 0.0);
  EXPECT_NE(dmd_failure(growing, 0.01, 100).find("unstable"), std::string::npos);
  growing(0) = std::complex<double>(0.0, 1.0);
  EXPECT_EQ(dmd_failure(growing, 0.01, 100), "");
}

} // namespace
} // namespace sloshkit::identify
