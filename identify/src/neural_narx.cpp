// Neural NARX: standardisation, free run, one-step loss and its L-BFGS fit (neural_narx.hpp).
#include "sloshkit/identify/neural_narx.hpp"

#include "lbfgs.hpp"
#include "narx_regressors.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

// Mean and standard deviation of the regressor r[k] of every sample: those of its output and input
// columns, repeated for each lag.
void regressor_statistics(const NeuralNarxModel& m, Eigen::RowVectorXd& mean,
                          Eigen::RowVectorXd& scale) {
  const Eigen::Index n_out = m.output_mean.size();
  const Eigen::Index n_in = m.input_mean.size();
  mean.resize(m.output_lags * n_out + m.input_lags * n_in);
  scale.resize(mean.size());
  Eigen::Index j = 0;
  for (int i = 0; i < m.output_lags; ++i, j += n_out) {
    mean.segment(j, n_out) = m.output_mean.transpose();
    scale.segment(j, n_out) = m.output_scale.transpose();
  }
  for (int i = 0; i < m.input_lags; ++i, j += n_in) {
    mean.segment(j, n_in) = m.input_mean.transpose();
    scale.segment(j, n_in) = m.input_scale.transpose();
  }
}

// The standardised regressors z[k] (rows) and targets of every sample of `histories`.
struct OneStepData {
  Eigen::MatrixXd z;
  Eigen::MatrixXd target;
};

OneStepData one_step_data(const NeuralNarxModel& m, const std::vector<NarxHistory>& histories) {
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd scale;
  regressor_statistics(m, mean, scale);
  Eigen::Index rows = 0;
  for (const NarxHistory& h : histories) {
    rows += h.outputs.rows();
  }
  OneStepData data{Eigen::MatrixXd(rows, mean.size()), Eigen::MatrixXd(rows, m.output_mean.size())};
  Eigen::Index row = 0;
  for (const NarxHistory& h : histories) {
    for (Eigen::Index k = 0; k < h.outputs.rows(); ++k, ++row) {
      detail::fill_narx_row(h.outputs, h.inputs, k, m.output_lags, m.input_lags, data.z.row(row));
      data.target.row(row) =
          (h.outputs.row(k) - m.output_mean.transpose()).cwiseQuotient(m.output_scale.transpose());
    }
  }
  data.z = ((data.z.rowwise() - mean).array().rowwise() / scale.array()).matrix();
  return data;
}

// J and its gradient (neural_narx.hpp) by back-propagation. Every product is coefficient-based
// (lazyProduct), never Eigen's blocked and possibly threaded matrix product, so the sums run in one
// fixed order.
double loss_and_gradient(const NeuralNarxModel& m, const OneStepData& data, double weight_decay,
                         Eigen::VectorXd* gradient) {
  const double n =
      static_cast<double>(data.z.rows() * data.target.cols()) * m.residual_scale * m.residual_scale;
  const Eigen::MatrixXd hidden =
      (data.z.lazyProduct(m.hidden_weights.transpose()).rowwise() + m.hidden_bias.transpose())
          .array()
          .tanh()
          .matrix();
  Eigen::MatrixXd residual =
      (hidden.lazyProduct(m.output_weights.transpose()).rowwise() + m.output_bias.transpose()) -
      data.target;
  if (m.linear_skip) {
    residual += data.z.lazyProduct(m.skip_weights.transpose());
  }
  const double value =
      residual.squaredNorm() / (2.0 * n) +
      0.5 * weight_decay * (m.hidden_weights.squaredNorm() + m.output_weights.squaredNorm());
  if (gradient == nullptr) {
    return value;
  }
  const Eigen::MatrixXd d_output = residual / n; // dJ/d(network output), samples x outputs
  // tanh' = 1 - tanh^2.
  const Eigen::MatrixXd d_pre =
      (d_output.lazyProduct(m.output_weights).array() * (1.0 - hidden.array().square()))
          .matrix(); // dJ/d(W1 z + b1), samples x hidden
  NeuralNarxModel g = m;
  g.hidden_weights = d_pre.transpose().lazyProduct(data.z) + weight_decay * m.hidden_weights;
  g.hidden_bias = d_pre.colwise().sum().transpose();
  g.output_weights = d_output.transpose().lazyProduct(hidden) + weight_decay * m.output_weights;
  g.output_bias = d_output.colwise().sum().transpose();
  if (m.linear_skip) {
    g.skip_weights = d_output.transpose().lazyProduct(data.z);
  }
  *gradient = g.parameters();
  return value;
}

// A double uniform in [-1, 1) from the top 53 bits of one draw (the standard fixes mt19937_64's
// sequence; its distributions are left to each library).
double uniform_symmetric(std::mt19937_64& generator) {
  return 2.0 * static_cast<double>(generator() >> 11) * 0x1.0p-53 - 1.0;
}

// Mean squared standardised free-run error of `m` over the validation part (from sample
// `validation_start[h]`) of each whole history; infinity for a run that is not finite.
double validation_error(const NeuralNarxModel& m, const std::vector<NarxHistory>& histories,
                        const std::vector<Eigen::Index>& validation_start) {
  double sum = 0.0;
  double count = 0.0;
  for (std::size_t h = 0; h < histories.size(); ++h) {
    const Eigen::Index start = validation_start[h];
    const Eigen::Index tail = histories[h].outputs.rows() - start;
    const Eigen::MatrixXd run = m.simulate(histories[h].inputs);
    const Eigen::MatrixXd error = (run - histories[h].outputs).bottomRows(tail).array().rowwise() /
                                  m.output_scale.transpose().array();
    sum += error.squaredNorm();
    count += static_cast<double>(error.size());
  }
  return std::isfinite(sum) ? sum / count : std::numeric_limits<double>::infinity();
}

void check_options(const NeuralNarxOptions& o) {
  if (o.output_names.empty() || o.input_names.empty()) {
    throw std::invalid_argument("neural NARX fit: no output or no input names");
  }
  if (o.output_lags < 1 || o.input_lags < 1 || o.hidden_units < 1) {
    throw std::invalid_argument(
        "neural NARX fit: output_lags, input_lags and hidden_units must be >= 1");
  }
  if (!(o.weight_decay >= 0.0) || !std::isfinite(o.weight_decay)) {
    throw std::invalid_argument("neural NARX fit: weight_decay must be finite and >= 0");
  }
  if (!(o.validation_fraction > 0.0 && o.validation_fraction <= 0.5)) {
    throw std::invalid_argument("neural NARX fit: validation_fraction must be in (0, 0.5]");
  }
  if (o.max_iterations < 0 || o.validation_interval < 1 || o.patience < 1) {
    throw std::invalid_argument(
        "neural NARX fit: max_iterations >= 0, validation_interval and patience >= 1 needed");
  }
}

} // namespace

Eigen::VectorXd NeuralNarxModel::parameters() const {
  const Eigen::Index skip = linear_skip ? skip_weights.size() : 0;
  Eigen::VectorXd p(hidden_weights.size() + hidden_bias.size() + output_weights.size() +
                    output_bias.size() + skip);
  p << hidden_weights.reshaped(), hidden_bias, output_weights.reshaped(), output_bias,
      skip_weights.reshaped().head(skip);
  return p;
}

void NeuralNarxModel::set_parameters(const Eigen::VectorXd& p) {
  Eigen::Index at = 0;
  const auto take = [&](auto& block) {
    block.reshaped() = p.segment(at, block.size());
    at += block.size();
  };
  take(hidden_weights);
  take(hidden_bias);
  take(output_weights);
  take(output_bias);
  if (linear_skip) {
    take(skip_weights);
  }
  if (at != p.size()) {
    throw std::invalid_argument("neural NARX: " + std::to_string(p.size()) +
                                " parameters given, the model has " + std::to_string(at));
  }
}

namespace {

// The network's output for one regressor row (the lagged outputs and inputs): the step that
// simulate and predict share.
Eigen::RowVectorXd network_output(const NeuralNarxModel& m, const Eigen::RowVectorXd& row,
                                  const Eigen::RowVectorXd& mean, const Eigen::RowVectorXd& scale) {
  const Eigen::VectorXd z = ((row - mean).array() / scale.array()).transpose();
  const Eigen::VectorXd hidden = (m.hidden_weights * z + m.hidden_bias).array().tanh().matrix();
  Eigen::VectorXd standardised = m.output_weights * hidden + m.output_bias;
  if (m.linear_skip) {
    standardised.noalias() += m.skip_weights * z;
  }
  return (m.output_mean + m.output_scale.cwiseProduct(standardised)).transpose();
}

} // namespace

Eigen::MatrixXd NeuralNarxModel::simulate(const Eigen::MatrixXd& inputs) const {
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd scale;
  regressor_statistics(*this, mean, scale);
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(inputs.rows(), output_mean.size());
  Eigen::RowVectorXd row(mean.size());
  for (Eigen::Index k = 0; k < inputs.rows(); ++k) {
    detail::fill_narx_row(y, inputs, k, output_lags, input_lags, row);
    y.row(k) = network_output(*this, row, mean, scale);
  }
  return y;
}

Eigen::RowVectorXd NeuralNarxModel::predict(const Eigen::MatrixXd& past_outputs,
                                            const Eigen::MatrixXd& recent_inputs) const {
  if (past_outputs.rows() != output_lags || past_outputs.cols() != output_mean.size() ||
      recent_inputs.rows() != input_lags || recent_inputs.cols() != input_mean.size()) {
    throw std::invalid_argument(
        "neural NARX prediction: past outputs " + std::to_string(past_outputs.rows()) + " x " +
        std::to_string(past_outputs.cols()) + " and recent inputs " +
        std::to_string(recent_inputs.rows()) + " x " + std::to_string(recent_inputs.cols()) +
        "; expected " + std::to_string(output_lags) + " x " + std::to_string(output_mean.size()) +
        " and " + std::to_string(input_lags) + " x " + std::to_string(input_mean.size()));
  }
  Eigen::RowVectorXd mean;
  Eigen::RowVectorXd scale;
  regressor_statistics(*this, mean, scale);
  Eigen::RowVectorXd row(mean.size());
  detail::fill_narx_window_row(past_outputs, recent_inputs, output_lags, input_lags, row);
  return network_output(*this, row, mean, scale);
}

std::string NeuralNarxModel::free_run_failure(const Eigen::MatrixXd& run) const {
  if (!run.allFinite()) {
    return "the free run is not finite";
  }
  const double largest = ((run.rowwise() - output_mean.transpose()).array().rowwise() /
                          output_scale.transpose().array())
                             .abs()
                             .maxCoeff();
  if (largest > divergence_bound) {
    std::ostringstream text;
    text << std::setprecision(3) << "the free run diverges: standardised output " << largest
         << " above the bound " << divergence_bound;
    return text.str();
  }
  return "";
}

double neural_narx_loss(const NeuralNarxModel& model, const std::vector<NarxHistory>& histories,
                        double weight_decay, Eigen::VectorXd* gradient) {
  return loss_and_gradient(model, one_step_data(model, histories), weight_decay, gradient);
}

NeuralNarxFit fit_neural_narx(const std::vector<NarxHistory>& histories,
                              const NeuralNarxOptions& options) {
  check_options(options);
  if (histories.empty()) {
    throw std::invalid_argument("neural NARX fit: no training history");
  }
  const auto n_out = static_cast<Eigen::Index>(options.output_names.size());
  const auto n_in = static_cast<Eigen::Index>(options.input_names.size());
  const Eigen::Index n_regressors = options.output_lags * n_out + options.input_lags * n_in;
  const Eigen::Index hidden = options.hidden_units;
  const Eigen::Index n_parameters = hidden * (n_regressors + 1) + n_out * (hidden + 1) +
                                    (options.linear_skip ? n_out * n_regressors : 0);

  // The training part of every history (its first 1 - f) and where its validation part starts.
  std::vector<NarxHistory> training;
  std::vector<Eigen::Index> validation_start;
  Eigen::Index rows = 0;
  for (const NarxHistory& h : histories) {
    if (h.outputs.cols() != n_out || h.inputs.cols() != n_in ||
        h.outputs.rows() != h.inputs.rows()) {
      throw std::invalid_argument(
          "neural NARX fit: a history has " + std::to_string(h.outputs.cols()) + " outputs and " +
          std::to_string(h.inputs.cols()) + " inputs over " + std::to_string(h.outputs.rows()) +
          " and " + std::to_string(h.inputs.rows()) + " samples; expected " +
          std::to_string(n_out) + " and " + std::to_string(n_in));
    }
    if (!h.outputs.allFinite() || !h.inputs.allFinite()) {
      throw std::invalid_argument("neural NARX fit: a history holds NaN or infinite values");
    }
    const auto fit_rows = static_cast<Eigen::Index>(
        std::floor((1.0 - options.validation_fraction) * static_cast<double>(h.outputs.rows())));
    if (fit_rows < options.output_lags + 1 || fit_rows >= h.outputs.rows()) {
      throw std::invalid_argument("neural NARX fit: a history of " +
                                  std::to_string(h.outputs.rows()) +
                                  " samples is too short for its training and validation parts");
    }
    training.push_back({h.outputs.topRows(fit_rows), h.inputs.topRows(fit_rows)});
    validation_start.push_back(fit_rows);
    rows += fit_rows;
  }
  if (rows < 2 * n_parameters) {
    throw std::invalid_argument("neural NARX fit: " + std::to_string(rows) +
                                " training samples for " + std::to_string(n_parameters) +
                                " parameters; need at least twice as many samples");
  }

  NeuralNarxFit fit;
  NeuralNarxModel& m = fit.model;
  m.output_names = options.output_names;
  m.input_names = options.input_names;
  m.output_lags = options.output_lags;
  m.input_lags = options.input_lags;
  m.linear_skip = options.linear_skip;
  // Standardisation over the training parts; a column constant there gets scale 1.
  const auto statistics = [&](auto column_of, Eigen::Index columns, Eigen::VectorXd& mean,
                              Eigen::VectorXd& scale) {
    mean = Eigen::VectorXd::Zero(columns);
    scale = Eigen::VectorXd::Zero(columns);
    for (const NarxHistory& h : training) {
      mean += column_of(h).colwise().sum().transpose();
    }
    mean /= static_cast<double>(rows);
    for (const NarxHistory& h : training) {
      scale += (column_of(h).rowwise() - mean.transpose()).colwise().squaredNorm().transpose();
    }
    scale = (scale / static_cast<double>(rows)).cwiseSqrt();
    scale = (scale.array() > 0.0).select(scale, 1.0);
  };
  statistics([](const NarxHistory& h) -> const Eigen::MatrixXd& { return h.outputs; }, n_out,
             m.output_mean, m.output_scale);
  statistics([](const NarxHistory& h) -> const Eigen::MatrixXd& { return h.inputs; }, n_in,
             m.input_mean, m.input_scale);
  const OneStepData data = one_step_data(m, training);
  const Eigen::RowVectorXd spread = data.z.colwise().squaredNorm();

  // The start (neural_narx.hpp).
  std::mt19937_64 generator(options.seed);
  const double range = std::sqrt(6.0 / static_cast<double>(n_regressors + hidden));
  m.hidden_weights.resize(hidden, n_regressors);
  for (Eigen::Index j = 0; j < n_regressors; ++j) {
    for (Eigen::Index i = 0; i < hidden; ++i) {
      const double w = range * uniform_symmetric(generator);
      m.hidden_weights(i, j) = spread(j) > 0.0 ? w : 0.0; // a constant regressor: no weight
    }
  }
  m.hidden_bias = Eigen::VectorXd::Zero(hidden);
  m.output_weights = Eigen::MatrixXd::Zero(n_out, hidden);
  m.skip_weights = Eigen::MatrixXd::Zero(n_out, n_regressors);
  if (options.linear_skip) {
    Eigen::MatrixXd design(data.z.rows(), n_regressors + 1);
    design << Eigen::VectorXd::Ones(data.z.rows()), data.z;
    const Eigen::MatrixXd linear = design.completeOrthogonalDecomposition().solve(data.target);
    m.output_bias = linear.row(0).transpose();
    m.skip_weights = linear.bottomRows(n_regressors).transpose();
  } else {
    m.output_bias = data.target.colwise().mean().transpose();
  }
  // s_e: the RMS one-step residual of the linear start, so that J starts near 1/2 whatever the
  // sample step (the residual of a lightly damped mode shrinks as (w dt)^2) and lambda is weighed
  // against that residual.
  m.residual_scale = 1.0;
  const double start_residual = std::sqrt(2.0 * loss_and_gradient(m, data, 0.0, nullptr));
  m.residual_scale = start_residual > 0.0 ? start_residual : 1.0;
  double largest_output = 0.0;
  for (const NarxHistory& h : histories) {
    largest_output = std::max(largest_output,
                              ((h.outputs.rowwise() - m.output_mean.transpose()).array().rowwise() /
                               m.output_scale.transpose().array())
                                  .abs()
                                  .maxCoeff());
  }
  m.divergence_bound = kDivergenceFactor * largest_output;

  // L-BFGS with early stopping on the free-run validation error.
  fit.validation = validation_error(m, histories, validation_start);
  fit.linear_validation = fit.validation;
  Eigen::VectorXd best = m.parameters();
  int without_improvement = 0;
  NeuralNarxModel trial = m;
  const auto objective = [&](const Eigen::VectorXd& p, Eigen::VectorXd& g) {
    trial.set_parameters(p);
    return loss_and_gradient(trial, data, options.weight_decay, &g);
  };
  const auto on_iteration = [&](int iteration, const Eigen::VectorXd& p) {
    if (iteration % options.validation_interval != 0) {
      return true;
    }
    trial.set_parameters(p);
    const double error = validation_error(trial, histories, validation_start);
    if (error < fit.validation) {
      fit.validation = error;
      fit.best_iteration = iteration;
      best = p;
      without_improvement = 0;
    } else {
      ++without_improvement;
    }
    return without_improvement < options.patience;
  };
  detail::LbfgsOptions lbfgs;
  lbfgs.max_iterations = options.max_iterations;
  const detail::LbfgsResult result =
      detail::minimise_lbfgs(objective, m.parameters(), lbfgs, on_iteration);
  fit.iterations = result.iterations;
  fit.stop = result.stop;
  m.set_parameters(best);
  fit.training_loss = loss_and_gradient(m, data, options.weight_decay, nullptr);
  fit.validation = std::sqrt(fit.validation);
  fit.linear_validation = std::sqrt(fit.linear_validation);
  for (std::size_t h = 0; h < histories.size() && fit.failure.empty(); ++h) {
    const std::string failure = m.free_run_failure(m.simulate(histories[h].inputs));
    if (!failure.empty()) {
      fit.failure = "training history " + std::to_string(h + 1) + ": " + failure;
    }
  }
  return fit;
}

} // namespace sloshkit::identify
