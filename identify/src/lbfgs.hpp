// Limited-memory BFGS minimisation (private to identify): Nocedal & Wright, "Numerical
// Optimization", 2nd ed., Springer 2006, algorithm 7.4 (two-loop recursion) with the initial
// Hessian scaling gamma_k = s^T y / y^T y of eq. 7.20, and a backtracking line search on the
// Armijo condition f(x + a p) <= f(x) + c_1 a g^T p (c_1 = 1e-4, a halved from 1). A pair (s, y)
// with s^T y <= 1e-12 |y|^2 (no positive curvature, possible on a non-convex objective) is not
// stored, so the approximate inverse Hessian stays positive definite and p a descent direction.
// Deterministic: no randomness, and every operation in a fixed order.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>

namespace sloshkit::identify::detail {

struct LbfgsOptions {
  int memory = 10;
  int max_iterations = 500;
  double gradient_tolerance = 1e-10; // stop when |g|_inf <= this
  // Stop when f fell by less than this fraction of |f| over the last `past` iterations (the test
  // of Nocedal's L-BFGS code as liblbfgs has it): progress below rounding.
  double relative_decrease = 1e-9;
  int past = 10;
  int max_backtracks = 20; // a step below 2^-20 of the quasi-Newton step: no descent left
};

struct LbfgsResult {
  Eigen::VectorXd x;
  double value = 0.0;
  int iterations = 0;
  // Why it stopped: "gradient", "decrease", "iterations", "line search", "callback".
  std::string stop;
};

// value_and_gradient(x, g) returns f(x) and writes its gradient into g. After every accepted step
// `on_iteration(iteration, x)` is called; it returns false to stop (early stopping).
LbfgsResult minimise_lbfgs(
    const std::function<double(const Eigen::VectorXd&, Eigen::VectorXd&)>& value_and_gradient,
    Eigen::VectorXd x, const LbfgsOptions& options,
    const std::function<bool(int, const Eigen::VectorXd&)>& on_iteration);

} // namespace sloshkit::identify::detail
