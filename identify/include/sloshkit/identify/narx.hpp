// Polynomial NARX (nonlinear autoregressive model with exogenous inputs) by sparse regression,
// for several outputs at once (e.g. Gamma_s about x, y, z) driven by several inputs (Omega and
// Omega' about x, y, z):
//   y_c,k = sum_{i=1..n_y} sum_d a_c,d,i y_d,k-i + sum_{i=0..n_u-1} sum_j b_c,j,i phi_j(u_k-i)
// with phi_j the monomials of the inputs up to `input_degree` (sindy.hpp's polynomial library
// without the constant): at degree 2 the products Omega_i Omega_j of the centrifugal load
// Omega x (Omega x r) and Omega'_i Omega_j come in beside the linear Euler (Omega' x r) and rate
// terms. The outputs enter linearly, so the model is a linear filter of nonlinear input features
// (its stability is that of the output recursion alone).
// Fit: the one-step regression of every measured y_c,k on its regressors over all histories
// (Billings, "Nonlinear System Identification: NARMAX Methods", Wiley 2013, ch. 3), each column
// scaled to unit RMS, sparsified by STLSQ (sindy.hpp; a threshold is a fraction of the target's
// RMS explained by one term), refitted by least squares on the kept terms. Columns that are zero
// in every training history (an axis no manoeuvre moved) are left out. Scored in free run: the
// model is iterated on its own past outputs from rest with the measured inputs only.
// Stability: the spectral radius of the companion matrix of the output recursion; a model with
// radius >= 1 grows without bound in free run and is reported unstable.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshkit::identify {

struct NarxHistory {
  Eigen::MatrixXd outputs; // samples x outputs
  Eigen::MatrixXd inputs;  // samples x inputs
};

struct NarxOptions {
  std::vector<std::string> output_names;
  std::vector<std::string> input_names;
  int output_lags = 2; // n_y >= 1
  // n_u >= 1: u_k ... u_k-n_u+1. One by default: with Omega and Omega' both among the inputs,
  // their lags are nearly dependent (Omega_k - Omega_k-1 = dt (Omega'_k + Omega'_k-1) / 2 +
  // O(dt^3)), and least squares puts large cancelling coefficients on that direction, which the
  // free run amplifies by the recursion's static gain (about 1 / (K dt^2) = 2800 for the SPICEsat
  // mode at dt = 0.01 s): with three lags the free-run NRMSE of narx_test's system was 2.4, with
  // one 0.009.
  int input_lags = 1;
  int input_degree = 2; // monomials of the inputs up to this degree
  double threshold = 1e-6;
  double ridge = 0.0;
  int max_iterations = 50;
};

struct NarxModel {
  std::vector<std::string> output_names;
  std::vector<std::string> input_names;
  int output_lags = 2;
  int input_lags = 1;
  int input_degree = 2;
  std::vector<std::string> regressor_names; // e.g. "gamma_s_x[k-1]", "omega_x omega_y[k-2]"
  Eigen::MatrixXd coefficients;             // regressors x outputs
  double spectral_radius = 0.0;             // of the output recursion's companion matrix
  bool stable() const { return spectral_radius < 1.0; }
  // Number of nonzero coefficients.
  Eigen::Index terms() const;
  // Free run from rest (the outputs before the first sample are zero): samples x outputs.
  Eigen::MatrixXd simulate(const Eigen::MatrixXd& inputs) const;
  // One step of the recursion, for a caller that receives the inputs one sample at a time: y_k
  // from the past outputs (output_lags x outputs, row i - 1 holding y_k-i) and the recent inputs
  // (input_lags x inputs, row i holding u_k-i), rows before the start zero. Throws
  // std::invalid_argument for other sizes.
  Eigen::RowVectorXd predict(const Eigen::MatrixXd& past_outputs,
                             const Eigen::MatrixXd& recent_inputs) const;
};

// The regressor names of a model (their order is that of NarxModel::coefficients' rows).
std::vector<std::string> narx_regressor_names(const std::vector<std::string>& output_names,
                                              const std::vector<std::string>& input_names,
                                              int output_lags, int input_lags, int input_degree);

// Spectral radius of the companion matrix of the output recursion y_k = sum_i A_i y_k-i, the A_i
// the first output_lags x outputs rows of `coefficients`.
double narx_spectral_radius(const Eigen::MatrixXd& coefficients, int output_lags);

// Throws std::invalid_argument for mismatched sizes, non-finite data or too few samples.
NarxModel fit_narx(const std::vector<NarxHistory>& histories, const NarxOptions& options);

} // namespace sloshkit::identify
