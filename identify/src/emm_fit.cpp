// EMM output-error fit with Ipopt: the two models as bilinear state-space models, the
// equation-error start, the Ipopt problem and the Gauss-Newton standard errors.
// Equations and references in emm_fit.hpp.
#include "sloshkit/identify/emm_fit.hpp"

#include "emm_collocation.hpp"
#include "ipopt_support.hpp"
#include "sloshkit/identify/differentiation.hpp"

#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sloshkit::identify {
namespace {

using detail::BilinearModel;
using detail::BilinearTerm;
using detail::CollocationHistory;

constexpr double kFree = -std::numeric_limits<double>::infinity();
// A slosh mass within this fraction of its bound ends on it (Ipopt's interior point stops within
// about its tolerance of an active bound).
constexpr double kOnBound = 1e-4;
// A start beyond the slosh-mass bound is scaled to this fraction of it.
constexpr double kStartInsideBound = 0.9;

// four_coefficient: states (Gamma, Gamma'), inputs (Omega, Omega'), parameters (A, B, C, K).
BilinearModel four_coefficient_model() {
  BilinearModel model;
  model.parameter_names = {"A_s", "B_s", "C_s", "K_s"};
  model.parameter_lower_bounds = {kFree, kFree, 0.0, 0.0};
  model.states = 2;
  model.inputs = 2;
  model.derivative = {{{1.0, -1, 1, -1}},
                      {{-1.0, 0, -1, 0}, {-1.0, 1, -1, 1}, {-1.0, 2, 1, -1}, {-1.0, 3, 0, -1}}};
  model.output = {{1.0, -1, 0, -1}};
  return model;
}

// spring_mass: states (z, z'), input Omega' (input 1), parameters (K, C, M).
BilinearModel spring_mass_model() {
  BilinearModel model;
  model.parameter_names = {"K", "C", "M"};
  model.parameter_lower_bounds = {0.0, 0.0, 0.0};
  model.states = 2;
  model.inputs = 2;
  model.derivative = {{{1.0, -1, 1, -1}}, {{-1.0, 0, 0, -1}, {-1.0, 1, 1, -1}, {-1.0, 2, -1, 1}}};
  model.output = {{1.0, 0, 0, -1}, {1.0, 1, 1, -1}, {1.0, 2, -1, 1}};
  return model;
}

// two_mode_spring_mass: two slosh masses at the same lever arm, states (z_1, z_1', z_2, z_2'),
// parameters (K_1, C_1, M_1, K_2, C_2, M_2); Gamma_s is the sum of the two masses' torques.
BilinearModel two_mode_spring_mass_model() {
  BilinearModel model;
  model.parameter_names = {"K_1", "C_1", "M_1", "K_2", "C_2", "M_2"};
  model.parameter_lower_bounds = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  model.states = 4;
  model.inputs = 2;
  model.derivative = {{{1.0, -1, 1, -1}},
                      {{-1.0, 0, 0, -1}, {-1.0, 1, 1, -1}, {-1.0, 2, -1, 1}},
                      {{1.0, -1, 3, -1}},
                      {{-1.0, 3, 2, -1}, {-1.0, 4, 3, -1}, {-1.0, 5, -1, 1}}};
  model.output = {{1.0, 0, 0, -1}, {1.0, 1, 1, -1}, {1.0, 2, -1, 1},
                  {1.0, 3, 2, -1}, {1.0, 4, 3, -1}, {1.0, 5, -1, 1}};
  return model;
}

BilinearModel model_for(EmmKind kind) {
  switch (kind) {
  case EmmKind::four_coefficient:
    return four_coefficient_model();
  case EmmKind::spring_mass:
    return spring_mass_model();
  case EmmKind::two_mode_spring_mass:
    return two_mode_spring_mass_model();
  }
  return four_coefficient_model();
}

bool is_spring_mass(EmmKind kind) {
  return kind != EmmKind::four_coefficient;
}

double rms(const Eigen::VectorXd& v) {
  return v.size() == 0 ? 0.0 : v.norm() / std::sqrt(static_cast<double>(v.size()));
}

// Checks one history and returns it with an odd sample count, Omega' filled in.
CollocationHistory prepare(const EmmHistory& history, int half_window) {
  const Eigen::Index n = history.time.size();
  const std::string name = "history '" + history.name + "'";
  if (history.rate.size() != n || history.torque.size() != n ||
      (history.rate_derivative.size() != 0 && history.rate_derivative.size() != n)) {
    throw std::invalid_argument(name +
                                ": time, rate, rate derivative and torque must have the "
                                "same number of samples (got " +
                                std::to_string(n) + ", " + std::to_string(history.rate.size()) +
                                ", " + std::to_string(history.rate_derivative.size()) + ", " +
                                std::to_string(history.torque.size()) + ")");
  }
  const Eigen::Index minimum = std::max<Eigen::Index>(21, 2 * half_window + 3);
  if (n < minimum) {
    throw std::invalid_argument(name + " has " + std::to_string(n) +
                                " samples; an EMM fit needs at least " + std::to_string(minimum) +
                                " (use a longer record or a finer sampling)");
  }
  if (!history.time.allFinite() || !history.rate.allFinite() || !history.torque.allFinite() ||
      !history.rate_derivative.allFinite()) {
    throw std::invalid_argument(name + " contains NaN or infinite values; repair the samples");
  }
  const Eigen::Index used = (n % 2 == 1) ? n : n - 1;
  const double dt = (history.time(n - 1) - history.time(0)) / static_cast<double>(n - 1);
  for (Eigen::Index k = 1; k < n; ++k) {
    if (std::abs(history.time(k) - history.time(k - 1) - dt) > 1e-6 * dt) {
      throw std::invalid_argument(
          name + " is not uniformly sampled near t = " + std::to_string(history.time(k)) +
          " s; resample it (resample_uniform or --dt)");
    }
  }
  CollocationHistory out;
  out.time = history.time.head(used);
  out.measured = history.torque.head(used);
  out.inputs.resize(used, 2);
  out.inputs.col(0) = history.rate.head(used);
  if (history.rate_derivative.size() == n) {
    out.inputs.col(1) = history.rate_derivative.head(used);
  } else {
    out.inputs.col(1) = savitzky_golay(history.rate, dt, half_window, 4, 1).head(used);
  }
  return out;
}

// Equation error: Gamma'' + C Gamma' + K Gamma = -A Omega - B Omega' (four_coefficient) or
// M Omega''' (spring_mass), with Savitzky-Golay derivatives, least squares over all histories.
Eigen::VectorXd equation_error_start(EmmKind kind, const std::vector<CollocationHistory>& data,
                                     int half_window) {
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> targets;
  for (const CollocationHistory& history : data) {
    const Eigen::Index n = history.time.size();
    const double dt = (history.time(n - 1) - history.time(0)) / static_cast<double>(n - 1);
    const Eigen::VectorXd gamma = savitzky_golay(history.measured, dt, half_window, 4, 0);
    const Eigen::VectorXd gamma_1 = savitzky_golay(history.measured, dt, half_window, 4, 1);
    const Eigen::VectorXd gamma_2 = savitzky_golay(history.measured, dt, half_window, 4, 2);
    const Eigen::VectorXd rate = history.inputs.col(0);
    const Eigen::VectorXd rate_1 = history.inputs.col(1);
    const Eigen::VectorXd rate_3 = savitzky_golay(rate_1, dt, half_window, 4, 2);
    for (Eigen::Index k = half_window; k + half_window < n; ++k) {
      Eigen::RowVectorXd row(kind == EmmKind::four_coefficient ? 4 : 3);
      if (kind == EmmKind::four_coefficient) {
        row << -rate(k), -rate_1(k), -gamma_1(k), -gamma(k);
      } else {
        row << -gamma(k), -gamma_1(k), rate_3(k);
      }
      rows.push_back(row);
      targets.push_back(gamma_2(k));
    }
  }
  Eigen::MatrixXd matrix(static_cast<Eigen::Index>(rows.size()), rows.front().size());
  Eigen::VectorXd rhs(matrix.rows());
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    matrix.row(i) = rows[static_cast<std::size_t>(i)];
    rhs(i) = targets[static_cast<std::size_t>(i)];
  }
  // Column scaling: the regressors differ by orders of magnitude (rates vs torques).
  Eigen::VectorXd column_norm = matrix.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < column_norm.size(); ++j) {
    if (!(column_norm(j) > 0.0)) {
      throw std::invalid_argument("EMM fit: a regressor of the model is identically zero (is the "
                                  "rate or the torque constant in every history?); the "
                                  "coefficients are not identifiable");
    }
  }
  const Eigen::MatrixXd scaled = matrix * column_norm.cwiseInverse().asDiagonal();
  Eigen::VectorXd estimate = scaled.colPivHouseholderQr().solve(rhs).cwiseQuotient(column_norm);
  return estimate;
}

// Ipopt view of the collocation problem.
class EmmProblem : public Ipopt::TNLP {
 public:
  // slosh_inertia_weights: per parameter, its scale if it is a slosh inertia M_i, else 0;
  // slosh_inertia_limit: the upper bound of sum M_i (one linear constraint row after the
  // collocation's), N m s^2; infinite: no such row.
  EmmProblem(const detail::Collocation& collocation, Eigen::VectorXd start,
             bool initial_state_at_rest, Eigen::VectorXd slosh_inertia_weights,
             double slosh_inertia_limit)
      : collocation_(collocation), start_(std::move(start)), solution_(start_),
        initial_state_at_rest_(initial_state_at_rest),
        slosh_inertia_weights_(std::move(slosh_inertia_weights)),
        slosh_inertia_limit_(slosh_inertia_limit) {
    detail::Triplets triplets;
    collocation_.constraint_jacobian(start_.data(), triplets);
    jacobian_rows_ = triplets.rows;
    jacobian_cols_ = triplets.cols;
    if (bounded_inertia()) {
      for (Eigen::Index a = 0; a < slosh_inertia_weights_.size(); ++a) {
        if (slosh_inertia_weights_(a) != 0.0) {
          jacobian_rows_.push_back(collocation_.constraints());
          jacobian_cols_.push_back(static_cast<int>(a));
          inertia_jacobian_.push_back(slosh_inertia_weights_(a));
        }
      }
    }
    triplets.clear();
    collocation_.hessian(start_.data(), 1.0, nullptr, triplets);
    hessian_rows_ = triplets.rows;
    hessian_cols_ = triplets.cols;
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = collocation_.variables();
    m = collocation_.constraints() + (bounded_inertia() ? 1 : 0);
    nnz_jac_g = static_cast<Ipopt::Index>(jacobian_rows_.size());
    nnz_h_lag = static_cast<Ipopt::Index>(hessian_rows_.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    const double infinity = 1e19; // Ipopt's default nlp_upper_bound_inf
    std::fill(x_l, x_l + n, -infinity);
    std::fill(x_u, x_u + n, infinity);
    const BilinearModel& model = collocation_.model();
    for (int a = 0; a < collocation_.parameter_count(); ++a) {
      const double bound = model.parameter_lower_bounds[static_cast<std::size_t>(a)];
      if (std::isfinite(bound)) {
        x_l[a] = bound; // scales are positive, so a zero bound stays zero
      }
    }
    for (int h = 0; initial_state_at_rest_ && h < collocation_.histories(); ++h) {
      for (int state = 0; state < model.states; ++state) {
        const int at = collocation_.state_variable(h, 0, state);
        x_l[at] = 0.0;
        x_u[at] = 0.0;
      }
    }
    std::fill(g_l, g_l + m, 0.0);
    std::fill(g_u, g_u + m, 0.0);
    if (bounded_inertia()) {
      g_l[m - 1] = -infinity; // each M_i >= 0 is a variable bound already
      g_u[m - 1] = slosh_inertia_limit_;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    std::copy(start_.data(), start_.data() + n, x);
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& value) override {
    value = collocation_.objective(x);
    return std::isfinite(value);
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    collocation_.objective_gradient(x, grad);
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    collocation_.constraint_values(x, g);
    if (bounded_inertia()) {
      g[collocation_.constraints()] = slosh_inertia_weights_.dot(
          Eigen::Map<const Eigen::VectorXd>(x, slosh_inertia_weights_.size()));
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(jacobian_rows_.begin(), jacobian_rows_.end(), rows);
      std::copy(jacobian_cols_.begin(), jacobian_cols_.end(), cols);
      return true;
    }
    triplets_.clear();
    collocation_.constraint_jacobian(x, triplets_);
    std::copy(triplets_.values.begin(), triplets_.values.end(), values);
    std::copy(inertia_jacobian_.begin(), inertia_jacobian_.end(), values + triplets_.values.size());
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number objective_factor,
              Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* rows,
              Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(hessian_rows_.begin(), hessian_rows_.end(), rows);
      std::copy(hessian_cols_.begin(), hessian_cols_.end(), cols);
      return true;
    }
    triplets_.clear();
    collocation_.hessian(x, objective_factor, lambda, triplets_);
    std::copy(triplets_.values.begin(), triplets_.values.end(), values);
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  const Eigen::VectorXd& solution() const { return solution_; }
  Ipopt::SolverReturn status() const { return status_; }

 private:
  // The constraint is linear: it adds nothing to the Hessian of the Lagrangian.
  bool bounded_inertia() const { return std::isfinite(slosh_inertia_limit_); }
  const detail::Collocation& collocation_;
  Eigen::VectorXd start_;
  Eigen::VectorXd solution_;
  bool initial_state_at_rest_ = false;
  Eigen::VectorXd slosh_inertia_weights_;
  double slosh_inertia_limit_;
  std::vector<double> inertia_jacobian_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  std::vector<int> jacobian_rows_, jacobian_cols_, hessian_rows_, hessian_cols_;
  detail::Triplets triplets_;
};

// A user's start, checked against the count of coefficients and their bounds.
Eigen::VectorXd given_start(const BilinearModel& model, const Eigen::VectorXd& start) {
  std::string names;
  for (const std::string& name : model.parameter_names) {
    names += (names.empty() ? "" : ", ") + name;
  }
  if (start.size() != static_cast<Eigen::Index>(model.parameter_names.size())) {
    throw std::invalid_argument("EMM fit: the start needs " +
                                std::to_string(model.parameter_names.size()) + " values (" + names +
                                "), got " + std::to_string(start.size()));
  }
  for (Eigen::Index a = 0; a < start.size(); ++a) {
    const std::string& name = model.parameter_names[static_cast<std::size_t>(a)];
    // K must be > 0 (a frequency), C and M >= 0 (dissipation, inertia); A_s and B_s are free.
    const bool stiffness = name[0] == 'K';
    const bool bounded = stiffness || name[0] == 'C' || name[0] == 'M';
    if (!std::isfinite(start(a)) || (stiffness && !(start(a) > 0.0)) ||
        (bounded && start(a) < 0.0)) {
      throw std::invalid_argument("EMM fit: start value " + name + " = " +
                                  std::to_string(start(a)) + " is outside its bound (" + names +
                                  "; K > 0, C >= 0, M >= 0, all finite)");
    }
  }
  return start;
}

// The initial state whose simulation fits the measured output best: the output is affine in it.
Eigen::VectorXd best_initial_state(const BilinearModel& model, const Eigen::VectorXd& parameters,
                                   const CollocationHistory& history) {
  const Eigen::MatrixXd particular =
      detail::simulate_collocation(model, parameters, history, Eigen::VectorXd::Zero(model.states));
  const Eigen::VectorXd y0 = detail::model_output(model, parameters, particular, history.inputs);
  Eigen::MatrixXd basis(history.time.size(), model.states);
  for (int i = 0; i < model.states; ++i) {
    const Eigen::MatrixXd unit = detail::simulate_collocation(
        model, parameters, history, Eigen::VectorXd::Unit(model.states, i));
    basis.col(i) = detail::model_output(model, parameters, unit, history.inputs) - y0;
  }
  return basis.colPivHouseholderQr().solve(history.measured - y0);
}

int automatic_half_window(const std::vector<EmmHistory>& histories, int requested) {
  if (requested > 0) {
    return requested;
  }
  Eigen::Index shortest = std::numeric_limits<Eigen::Index>::max();
  for (const EmmHistory& history : histories) {
    shortest = std::min(shortest, history.time.size());
  }
  return static_cast<int>(std::clamp<Eigen::Index>(shortest / 150, 4, 100));
}

} // namespace

EmmFitResult fit_emm(const std::vector<EmmHistory>& histories, const EmmFitOptions& options) {
  if (histories.empty()) {
    throw std::invalid_argument("EMM fit: no histories given");
  }
  if (is_spring_mass(options.kind) && !(options.lever_arm > 0.0)) {
    throw std::invalid_argument("EMM fit: the spring-mass lever arm must be > 0 m, got " +
                                std::to_string(options.lever_arm));
  }
  const int half_window = automatic_half_window(histories, options.smoothing_half_window);
  std::vector<CollocationHistory> data;
  for (const EmmHistory& history : histories) {
    data.push_back(prepare(history, half_window));
  }
  const BilinearModel model = model_for(options.kind);
  const auto np = static_cast<Eigen::Index>(model.parameter_names.size());

  // Start: equation error, clipped into the bounds, then the initial states by least squares and
  // the state trajectories by simulating that model.
  EmmFitResult result;
  result.kind = options.kind;
  result.parameter_names = model.parameter_names;
  // The two-mode model starts from the one-mode equation error, its second mode at twice the
  // frequency with a quarter of the slosh inertia (distinct, so the modes are not interchangeable).
  const EmmKind start_kind =
      options.kind == EmmKind::two_mode_spring_mass ? EmmKind::spring_mass : options.kind;
  result.equation_error_start = equation_error_start(start_kind, data, half_window);
  Eigen::VectorXd start = result.equation_error_start;
  const Eigen::Index k_index = options.kind == EmmKind::four_coefficient ? 3 : 0;
  const Eigen::Index c_index = options.kind == EmmKind::four_coefficient ? 2 : 1;
  if (!(start(k_index) > 0.0)) {
    // No oscillation visible to the equation error: start from a period of a tenth of the record.
    const double span = data.front().time(data.front().time.size() - 1) - data.front().time(0);
    start(k_index) = std::pow(2.0 * M_PI * 10.0 / span, 2);
  }
  start(c_index) = std::max(start(c_index), 1e-3 * std::sqrt(start(k_index)));
  if (is_spring_mass(options.kind)) {
    start(2) = std::max(start(2), 1e-12);
  }
  if (options.kind == EmmKind::two_mode_spring_mass) {
    start.conservativeResize(6);
    start.tail<3>() << 4.0 * start(0), 2.0 * start(1), 0.25 * start(2);
    result.equation_error_start = start;
  }
  if (options.start.size() != 0) {
    start = given_start(model, options.start);
  }
  // The slosh inertias M_i = m_i L^2 of a spring-mass model, bounded in sum by the liquid's; a
  // start beyond the bound is scaled to just inside it.
  std::vector<Eigen::Index> slosh_inertias;
  for (Eigen::Index a = 0; a < np && is_spring_mass(options.kind); ++a) {
    if (model.parameter_names[static_cast<std::size_t>(a)][0] == 'M') {
      slosh_inertias.push_back(a);
    }
  }
  const double slosh_inertia_limit =
      is_spring_mass(options.kind)
          ? options.maximum_slosh_mass * options.lever_arm * options.lever_arm
          : std::numeric_limits<double>::infinity();
  double start_inertia = 0.0;
  for (const Eigen::Index a : slosh_inertias) {
    start_inertia += start(a);
  }
  if (start_inertia > kStartInsideBound * slosh_inertia_limit) {
    for (const Eigen::Index a : slosh_inertias) {
      start(a) *= kStartInsideBound * slosh_inertia_limit / start_inertia;
    }
  }
  std::vector<Eigen::MatrixXd> start_states;
  Eigen::VectorXd state_square_sum = Eigen::VectorXd::Zero(model.states);
  double output_square_sum = 0.0;
  Eigen::Index observations = 0;
  for (const CollocationHistory& history : data) {
    const Eigen::VectorXd initial = options.initial_state_at_rest
                                        ? Eigen::VectorXd(Eigen::VectorXd::Zero(model.states))
                                        : best_initial_state(model, start, history);
    start_states.push_back(detail::simulate_collocation(model, start, history, initial));
    state_square_sum += start_states.back().colwise().squaredNorm().transpose();
    output_square_sum += history.measured.squaredNorm();
    observations += history.time.size();
  }
  Eigen::VectorXd parameter_scale = start.cwiseAbs();
  for (Eigen::Index a = 0; a < np; ++a) {
    if (!(parameter_scale(a) > 0.0)) {
      parameter_scale(a) = 1.0;
    }
  }
  Eigen::VectorXd state_scale = (state_square_sum / static_cast<double>(observations)).cwiseSqrt();
  double output_scale = std::sqrt(output_square_sum / static_cast<double>(observations));
  if (!(output_scale > 0.0)) {
    throw std::invalid_argument("EMM fit: the measured torque is zero in every history; there is "
                                "nothing to fit");
  }
  for (Eigen::Index i = 0; i < state_scale.size(); ++i) {
    if (!(state_scale(i) > 0.0) || !std::isfinite(state_scale(i))) {
      state_scale(i) = 1.0;
    }
  }
  const detail::Collocation collocation(model, data, parameter_scale, state_scale, output_scale);
  const Eigen::VectorXd v0 = collocation.pack(start, start_states);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = detail::ipopt_application(
      {options.tolerance, options.max_iterations, options.print_level, true}, "EMM fit");
  Eigen::VectorXd slosh_inertia_weights = Eigen::VectorXd::Zero(np);
  for (const Eigen::Index a : slosh_inertias) {
    slosh_inertia_weights(a) = parameter_scale(a);
  }
  Ipopt::SmartPtr<EmmProblem> problem = new EmmProblem(
      collocation, v0, options.initial_state_at_rest, slosh_inertia_weights, slosh_inertia_limit);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);
  result.ipopt_status = detail::ipopt_status_text(status);
  result.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (!result.converged && status != Ipopt::Maximum_Iterations_Exceeded &&
      status != Ipopt::Search_Direction_Becomes_Too_Small) {
    std::string start_text;
    for (Eigen::Index a = 0; a < np; ++a) {
      start_text += (a == 0 ? "" : ", ") + model.parameter_names[static_cast<std::size_t>(a)] +
                    " = " + std::to_string(result.equation_error_start(a));
    }
    throw std::runtime_error("EMM fit: Ipopt failed with " + result.ipopt_status +
                             " from the equation-error start " + start_text +
                             "; check the histories (units, the torque column) or try the other "
                             "model");
  }
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics();
  if (Ipopt::IsValid(statistics)) {
    result.iterations = statistics->IterationCount();
  }
  const Eigen::VectorXd& v = problem->solution();
  result.parameters = collocation.parameters(v);

  // Gauss-Newton covariance of (parameters, initial states), in scaled units; of the parameters
  // alone when the initial states are held at rest.
  const Eigen::VectorXd residual = collocation.residuals(v.data());
  const Eigen::MatrixXd sensitivity = collocation.sensitivity(v);
  const Eigen::MatrixXd jacobian =
      options.initial_state_at_rest ? Eigen::MatrixXd(sensitivity.leftCols(np)) : sensitivity;
  const auto dof = static_cast<double>(collocation.observations() - jacobian.cols());
  const double variance = residual.squaredNorm() / std::max(dof, 1.0);
  const Eigen::MatrixXd information = jacobian.transpose() * jacobian;
  const Eigen::MatrixXd covariance_scaled =
      variance * information.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::MatrixXd covariance = parameter_scale.asDiagonal() *
                                     covariance_scaled.topLeftCorner(np, np) *
                                     parameter_scale.asDiagonal();
  result.standard_errors = covariance.diagonal().cwiseSqrt();
  result.residual_std = std::sqrt(variance) * output_scale;

  // Frequency and damping of the mode with stiffness K = p(k_index), damping C = p(c_index), by
  // the delta method.
  const auto mode = [&](Eigen::Index k_at, Eigen::Index c_at) {
    EmmMode m;
    const double k = result.parameters(k_at);
    const double c = result.parameters(c_at);
    m.natural_frequency = std::sqrt(k);
    m.damping_ratio = c / (2.0 * std::sqrt(k));
    m.natural_frequency_error = std::sqrt(covariance(k_at, k_at)) / (2.0 * std::sqrt(k));
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(np);
    gradient(c_at) = 1.0 / (2.0 * std::sqrt(k));
    gradient(k_at) = -c / (4.0 * std::pow(k, 1.5));
    m.damping_ratio_error = std::sqrt(std::max(gradient.dot(covariance * gradient), 0.0));
    return m;
  };
  const EmmMode first = mode(k_index, c_index);
  result.natural_frequency = first.natural_frequency;
  result.natural_frequency_error = first.natural_frequency_error;
  result.damping_ratio = first.damping_ratio;
  result.damping_ratio_error = first.damping_ratio_error;
  if (is_spring_mass(options.kind)) {
    result.lever_arm = options.lever_arm;
    result.slosh_mass = result.parameters(2) / (options.lever_arm * options.lever_arm);
  }
  if (options.kind == EmmKind::two_mode_spring_mass) {
    result.second_mode = mode(3, 4);
    result.second_mode.slosh_mass = result.parameters(5) / (options.lever_arm * options.lever_arm);
  }
  const double total_slosh_mass = result.slosh_mass + result.second_mode.slosh_mass;
  result.slosh_mass_on_bound = is_spring_mass(options.kind) &&
                               total_slosh_mass >= (1.0 - kOnBound) * options.maximum_slosh_mass;
  // Two standard errors: a coefficient that small is not distinguished from zero at about 95 %.
  const std::vector<Eigen::Index> input_gains =
      options.kind == EmmKind::spring_mass            ? std::vector<Eigen::Index>{2}
      : options.kind == EmmKind::two_mode_spring_mass ? std::vector<Eigen::Index>{2, 5}
                                                      : std::vector<Eigen::Index>{0, 1};
  bool responds = false;
  std::ostringstream gains;
  for (const Eigen::Index a : input_gains) {
    responds = responds || std::abs(result.parameters(a)) > 2.0 * result.standard_errors(a);
    gains << (gains.tellp() > 0 ? ", " : "") << model.parameter_names[static_cast<std::size_t>(a)]
          << " = " << result.parameters(a) << " +- " << result.standard_errors(a);
  }
  if (!responds) {
    result.degenerate = "the rate's coefficients are within two standard errors of zero (" +
                        gains.str() + "): the model does not respond to the manoeuvre";
  }
  for (std::size_t h = 0; h < data.size(); ++h) {
    result.history_names.push_back(histories[h].name);
    result.fitted_time.push_back(data[h].time);
    const Eigen::VectorXd fitted = collocation.model_output(v, static_cast<int>(h));
    result.fitted_torque.push_back(fitted);
    result.nrmse.push_back(rms(fitted - data[h].measured) / rms(data[h].measured));
  }
  return result;
}

Eigen::VectorXd simulate_emm(EmmKind kind, const Eigen::VectorXd& parameters,
                             const EmmHistory& history, bool fit_initial_state) {
  const BilinearModel model = model_for(kind);
  if (parameters.size() != static_cast<Eigen::Index>(model.parameter_names.size())) {
    throw std::invalid_argument("simulate_emm: expected " +
                                std::to_string(model.parameter_names.size()) + " parameters, got " +
                                std::to_string(parameters.size()));
  }
  const int half_window = automatic_half_window({history}, 0);
  const CollocationHistory data = prepare(history, half_window);
  const Eigen::VectorXd initial = fit_initial_state
                                      ? best_initial_state(model, parameters, data)
                                      : Eigen::VectorXd(Eigen::VectorXd::Zero(model.states));
  return continue_emm(kind, parameters, initial, data.time, data.inputs).torque;
}

int emm_state_count(EmmKind kind) {
  return model_for(kind).states;
}

EmmRun continue_emm(EmmKind kind, const Eigen::VectorXd& parameters, const Eigen::VectorXd& state,
                    const Eigen::VectorXd& time, const Eigen::MatrixXd& inputs) {
  const BilinearModel model = model_for(kind);
  CollocationHistory data;
  data.time = time;
  data.inputs = inputs;
  EmmRun run;
  run.states = detail::simulate_collocation(model, parameters, data, state);
  run.torque = detail::model_output(model, parameters, run.states, data.inputs);
  return run;
}

} // namespace sloshkit::identify
