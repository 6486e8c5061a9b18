// Finite differences and Savitzky-Golay differentiation.
// Equations and references in differentiation.hpp.
#include "sloshkit/identify/differentiation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::identify {
namespace {

Eigen::VectorXd finite_difference(const Eigen::VectorXd& f, double dt, int order) {
  const Eigen::Index n = f.size();
  Eigen::VectorXd d(n);
  if (order == 2) {
    if (n < 3) {
      throw std::invalid_argument("second-order finite differences need at least 3 samples");
    }
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
      d(i) = (f(i + 1) - f(i - 1)) / (2.0 * dt);
    }
    d(0) = (-3.0 * f(0) + 4.0 * f(1) - f(2)) / (2.0 * dt);
    d(n - 1) = (3.0 * f(n - 1) - 4.0 * f(n - 2) + f(n - 3)) / (2.0 * dt);
    return d;
  }
  if (order != 4) {
    throw std::invalid_argument("finite_difference_order must be 2 or 4, got " +
                                std::to_string(order));
  }
  if (n < 5) {
    throw std::invalid_argument("fourth-order finite differences need at least 5 samples");
  }
  for (Eigen::Index i = 2; i + 2 < n; ++i) {
    d(i) = (f(i - 2) - 8.0 * f(i - 1) + 8.0 * f(i + 1) - f(i + 2)) / (12.0 * dt);
  }
  // Fourth-order one-sided stencils at the two samples nearest each end.
  d(0) = (-25.0 * f(0) + 48.0 * f(1) - 36.0 * f(2) + 16.0 * f(3) - 3.0 * f(4)) / (12.0 * dt);
  d(1) = (-3.0 * f(0) - 10.0 * f(1) + 18.0 * f(2) - 6.0 * f(3) + f(4)) / (12.0 * dt);
  d(n - 1) =
      -(-25.0 * f(n - 1) + 48.0 * f(n - 2) - 36.0 * f(n - 3) + 16.0 * f(n - 4) - 3.0 * f(n - 5)) /
      (12.0 * dt);
  d(n - 2) = -(-3.0 * f(n - 1) - 10.0 * f(n - 2) + 18.0 * f(n - 3) - 6.0 * f(n - 4) + f(n - 5)) /
             (12.0 * dt);
  return d;
}

// Weights w such that sum_j w_j f(c + j) estimates the derivative at offset `at` (samples) of the
// least-squares polynomial through samples j = lo..hi.
Eigen::VectorXd savitzky_golay_weights(int lo, int hi, int order, int derivative, double at,
                                       double dt) {
  const int count = hi - lo + 1;
  Eigen::MatrixXd vandermonde(count, order + 1);
  for (int j = 0; j < count; ++j) {
    double power = 1.0;
    for (int p = 0; p <= order; ++p) {
      vandermonde(j, p) = power;
      power *= static_cast<double>(lo + j);
    }
  }
  // Row of d^k/ds^k of the monomials at s = at.
  Eigen::VectorXd evaluate = Eigen::VectorXd::Zero(order + 1);
  for (int p = derivative; p <= order; ++p) {
    double factor = 1.0;
    for (int q = 0; q < derivative; ++q) {
      factor *= static_cast<double>(p - q);
    }
    evaluate(p) = factor * std::pow(at, p - derivative);
  }
  // Least-squares coefficients c = pinv(V) f, so the estimate is evaluate^T pinv(V) f.
  const Eigen::MatrixXd pseudo_inverse =
      vandermonde.completeOrthogonalDecomposition().pseudoInverse();
  return (evaluate.transpose() * pseudo_inverse).transpose() / std::pow(dt, derivative);
}

} // namespace

Eigen::VectorXd savitzky_golay(const Eigen::VectorXd& signal, double dt, int half_window,
                               int polynomial_order, int derivative) {
  const auto n = static_cast<int>(signal.size());
  const int width = 2 * half_window + 1;
  if (half_window < 1 || polynomial_order < derivative || polynomial_order >= width) {
    throw std::invalid_argument("Savitzky-Golay needs half_window >= 1 and derivative <= order < "
                                "2*half_window+1; got half_window " +
                                std::to_string(half_window) + ", order " +
                                std::to_string(polynomial_order));
  }
  if (n < width) {
    throw std::invalid_argument("Savitzky-Golay with a window of " + std::to_string(width) +
                                " samples needs at least that many samples, got " +
                                std::to_string(n));
  }
  Eigen::VectorXd out(n);
  const Eigen::VectorXd centre =
      savitzky_golay_weights(-half_window, half_window, polynomial_order, derivative, 0.0, dt);
  for (int i = half_window; i + half_window < n; ++i) {
    out(i) = centre.dot(signal.segment(i - half_window, width));
  }
  for (int i = 0; i < half_window; ++i) {
    const Eigen::VectorXd head = savitzky_golay_weights(0, width - 1, polynomial_order, derivative,
                                                        static_cast<double>(i), dt);
    out(i) = head.dot(signal.head(width));
    const Eigen::VectorXd tail = savitzky_golay_weights(-(width - 1), 0, polynomial_order,
                                                        derivative, -static_cast<double>(i), dt);
    out(n - 1 - i) = tail.dot(signal.tail(width));
  }
  return out;
}

Eigen::MatrixXd differentiate(const Eigen::MatrixXd& signal, double dt,
                              const DerivativeOptions& options) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument("differentiation needs a time step dt > 0");
  }
  Eigen::MatrixXd out(signal.rows(), signal.cols());
  for (Eigen::Index j = 0; j < signal.cols(); ++j) {
    const Eigen::VectorXd f = signal.col(j);
    switch (options.method) {
    case DerivativeMethod::finite_difference:
      out.col(j) = finite_difference(f, dt, options.finite_difference_order);
      break;
    case DerivativeMethod::savitzky_golay:
      out.col(j) = savitzky_golay(f, dt, options.half_window, options.polynomial_order, 1);
      break;
    }
  }
  return out;
}

} // namespace sloshkit::identify
