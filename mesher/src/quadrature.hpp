#pragma once
// Adaptive Gauss-Kronrod 7-15 quadrature (Piessens et al., QUADPACK 1983, rule qk15): the G7/K15
// difference estimates the error of the K15 value; an interval is bisected until its estimate is
// below tolerance * (its length / total length). Deterministic (fixed bisection order). Each call
// may evaluate at most kMaxIntervals K15 rules; past that it throws UnresolvedGeometryError.

#include "sloshkit/mesher/unresolved_geometry.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sloshkit::mesher::detail {

struct QuadratureRule {
  static constexpr double kronrod_nodes[8] = {
      0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
      0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
      0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
      0.207784955007898467600689403773245, 0.0};
  static constexpr double kronrod_weights[8] = {
      0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
      0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
      0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
      0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
  static constexpr double gauss_weights[4] = {
      0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
      0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
};

inline double magnitude(double value) {
  return std::abs(value);
}
template <int N> double magnitude(const Eigen::Matrix<double, N, 1>& value) {
  return value.cwiseAbs().maxCoeff();
}

/// One K15 evaluation on [a, b]; `error` receives |K15 - G7|.
/// T is double or a fixed-size Eigen vector (the error is then the largest component's).
template <class T, class F> T kronrod15(const F& f, double a, double b, double& error) {
  const double centre = 0.5 * (a + b);
  const double half = 0.5 * (b - a);
  const T f_centre = f(centre);
  T kronrod = f_centre * QuadratureRule::kronrod_weights[7];
  T gauss = f_centre * QuadratureRule::gauss_weights[3];
  for (int i = 0; i < 7; ++i) {
    const double dx = half * QuadratureRule::kronrod_nodes[i];
    const T sum = f(centre - dx) + f(centre + dx);
    kronrod += QuadratureRule::kronrod_weights[i] * sum;
    if (i % 2 == 1) {
      gauss += QuadratureRule::gauss_weights[i / 2] * sum;
    }
  }
  const T difference = (kronrod - gauss) * half;
  // Below the round-off of the K15 sum the G7/K15 difference carries no information.
  const double round_off = 50.0 * 2.220446049250313e-16 * magnitude(T(kronrod * half));
  error = std::max(0.0, magnitude(difference) - round_off);
  return kronrod * half;
}

/// K15 rules one integral may evaluate (15 integrand calls each). The cut-cell and fill integrals
/// of the shipped cases need at most 9, those of the mesher's tests at most 521 (the nested
/// integral of a liquid sphere); a piece that needs far more has an integrand the grid cannot
/// resolve (unresolved_geometry.hpp), and the limit turns a bisection of up to 2^40 rules into an
/// error after about 0.2 s.
constexpr long kMaxIntervals = 10000;

/// Counts the K15 rules of one integral and throws once the budget is spent.
class IntervalBudget {
 public:
  IntervalBudget(double a, double b, double tolerance) : a_(a), b_(b), tolerance_(tolerance) {}

  void spend(long intervals) {
    used_ += intervals;
    if (used_ > kMaxIntervals) {
      char text[320];
      std::snprintf(text, sizeof text,
                    "an adaptive integral over [%.9g, %.9g] m did not reach its error tolerance "
                    "%.3g in %ld Gauss-Kronrod rules: the integrand varies on a scale far below "
                    "the cell",
                    a_, b_, tolerance_, kMaxIntervals);
      throw UnresolvedGeometryError(text);
    }
  }

 private:
  double a_;
  double b_;
  double tolerance_;
  long used_ = 0;
};

template <class T, class F>
T adaptive_recursive(const F& f, double a, double b, double whole, const T& value, double error,
                     double tolerance, int depth, IntervalBudget& budget) {
  if (error <= tolerance * (b - a) / whole || depth <= 0) {
    return value;
  }
  budget.spend(2);
  const double mid = 0.5 * (a + b);
  double error_left = 0.0;
  double error_right = 0.0;
  const T left = kronrod15<T>(f, a, mid, error_left);
  const T right = kronrod15<T>(f, mid, b, error_right);
  const T left_value =
      adaptive_recursive<T>(f, a, mid, whole, left, error_left, tolerance, depth - 1, budget);
  const T right_value =
      adaptive_recursive<T>(f, mid, b, whole, right, error_right, tolerance, depth - 1, budget);
  return left_value + right_value;
}

/// int_a^b f to an absolute error estimate of about `tolerance` (bisection depth limited to 40,
/// evaluations to kMaxIntervals rules); `zero` is the additive identity of T. Returns `zero` if
/// b <= a.
template <class T, class F>
T integrate(const F& f, double a, double b, double tolerance, const T& zero,
            IntervalBudget budget) {
  if (!(b > a)) {
    return zero;
  }
  budget.spend(1);
  double error = 0.0;
  const T value = kronrod15<T>(f, a, b, error);
  return adaptive_recursive<T>(f, a, b, b - a, value, error, tolerance, 40, budget);
}
template <class T, class F>
T integrate(const F& f, double a, double b, double tolerance, const T& zero) {
  return integrate(f, a, b, tolerance, zero, IntervalBudget(a, b, tolerance));
}

/// int_a^b f after the substitution x = a + (b - a) (3u^2 - 2u^3), whose derivative vanishes at
/// both ends: an endpoint behaviour (x - a)^(1/2) becomes O(u^2), so the square-root singularities
/// that sit at every breakpoint of a cut-cell integral (a circle tangent to a cell edge, a
/// spherical apex) no longer force deep bisection.
template <class T, class F>
T integrate_smoothed(const F& f, double a, double b, double tolerance, const T& zero) {
  if (!(b > a)) {
    return zero;
  }
  const double length = b - a;
  const auto g = [&](double u) {
    const T value = f(a + length * u * u * (3.0 - 2.0 * u));
    return T(value * (6.0 * length * u * (1.0 - u)));
  };
  return integrate(g, 0.0, 1.0, tolerance, zero, IntervalBudget(a, b, tolerance));
}

} // namespace sloshkit::mesher::detail
