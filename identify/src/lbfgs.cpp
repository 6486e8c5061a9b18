// L-BFGS with a backtracking Armijo line search (lbfgs.hpp).
#include "lbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

namespace sloshkit::identify::detail {

LbfgsResult minimise_lbfgs(
    const std::function<double(const Eigen::VectorXd&, Eigen::VectorXd&)>& value_and_gradient,
    Eigen::VectorXd x, const LbfgsOptions& options,
    const std::function<bool(int, const Eigen::VectorXd&)>& on_iteration) {
  constexpr double kArmijo = 1e-4;
  constexpr double kCurvature = 1e-12;
  LbfgsResult result;
  Eigen::VectorXd g(x.size());
  double f = value_and_gradient(x, g);
  std::deque<Eigen::VectorXd> s_history;
  std::deque<Eigen::VectorXd> y_history;
  Eigen::VectorXd trial_gradient(x.size());
  std::deque<double> values{f};
  result.stop = "iterations";
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    if (g.lpNorm<Eigen::Infinity>() <= options.gradient_tolerance) {
      result.stop = "gradient";
      break;
    }
    // Two-loop recursion: p = -H g.
    const std::size_t m = s_history.size();
    std::vector<double> alpha(m);
    Eigen::VectorXd q = g;
    for (std::size_t i = m; i-- > 0;) {
      alpha[i] = s_history[i].dot(q) / y_history[i].dot(s_history[i]);
      q -= alpha[i] * y_history[i];
    }
    // gamma = s^T y / y^T y from the newest pair; before any pair a first step of length one.
    q *= m > 0 ? s_history.back().dot(y_history.back()) / y_history.back().squaredNorm()
               : 1.0 / std::max(g.norm(), 1e-300);
    for (std::size_t i = 0; i < m; ++i) {
      const double beta = y_history[i].dot(q) / y_history[i].dot(s_history[i]);
      q += (alpha[i] - beta) * s_history[i];
    }
    const Eigen::VectorXd p = -q;
    const double slope = g.dot(p);
    double step = 1.0;
    double trial = 0.0;
    Eigen::VectorXd x_trial;
    bool accepted = false;
    for (int b = 0; b < options.max_backtracks; ++b, step *= 0.5) {
      x_trial = x + step * p;
      trial = value_and_gradient(x_trial, trial_gradient);
      if (std::isfinite(trial) && trial <= f + kArmijo * step * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      result.stop = "line search";
      break;
    }
    Eigen::VectorXd s = x_trial - x;
    Eigen::VectorXd y = trial_gradient - g;
    if (s.dot(y) > kCurvature * y.squaredNorm()) {
      s_history.push_back(std::move(s));
      y_history.push_back(std::move(y));
      if (static_cast<int>(s_history.size()) > options.memory) {
        s_history.pop_front();
        y_history.pop_front();
      }
    }
    x = x_trial;
    g = trial_gradient;
    f = trial;
    result.iterations = iteration;
    values.push_back(f);
    if (static_cast<int>(values.size()) > options.past) {
      const double earlier = values.front();
      values.pop_front();
      if (earlier - f <= options.relative_decrease * std::abs(f)) {
        result.stop = "decrease";
        if (!on_iteration(iteration, x)) {
          result.stop = "callback";
        }
        break;
      }
    }
    if (!on_iteration(iteration, x)) {
      result.stop = "callback";
      break;
    }
  }
  result.x = x;
  result.value = f;
  return result;
}

} // namespace sloshkit::identify::detail
