// Numerical derivatives of sampled signals, column by column (rows are samples, uniform step dt).
//
// - finite differences: central differences of order 2 or 4, one-sided at the ends;
// - Savitzky-Golay: least-squares polynomial of `order` over 2*half_window+1 samples,
// differentiated
//   (Savitzky and Golay, Anal. Chem. 36 (1964) 1627); also gives the smoothed signal (derivative
//   0);
// For noisy data the weak form of SINDy (sindy.hpp) avoids differentiating at all.
#pragma once

#include <Eigen/Dense>

namespace sloshkit::identify {

enum class DerivativeMethod { finite_difference, savitzky_golay };

struct DerivativeOptions {
  DerivativeMethod method = DerivativeMethod::finite_difference;
  int finite_difference_order = 2; // 2 or 4
  int half_window = 10;            // Savitzky-Golay: window of 2*half_window+1 samples
  int polynomial_order = 3;        // Savitzky-Golay polynomial order
};

// Derivative of every column of `signal`.
Eigen::MatrixXd differentiate(const Eigen::MatrixXd& signal, double dt,
                              const DerivativeOptions& options);

// Savitzky-Golay estimate of the `derivative`-th derivative (0 = smoothed signal) of one signal;
// near the ends the window is shifted inward (same polynomial order).
Eigen::VectorXd savitzky_golay(const Eigen::VectorXd& signal, double dt, int half_window,
                               int polynomial_order, int derivative);

} // namespace sloshkit::identify
