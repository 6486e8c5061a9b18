// Sparse identification of nonlinear dynamics with control (SINDy / SINDYc).
//
// Model: x' = Xi^T theta(x, u), theta a library of candidate functions of the states x and inputs u
// (Brunton, Proctor and Kutz, PNAS 113 (2016) 3932; with control: IFAC-PapersOnLine 49 (2016) 710).
// Regression Theta Xi = X' with
//  - X' from given derivatives, finite differences or Savitzky-Golay, or
//  - the weak form: for test functions phi_k supported on windows [a_k, b_k],
//      int phi_k x' dt = -int phi_k' x dt,  so  (int phi_k theta dt) Xi = -(int phi_k' x dt),
//    with phi = ((t - a)(b - t))^p (Messenger and Bortz, J. Comput. Phys. 443 (2021) 110525),
//    which never differentiates the data.
// Optimizers on normalised columns (every library column and every target scaled to unit RMS, so a
// threshold is a fraction of the target's RMS explained by one term, whatever the units):
//  - STLSQ: least squares, zero the coefficients below the threshold, refit the rest, repeat;
//  - SR3: min 1/2n |y - Theta xi|^2 + lambda |w|_0 + 1/(2 nu) |xi - w|^2 by alternating a ridge
//    solve for xi and hard thresholding of w (Zheng et al., IEEE Access 7 (2019) 1404; Champion et
//    al., IEEE Access 8 (2020) 169259); the threshold on w is `threshold`, and the model is
//    refitted by least squares on the support of w.
// The threshold may be chosen by K-fold cross-validation over contiguous blocks, and the threshold
// path (the model fitted on all rows at every threshold of a grid) shows which terms each
// threshold drops; bagging ensembles
// (bootstrap resamples of the rows) give each term's inclusion probability and median coefficients
// (Fasel et al., Proc. R. Soc. A 478 (2022) 20210904).
#pragma once

#include "sloshkit/identify/differentiation.hpp"

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

namespace sloshkit::identify {

struct CustomTerm {
  std::string name;
  // Evaluated on the variable vector (states then inputs).
  std::function<double(const Eigen::VectorXd& variables)> function;
};

// A user term from text: factors joined by '*', each `v`, `v^n` (integer n >= 1), `sin(v)`,
// `cos(v)`, `abs(v)` or `sign(v)`, v a state or input name; e.g. "omega*gamma_dot", "abs(v)*v".
// Throws std::invalid_argument naming the unknown variable or the malformed factor.
CustomTerm parse_custom_term(const std::string& text, const std::vector<std::string>& variables);

struct FeatureLibrary {
  int polynomial_degree = 2;    // all monomials of states and inputs up to this total degree
  bool include_constant = true; // the degree-0 monomial
  int fourier_harmonics = 0;    // sin(k v), cos(k v), k = 1..n, for every variable v
  std::vector<CustomTerm> custom_terms;
};

// Feature names, e.g. "1", "x", "x y", "x^2", "sin(2 u)"; variables = states then inputs.
std::vector<std::string> feature_names(const FeatureLibrary& library,
                                       const std::vector<std::string>& variables);
// theta for every row (sample) of `variables`.
Eigen::MatrixXd evaluate_features(const FeatureLibrary& library, const Eigen::MatrixXd& variables);

struct SindyHistory {
  Eigen::VectorXd time;              // uniform step
  Eigen::MatrixXd states;            // samples x states
  Eigen::MatrixXd inputs;            // samples x inputs (0 columns: no control)
  Eigen::MatrixXd state_derivatives; // optional exact derivatives (empty: computed)
};

enum class SindyOptimizer { stlsq, sr3 };

struct SindyOptions {
  std::vector<std::string> state_names;
  std::vector<std::string> input_names;
  FeatureLibrary library;
  DerivativeOptions derivative; // used when a history has no state_derivatives
  bool weak_form = false;
  int weak_window_samples = 101; // samples per test-function window (odd)
  int weak_power = 4;            // p in phi = ((t - a)(b - t))^p
  SindyOptimizer optimizer = SindyOptimizer::stlsq;
  double threshold = 0.05; // on normalised coefficients
  double ridge = 0.0;      // STLSQ ridge on normalised coefficients
  double sr3_nu = 1.0;
  int max_iterations = 100;
  bool normalize = true;
  int cross_validation_folds = 0;    // 0: use `threshold`; >= 2: choose it from `cv_thresholds`
  std::vector<double> cv_thresholds; // empty: 25 values from 1e-4 to 1, log-spaced
  int ensemble_models = 0;           // 0: no bagging
  bool threshold_path = false;       // also fit every threshold of the grid (SindyModel::path)
  unsigned seed = 12345;             // bootstrap seed (results are reproducible)
};

struct SindyModel {
  std::vector<std::string> state_names;
  std::vector<std::string> input_names;
  std::vector<std::string> feature_names;
  FeatureLibrary library;
  Eigen::MatrixXd coefficients;          // features x states
  Eigen::MatrixXd inclusion_probability; // features x states, ensembles only
  double threshold = 0.0;                // the threshold used (chosen by CV if requested)
  std::vector<double> cv_thresholds;
  std::vector<double> cv_errors; // mean normalised validation MSE per threshold
  // With options.threshold_path: the grid (cv_thresholds when cross-validated, else the default
  // grid and `threshold`, ascending) and the coefficients (features x states) fitted at each.
  std::vector<double> path_thresholds;
  std::vector<Eigen::MatrixXd> path_coefficients;

  // "x' = -10.000 x + 10.000 y", one line per state.
  std::string equations(int precision = 3) const;
  Eigen::VectorXd derivative(const Eigen::VectorXd& state, const Eigen::VectorXd& input) const;
  // RK4 on the sample times, inputs interpolated linearly between samples.
  Eigen::MatrixXd simulate(const Eigen::VectorXd& initial_state, const Eigen::VectorXd& time,
                           const Eigen::MatrixXd& inputs) const;
};

SindyModel fit_sindy(const std::vector<SindyHistory>& histories, const SindyOptions& options);

} // namespace sloshkit::identify
