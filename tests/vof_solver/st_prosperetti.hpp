#pragma once
// Prosperetti's initial-value solution for a small-amplitude capillary wave between two viscous
// fluids of equal kinematic viscosity nu (Prosperetti 1981, Phys. Fluids 24:1217, eq. 21-23; the
// form used by Gerris test/capwave and Basilisk src/test/capwave.c, docs/benchmarks.md 3.b):
//
//   a(t)/a0 = 4 (1-4b) nu^2 k^4 / (8 (1-4b) nu^2 k^4 + w0^2) erfc(sqrt(nu k^2 t))
//           + sum_i z_i / Z_i  w0^2 / (z_i^2 - nu k^2)  exp((z_i^2 - nu k^2) t) erfc(z_i sqrt t),
//
// b = rho1 rho2 / (rho1 + rho2)^2, w0^2 = sigma k^3 / (rho1 + rho2), Z_i = prod_{j != i}(z_j -
// z_i), z_i the four roots of
//   z^4 - 4 b sqrt(k^2 nu) z^3 + 2 (1 - 6b) k^2 nu z^2 + 4 (1 - 3b) (k^2 nu)^{3/2} z
//       + (1 - 4b) nu^2 k^4 + w0^2 = 0.
// exp(z^2 t) erfc(z sqrt t) is evaluated as the scaled complementary error function
// erfcx(w) = exp(w^2) erfc(w) = (2/sqrt(pi)) int_0^inf exp(-2 w s - s^2) ds (Re w >= 0, by
// composite Simpson quadrature; erfcx(w) = 2 exp(w^2) - erfcx(-w) otherwise), which stays finite
// where exp and erfc separately overflow.

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <complex>

namespace sloshkit::vof::test {

/// exp(w^2) erfc(w) for complex w (accurate to ~1e-9 relative for |w| <= 10).
inline std::complex<double> scaled_erfc(std::complex<double> w) {
  const double pi = 3.14159265358979323846;
  if (w.real() < 0.0) {
    return 2.0 * std::exp(w * w) - scaled_erfc(-w);
  }
  // The integrand is below exp(-s^2) <= 1e-19 beyond s = 6.6.
  constexpr int intervals = 4000; // even
  constexpr double upper = 6.6;
  const double ds = upper / intervals;
  std::complex<double> sum = 0.0;
  for (int n = 0; n <= intervals; ++n) {
    const double s = n * ds;
    const double weight = (n == 0 || n == intervals) ? 1.0 : (n % 2 == 1 ? 4.0 : 2.0);
    sum += weight * std::exp(-2.0 * w * s - s * s);
  }
  return 2.0 / std::sqrt(pi) * sum * ds / 3.0;
}

/// a(t)/a0 of Prosperetti's solution for wavenumber k, equal kinematic viscosity nu, densities
/// rho1 and rho2 and surface tension sigma (SI).
class ProsperettiWave {
 public:
  ProsperettiWave(double wavenumber, double kinematic_viscosity, double rho1, double rho2,
                  double sigma)
      : k2nu_(wavenumber * wavenumber * kinematic_viscosity),
        beta_(rho1 * rho2 / ((rho1 + rho2) * (rho1 + rho2))),
        omega0_squared_(sigma * wavenumber * wavenumber * wavenumber / (rho1 + rho2)) {
    // Roots of the monic quartic z^4 + c3 z^3 + c2 z^2 + c1 z + c0 as the eigenvalues of its
    // companion matrix.
    const double c3 = -4.0 * beta_ * std::sqrt(k2nu_);
    const double c2 = 2.0 * (1.0 - 6.0 * beta_) * k2nu_;
    const double c1 = 4.0 * (1.0 - 3.0 * beta_) * std::pow(k2nu_, 1.5);
    const double c0 = (1.0 - 4.0 * beta_) * k2nu_ * k2nu_ + omega0_squared_;
    Eigen::Matrix4d companion = Eigen::Matrix4d::Zero();
    companion(1, 0) = companion(2, 1) = companion(3, 2) = 1.0;
    companion(0, 3) = -c0;
    companion(1, 3) = -c1;
    companion(2, 3) = -c2;
    companion(3, 3) = -c3;
    const Eigen::EigenSolver<Eigen::Matrix4d> solver(companion);
    for (int i = 0; i < 4; ++i) {
      roots_[static_cast<std::size_t>(i)] = solver.eigenvalues()[i];
    }
  }

  double omega0() const { return std::sqrt(omega0_squared_); }

  /// a(t) / a0.
  double amplitude(double t) const {
    const double one_minus_4beta = 1.0 - 4.0 * beta_;
    double a = 4.0 * one_minus_4beta * k2nu_ * k2nu_ /
               (8.0 * one_minus_4beta * k2nu_ * k2nu_ + omega0_squared_) *
               std::erfc(std::sqrt(k2nu_ * t));
    std::complex<double> sum = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const std::complex<double> z = roots_[i];
      std::complex<double> product = 1.0;
      for (std::size_t j = 0; j < 4; ++j) {
        if (j != i) {
          product *= roots_[j] - z;
        }
      }
      // exp((z^2 - nu k^2) t) erfc(z sqrt t) = exp(-nu k^2 t) erfcx(z sqrt t)
      sum += z / product * omega0_squared_ / (z * z - k2nu_) * std::exp(-k2nu_ * t) *
             scaled_erfc(z * std::sqrt(t));
    }
    return a + sum.real();
  }

 private:
  double k2nu_;
  double beta_;
  double omega0_squared_;
  std::array<std::complex<double>, 4> roots_{};
};

} // namespace sloshkit::vof::test
