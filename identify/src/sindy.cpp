// SINDy with control: the regression problem (derivatives or weak form), normalisation,
// cross-validated threshold, bagging ensembles, printed equations and simulation.
// Equations and references in sindy.hpp.
#include "sloshkit/identify/sindy.hpp"

#include "sparse_regression.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

struct Regression {
  Eigen::MatrixXd theta;  // rows x features
  Eigen::MatrixXd target; // rows x states
};

double step_of(const Eigen::VectorXd& time) {
  return (time(time.size() - 1) - time(0)) / static_cast<double>(time.size() - 1);
}

// Weak-form rows of one history: int phi theta dt and -int phi' x dt per window.
void append_weak_rows(const Eigen::MatrixXd& theta, const Eigen::MatrixXd& states,
                      const Eigen::VectorXd& time, const SindyOptions& options,
                      std::vector<Eigen::RowVectorXd>& theta_rows,
                      std::vector<Eigen::RowVectorXd>& target_rows) {
  const Eigen::Index n = time.size();
  const int width = options.weak_window_samples;
  if (width < 5 || width % 2 == 0) {
    throw std::invalid_argument("SINDy weak form: weak_window_samples must be odd and >= 5, got " +
                                std::to_string(width));
  }
  if (n < width) {
    throw std::invalid_argument("SINDy weak form: a history has " + std::to_string(n) +
                                " samples, fewer than one window of " + std::to_string(width) +
                                "; shorten weak_window_samples");
  }
  const double dt = step_of(time);
  const int p = options.weak_power;
  const Eigen::Index stride = (width - 1) / 2;
  for (Eigen::Index first = 0; first + width <= n; first += stride) {
    const double a = time(first);
    const double b = time(first + width - 1);
    const double peak = std::pow(0.5 * (b - a), 2 * p);
    Eigen::RowVectorXd theta_row = Eigen::RowVectorXd::Zero(theta.cols());
    Eigen::RowVectorXd target_row = Eigen::RowVectorXd::Zero(states.cols());
    // phi and phi' vanish at both ends, so the trapezoidal rule is the plain sum (and, for a
    // smooth integrand vanishing to order p at the ends, accurate to high order).
    for (Eigen::Index k = first + 1; k < first + width - 1; ++k) {
      const double t = time(k);
      const double base = (t - a) * (b - t);
      const double phi = std::pow(base, p) / peak;
      const double phi_dot = p * std::pow(base, p - 1) * (a + b - 2.0 * t) / peak;
      theta_row += dt * phi * theta.row(k);
      target_row -= dt * phi_dot * states.row(k);
    }
    theta_rows.push_back(theta_row);
    target_rows.push_back(target_row);
  }
}

Regression build_regression(const std::vector<SindyHistory>& histories, const SindyOptions& options,
                            std::size_t states, std::size_t inputs) {
  std::vector<Eigen::RowVectorXd> theta_rows;
  std::vector<Eigen::RowVectorXd> target_rows;
  for (std::size_t h = 0; h < histories.size(); ++h) {
    const SindyHistory& history = histories[h];
    const std::string name = "SINDy history " + std::to_string(h);
    const Eigen::Index n = history.time.size();
    if (history.states.rows() != n || history.states.cols() != static_cast<Eigen::Index>(states)) {
      throw std::invalid_argument(name + ": states must be " + std::to_string(n) + " x " +
                                  std::to_string(states) + " (samples x state names), got " +
                                  std::to_string(history.states.rows()) + " x " +
                                  std::to_string(history.states.cols()));
    }
    if (history.inputs.cols() != static_cast<Eigen::Index>(inputs) ||
        (inputs > 0 && history.inputs.rows() != n)) {
      throw std::invalid_argument(name + ": inputs must be " + std::to_string(n) + " x " +
                                  std::to_string(inputs) + " (samples x input names)");
    }
    if (history.state_derivatives.size() != 0 &&
        (history.state_derivatives.rows() != n ||
         history.state_derivatives.cols() != history.states.cols())) {
      throw std::invalid_argument(name + ": state_derivatives must have the shape of states");
    }
    if (!history.states.allFinite() || !history.inputs.allFinite() || !history.time.allFinite() ||
        !history.state_derivatives.allFinite()) {
      throw std::invalid_argument(name + " contains NaN or infinite values");
    }
    if (n < 3) {
      throw std::invalid_argument(name + " has fewer than 3 samples");
    }
    Eigen::MatrixXd variables(n, static_cast<Eigen::Index>(states + inputs));
    variables << history.states, history.inputs;
    const Eigen::MatrixXd theta = evaluate_features(options.library, variables);
    if (options.weak_form) {
      append_weak_rows(theta, history.states, history.time, options, theta_rows, target_rows);
      continue;
    }
    const Eigen::MatrixXd derivative =
        history.state_derivatives.size() != 0
            ? history.state_derivatives
            : differentiate(history.states, step_of(history.time), options.derivative);
    for (Eigen::Index k = 0; k < n; ++k) {
      theta_rows.push_back(theta.row(k));
      target_rows.push_back(derivative.row(k));
    }
  }
  Regression regression;
  const auto rows = static_cast<Eigen::Index>(theta_rows.size());
  regression.theta.resize(rows, theta_rows.front().size());
  regression.target.resize(rows, target_rows.front().size());
  for (Eigen::Index i = 0; i < rows; ++i) {
    regression.theta.row(i) = theta_rows[static_cast<std::size_t>(i)];
    regression.target.row(i) = target_rows[static_cast<std::size_t>(i)];
  }
  if (rows <= regression.theta.cols()) {
    throw std::invalid_argument("SINDy: " + std::to_string(rows) + " regression rows for " +
                                std::to_string(regression.theta.cols()) +
                                " library terms; supply more samples (or, in the weak form, "
                                "shorter windows) or a smaller library");
  }
  return regression;
}

double rms_of(const Eigen::VectorXd& v) {
  return v.norm() / std::sqrt(static_cast<double>(std::max<Eigen::Index>(v.size(), 1)));
}

// Normalised coefficients (features x states) for one threshold on the given rows.
Eigen::MatrixXd solve_normalised(const Eigen::MatrixXd& theta, const Eigen::MatrixXd& target,
                                 double threshold, const SindyOptions& options) {
  Eigen::MatrixXd xi(theta.cols(), target.cols());
  for (Eigen::Index i = 0; i < target.cols(); ++i) {
    xi.col(i) =
        options.optimizer == SindyOptimizer::stlsq
            ? detail::stlsq(theta, target.col(i), threshold, options.ridge, options.max_iterations)
            : detail::sr3(theta, target.col(i), threshold, options.sr3_nu, options.max_iterations);
  }
  return xi;
}

Eigen::MatrixXd rows_of(const Eigen::MatrixXd& m, const std::vector<Eigen::Index>& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()), m.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    out.row(static_cast<Eigen::Index>(i)) = m.row(rows[i]);
  }
  return out;
}

// 25 log-spaced thresholds from 1e-4 to 1 (normalised: from a term explaining 0.01 % of a
// target's RMS to one explaining all of it).
std::vector<double> default_thresholds() {
  std::vector<double> grid;
  for (int i = 0; i < 25; ++i) {
    grid.push_back(std::pow(10.0, -4.0 + 4.0 * i / 24.0));
  }
  return grid;
}

std::string format_number(double value, int precision) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(precision) << value;
  return out.str();
}

} // namespace

SindyModel fit_sindy(const std::vector<SindyHistory>& histories, const SindyOptions& options) {
  if (histories.empty()) {
    throw std::invalid_argument("SINDy: no histories given");
  }
  SindyModel model;
  model.library = options.library;
  model.state_names = options.state_names;
  model.input_names = options.input_names;
  if (model.state_names.empty()) {
    for (Eigen::Index i = 0; i < histories.front().states.cols(); ++i) {
      model.state_names.push_back("x" + std::to_string(i));
    }
  }
  if (model.input_names.empty()) {
    for (Eigen::Index i = 0; i < histories.front().inputs.cols(); ++i) {
      model.input_names.push_back("u" + std::to_string(i));
    }
  }
  std::vector<std::string> variables = model.state_names;
  variables.insert(variables.end(), model.input_names.begin(), model.input_names.end());
  model.feature_names = feature_names(options.library, variables);
  const Regression regression =
      build_regression(histories, options, model.state_names.size(), model.input_names.size());

  // Normalisation: unit-RMS columns and targets.
  Eigen::VectorXd column_scale = Eigen::VectorXd::Ones(regression.theta.cols());
  Eigen::VectorXd target_scale = Eigen::VectorXd::Ones(regression.target.cols());
  if (options.normalize) {
    for (Eigen::Index j = 0; j < column_scale.size(); ++j) {
      const double s = rms_of(regression.theta.col(j));
      column_scale(j) = s > 0.0 ? s : 1.0;
    }
    for (Eigen::Index i = 0; i < target_scale.size(); ++i) {
      const double s = rms_of(regression.target.col(i));
      target_scale(i) = s > 0.0 ? s : 1.0;
    }
  }
  const Eigen::MatrixXd theta = regression.theta * column_scale.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd target = regression.target * target_scale.cwiseInverse().asDiagonal();
  const Eigen::Index rows = theta.rows();

  model.threshold = options.threshold;
  if (options.cross_validation_folds >= 2) {
    model.cv_thresholds = options.cv_thresholds;
    if (model.cv_thresholds.empty()) {
      model.cv_thresholds = default_thresholds();
    }
    const int folds = options.cross_validation_folds;
    if (rows < 2 * folds * theta.cols()) {
      throw std::invalid_argument("SINDy cross-validation: " + std::to_string(rows) +
                                  " rows are too few for " + std::to_string(folds) +
                                  " folds of a " + std::to_string(theta.cols()) +
                                  "-term library; use fewer folds or more samples");
    }
    double best = std::numeric_limits<double>::infinity();
    for (const double threshold : model.cv_thresholds) {
      double error = 0.0;
      for (int fold = 0; fold < folds; ++fold) {
        const Eigen::Index begin = rows * fold / folds;
        const Eigen::Index end = rows * (fold + 1) / folds;
        std::vector<Eigen::Index> train;
        std::vector<Eigen::Index> validate;
        for (Eigen::Index r = 0; r < rows; ++r) {
          (r >= begin && r < end ? validate : train).push_back(r);
        }
        const Eigen::MatrixXd xi =
            solve_normalised(rows_of(theta, train), rows_of(target, train), threshold, options);
        const Eigen::MatrixXd misfit = rows_of(theta, validate) * xi - rows_of(target, validate);
        error += misfit.squaredNorm() /
                 static_cast<double>(validate.size() * static_cast<std::size_t>(target.cols()));
      }
      model.cv_errors.push_back(error / folds);
      best = std::min(best, model.cv_errors.back());
    }
    // The sparsest model whose validation error is within 10 % of the best one.
    for (std::size_t i = 0; i < model.cv_thresholds.size(); ++i) {
      if (model.cv_errors[i] <= 1.1 * best + 1e-14) {
        model.threshold = model.cv_thresholds[i];
      }
    }
  }

  const auto to_physical = [&](const Eigen::MatrixXd& xi) -> Eigen::MatrixXd {
    return column_scale.cwiseInverse().asDiagonal() * xi * target_scale.asDiagonal();
  };
  if (options.threshold_path) {
    model.path_thresholds = model.cv_thresholds;
    if (model.path_thresholds.empty()) {
      model.path_thresholds = default_thresholds();
      model.path_thresholds.push_back(model.threshold);
      std::sort(model.path_thresholds.begin(), model.path_thresholds.end());
      model.path_thresholds.erase(
          std::unique(model.path_thresholds.begin(), model.path_thresholds.end()),
          model.path_thresholds.end());
    }
    for (const double threshold : model.path_thresholds) {
      model.path_coefficients.push_back(
          to_physical(solve_normalised(theta, target, threshold, options)));
    }
  }

  Eigen::MatrixXd xi_normalised;
  if (options.ensemble_models > 0) {
    std::mt19937_64 generator(options.seed);
    std::uniform_int_distribution<Eigen::Index> pick(0, rows - 1);
    std::vector<Eigen::MatrixXd> members;
    for (int m = 0; m < options.ensemble_models; ++m) {
      std::vector<Eigen::Index> sample(static_cast<std::size_t>(rows));
      for (Eigen::Index& r : sample) {
        r = pick(generator);
      }
      members.push_back(solve_normalised(rows_of(theta, sample), rows_of(target, sample),
                                         model.threshold, options));
    }
    xi_normalised.resize(theta.cols(), target.cols());
    model.inclusion_probability.resize(theta.cols(), target.cols());
    std::vector<double> values(members.size());
    for (Eigen::Index j = 0; j < theta.cols(); ++j) {
      for (Eigen::Index i = 0; i < target.cols(); ++i) {
        int included = 0;
        for (std::size_t m = 0; m < members.size(); ++m) {
          values[m] = members[m](j, i);
          included += values[m] != 0.0 ? 1 : 0;
        }
        model.inclusion_probability(j, i) =
            static_cast<double>(included) / static_cast<double>(members.size());
        std::sort(values.begin(), values.end());
        const std::size_t mid = values.size() / 2;
        xi_normalised(j, i) =
            values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
      }
    }
  } else {
    xi_normalised = solve_normalised(theta, target, model.threshold, options);
  }
  model.coefficients = to_physical(xi_normalised);
  return model;
}

std::string SindyModel::equations(int precision) const {
  std::string text;
  for (Eigen::Index i = 0; i < coefficients.cols(); ++i) {
    std::string line = state_names[static_cast<std::size_t>(i)] + "' =";
    bool first = true;
    for (Eigen::Index j = 0; j < coefficients.rows(); ++j) {
      const double c = coefficients(j, i);
      if (c == 0.0) {
        continue;
      }
      const std::string& name = feature_names[static_cast<std::size_t>(j)];
      const std::string magnitude = format_number(std::abs(c), precision);
      const std::string sign = c < 0.0 ? "-" : "+";
      line += first ? (c < 0.0 ? " -" : " ") : " " + sign + " ";
      line += magnitude + (name == "1" ? "" : " " + name);
      first = false;
    }
    if (first) {
      line += " 0";
    }
    text += line + "\n";
  }
  return text;
}

Eigen::VectorXd SindyModel::derivative(const Eigen::VectorXd& state,
                                       const Eigen::VectorXd& input) const {
  Eigen::RowVectorXd variables(state.size() + input.size());
  variables << state.transpose(), input.transpose();
  const Eigen::MatrixXd theta = evaluate_features(library, variables);
  return (theta * coefficients).transpose();
}

Eigen::MatrixXd SindyModel::simulate(const Eigen::VectorXd& initial_state,
                                     const Eigen::VectorXd& time,
                                     const Eigen::MatrixXd& inputs) const {
  const Eigen::Index n = time.size();
  if (inputs.cols() != static_cast<Eigen::Index>(input_names.size()) ||
      (inputs.cols() > 0 && inputs.rows() != n)) {
    throw std::invalid_argument("SINDy simulate: inputs must be samples x " +
                                std::to_string(input_names.size()));
  }
  Eigen::MatrixXd states(n, initial_state.size());
  states.row(0) = initial_state.transpose();
  Eigen::VectorXd x = initial_state;
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double h = time(k + 1) - time(k);
    const Eigen::VectorXd u0 =
        inputs.cols() > 0 ? Eigen::VectorXd(inputs.row(k).transpose()) : Eigen::VectorXd();
    const Eigen::VectorXd u1 =
        inputs.cols() > 0 ? Eigen::VectorXd(inputs.row(k + 1).transpose()) : Eigen::VectorXd();
    const Eigen::VectorXd um = inputs.cols() > 0 ? Eigen::VectorXd(0.5 * (u0 + u1)) : u0;
    const Eigen::VectorXd k1 = derivative(x, u0);
    const Eigen::VectorXd k2 = derivative(x + 0.5 * h * k1, um);
    const Eigen::VectorXd k3 = derivative(x + 0.5 * h * k2, um);
    const Eigen::VectorXd k4 = derivative(x + h * k3, u1);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (!x.allFinite()) {
      throw std::runtime_error(
          "SINDy simulate: the model diverged at t = " + std::to_string(time(k + 1)) + " s");
    }
    states.row(k + 1) = x.transpose();
  }
  return states;
}

} // namespace sloshkit::identify
