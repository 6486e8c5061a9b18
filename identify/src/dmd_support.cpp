// Eigenvalue conversions and the truncated-SVD least squares of the DMD models (dmd_support.hpp).
#include "dmd_support.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>

namespace sloshkit::identify::detail {

Eigen::VectorXcd continuous_eigenvalues(const Eigen::VectorXcd& discrete, double dt) {
  Eigen::VectorXcd s(discrete.size());
  for (Eigen::Index i = 0; i < discrete.size(); ++i) {
    s(i) = std::log(discrete(i)) / dt;
  }
  return s;
}

Eigen::VectorXd frequencies_hz(const Eigen::VectorXcd& discrete, double dt) {
  const Eigen::VectorXcd s = continuous_eigenvalues(discrete, dt);
  Eigen::VectorXd f(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    f(i) = std::abs(s(i).imag()) / (2.0 * M_PI);
  }
  return f;
}

Eigen::VectorXd damping_ratios(const Eigen::VectorXcd& discrete, double dt) {
  const Eigen::VectorXcd s = continuous_eigenvalues(discrete, dt);
  Eigen::VectorXd zeta(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    zeta(i) = std::abs(s(i)) > 0.0 ? -s(i).real() / std::abs(s(i)) : 0.0;
  }
  return zeta;
}

std::vector<Eigen::Index> frequency_order(const Eigen::VectorXcd& discrete) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(discrete.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    const double fa = std::abs(std::arg(discrete(a)));
    const double fb = std::abs(std::arg(discrete(b)));
    if (std::abs(fa - fb) > 1e-12) {
      return fa < fb;
    }
    return discrete(a).imag() < discrete(b).imag();
  });
  return order;
}

int numerical_rank(const Eigen::VectorXd& singular_values, Eigen::Index rows, Eigen::Index cols) {
  if (singular_values.size() == 0) {
    return 0;
  }
  const double floor = singular_values(0) * static_cast<double>(std::max(rows, cols)) *
                       std::numeric_limits<double>::epsilon();
  return static_cast<int>((singular_values.array() > floor).count());
}

Eigen::MatrixXd truncated_least_squares(const Eigen::BDCSVD<Eigen::MatrixXd>& svd,
                                        const Eigen::MatrixXd& targets, int rank) {
  return targets * svd.matrixV().leftCols(rank) *
         svd.singularValues().head(rank).cwiseInverse().asDiagonal() *
         svd.matrixU().leftCols(rank).transpose();
}

} // namespace sloshkit::identify::detail
