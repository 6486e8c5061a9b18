// Polynomial NARX by sparse regression (narx.hpp).
#include "sloshkit/identify/narx.hpp"

#include "narx_regressors.hpp"
#include "sloshkit/identify/sindy.hpp"
#include "sparse_regression.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

FeatureLibrary input_library(int degree) {
  FeatureLibrary library;
  library.polynomial_degree = degree;
  library.include_constant = false;
  return library;
}

double rms(const Eigen::VectorXd& v) {
  return std::sqrt(v.squaredNorm() / std::max<Eigen::Index>(v.size(), 1));
}

} // namespace

Eigen::Index NarxModel::terms() const {
  return (coefficients.array() != 0.0).count();
}

Eigen::MatrixXd NarxModel::simulate(const Eigen::MatrixXd& inputs) const {
  const Eigen::MatrixXd features = evaluate_features(input_library(input_degree), inputs);
  const auto outputs = static_cast<Eigen::Index>(output_names.size());
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(inputs.rows(), outputs);
  Eigen::RowVectorXd row(coefficients.rows());
  for (Eigen::Index k = 0; k < inputs.rows(); ++k) {
    detail::fill_narx_row(y, features, k, output_lags, input_lags, row);
    y.row(k) = row * coefficients;
  }
  return y;
}

Eigen::RowVectorXd NarxModel::predict(const Eigen::MatrixXd& past_outputs,
                                      const Eigen::MatrixXd& recent_inputs) const {
  const auto outputs = static_cast<Eigen::Index>(output_names.size());
  const auto inputs = static_cast<Eigen::Index>(input_names.size());
  if (past_outputs.rows() != output_lags || past_outputs.cols() != outputs ||
      recent_inputs.rows() != input_lags || recent_inputs.cols() != inputs) {
    throw std::invalid_argument(
        "NARX prediction: past outputs " + std::to_string(past_outputs.rows()) + " x " +
        std::to_string(past_outputs.cols()) + " and recent inputs " +
        std::to_string(recent_inputs.rows()) + " x " + std::to_string(recent_inputs.cols()) +
        "; expected " + std::to_string(output_lags) + " x " + std::to_string(outputs) + " and " +
        std::to_string(input_lags) + " x " + std::to_string(inputs));
  }
  const Eigen::MatrixXd features = evaluate_features(input_library(input_degree), recent_inputs);
  Eigen::RowVectorXd row(coefficients.rows());
  detail::fill_narx_window_row(past_outputs, features, output_lags, input_lags, row);
  return row * coefficients;
}

std::vector<std::string> narx_regressor_names(const std::vector<std::string>& output_names,
                                              const std::vector<std::string>& input_names,
                                              int output_lags, int input_lags, int input_degree) {
  std::vector<std::string> names;
  for (int i = 1; i <= output_lags; ++i) {
    for (const std::string& name : output_names) {
      names.push_back(name + "[k-" + std::to_string(i) + "]");
    }
  }
  const std::vector<std::string> features = feature_names(input_library(input_degree), input_names);
  for (int i = 0; i < input_lags; ++i) {
    for (const std::string& name : features) {
      names.push_back(name + (i == 0 ? "[k]" : "[k-" + std::to_string(i) + "]"));
    }
  }
  return names;
}

double narx_spectral_radius(const Eigen::MatrixXd& coefficients, int output_lags) {
  // Companion matrix: first block row [A_1 ... A_ny], identity below.
  const Eigen::Index n_out = coefficients.cols();
  const Eigen::Index n_state = output_lags * n_out;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n_state, n_state);
  companion.topRows(n_out) = coefficients.topRows(n_state).transpose();
  if (n_state > n_out) {
    companion.bottomLeftCorner(n_state - n_out, n_state - n_out).setIdentity();
  }
  return companion.eigenvalues().cwiseAbs().maxCoeff();
}

NarxModel fit_narx(const std::vector<NarxHistory>& histories, const NarxOptions& options) {
  if (histories.empty()) {
    throw std::invalid_argument("NARX fit: no training history");
  }
  if (options.output_lags < 1 || options.input_lags < 1 || options.input_degree < 1) {
    throw std::invalid_argument("NARX fit: output_lags, input_lags and input_degree must be >= 1");
  }
  const auto n_out = static_cast<Eigen::Index>(options.output_names.size());
  const auto n_in = static_cast<Eigen::Index>(options.input_names.size());
  const FeatureLibrary library = input_library(options.input_degree);
  const std::vector<std::string> features = feature_names(library, options.input_names);
  const auto n_features = static_cast<Eigen::Index>(features.size());
  const Eigen::Index n_regressors = options.output_lags * n_out + options.input_lags * n_features;

  NarxModel model;
  model.output_names = options.output_names;
  model.input_names = options.input_names;
  model.output_lags = options.output_lags;
  model.input_lags = options.input_lags;
  model.input_degree = options.input_degree;
  model.regressor_names =
      narx_regressor_names(options.output_names, options.input_names, options.output_lags,
                           options.input_lags, options.input_degree);

  // The regression over every sample of every history; a history starts at rest, so the lags
  // before its first sample are zero.
  Eigen::Index rows = 0;
  for (const NarxHistory& h : histories) {
    if (h.outputs.cols() != n_out || h.inputs.cols() != n_in ||
        h.outputs.rows() != h.inputs.rows()) {
      throw std::invalid_argument("NARX fit: a history has " + std::to_string(h.outputs.cols()) +
                                  " outputs and " + std::to_string(h.inputs.cols()) +
                                  " inputs over " + std::to_string(h.outputs.rows()) + " and " +
                                  std::to_string(h.inputs.rows()) + " samples; expected " +
                                  std::to_string(n_out) + " and " + std::to_string(n_in));
    }
    if (!h.outputs.allFinite() || !h.inputs.allFinite()) {
      throw std::invalid_argument("NARX fit: a history holds NaN or infinite values");
    }
    rows += h.outputs.rows();
  }
  if (rows < 2 * n_regressors) {
    throw std::invalid_argument("NARX fit: " + std::to_string(rows) + " samples for " +
                                std::to_string(n_regressors) +
                                " regressors; need at least twice as many samples");
  }
  Eigen::MatrixXd theta(rows, n_regressors);
  Eigen::MatrixXd target(rows, n_out);
  Eigen::Index row = 0;
  for (const NarxHistory& h : histories) {
    const Eigen::MatrixXd f = evaluate_features(library, h.inputs);
    for (Eigen::Index k = 0; k < h.outputs.rows(); ++k, ++row) {
      detail::fill_narx_row(h.outputs, f, k, options.output_lags, options.input_lags,
                            theta.row(row));
      target.row(row) = h.outputs.row(k);
    }
  }

  // Unit-RMS columns; a column that is zero throughout carries no information and is left out.
  std::vector<Eigen::Index> kept;
  Eigen::VectorXd scale(n_regressors);
  for (Eigen::Index j = 0; j < n_regressors; ++j) {
    scale(j) = rms(theta.col(j));
    if (scale(j) > 0.0) {
      kept.push_back(j);
    }
  }
  Eigen::MatrixXd reduced(rows, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t j = 0; j < kept.size(); ++j) {
    reduced.col(static_cast<Eigen::Index>(j)) = theta.col(kept[j]) / scale(kept[j]);
  }
  model.coefficients = Eigen::MatrixXd::Zero(n_regressors, n_out);
  for (Eigen::Index c = 0; c < n_out; ++c) {
    const double target_scale = rms(target.col(c));
    if (target_scale == 0.0 || kept.empty()) {
      continue; // an output that never moved: the zero model
    }
    const Eigen::VectorXd xi =
        detail::stlsq(reduced, target.col(c) / target_scale, options.threshold, options.ridge,
                      options.max_iterations);
    for (std::size_t j = 0; j < kept.size(); ++j) {
      model.coefficients(kept[j], c) =
          xi(static_cast<Eigen::Index>(j)) * target_scale / scale(kept[j]);
    }
  }

  model.spectral_radius = narx_spectral_radius(model.coefficients, options.output_lags);
  return model;
}

} // namespace sloshkit::identify
