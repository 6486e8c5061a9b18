// Output-error fit of the three-axis nonlinear EMM (nonlinear_emm.hpp): simulation and least
// squares, solved with Ipopt on the scaled parameters with the Gauss-Newton Hessian, and the
// Gauss-Newton standard errors.
#include "sloshkit/identify/nonlinear_emm.hpp"

#include "ipopt_support.hpp"

#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::identify {
namespace {

constexpr int kCount = NonlinearEmmParameters::count;
constexpr int kMinimumSamples = 21;

bool has_force(const NonlinearEmmHistory& h) {
  return h.force.size() > 0;
}

// The scaled least-squares problem: unknowns v with physical parameters scale .* v, residuals
// (model - measured) / (RMS of that channel in that history x sqrt(samples)), stacked over
// histories, channels and samples, so that the objective is the sum of the squared NRMSE of every
// fitted channel of every history (what the held-out scores measure), whatever its amplitude and
// length. The channels are Gamma_s about the history's fitted axes and, when every history has
// it, F_s x, y, z; a channel that is zero in a history is left out there.
class Residuals {
 public:
  Residuals(const std::vector<NonlinearEmmHistory>& histories, double total_mass,
            Eigen::VectorXd scale)
      : histories_(histories), total_mass_(total_mass), scale_(std::move(scale)) {
    const bool with_force = std::all_of(histories_.begin(), histories_.end(),
                                        [](const NonlinearEmmHistory& h) { return has_force(h); });
    for (const NonlinearEmmHistory& h : histories_) {
      const double samples = static_cast<double>(h.time.size());
      std::vector<Channel> channels;
      for (int c = 0; c < 6; ++c) {
        const bool fitted = c < 3 ? h.fitted_axes.find("xyz"[c]) != std::string::npos : with_force;
        if (!fitted) {
          continue;
        }
        const double rms =
            (c < 3 ? h.torque.col(c) : h.force.col(c - 3)).norm() / std::sqrt(samples);
        if (rms > 0.0) {
          channels.push_back({c, 1.0 / (rms * std::sqrt(samples))});
          count_ += h.time.size();
          torque_channels_ += c < 3 ? 1 : 0;
        }
      }
      channels_.push_back(channels);
    }
    if (torque_channels_ == 0) {
      throw std::invalid_argument("nonlinear EMM fit: the measured torque is zero on every fitted "
                                  "axis of every history; there is nothing to fit");
    }
  }

  Eigen::Index count() const { return count_; }
  // The number of fitted channels over all histories: the objective is 1/2 their mean NRMSE^2.
  double channels() const {
    std::size_t n = 0;
    for (const std::vector<Channel>& c : channels_) {
      n += c.size();
    }
    return static_cast<double>(n);
  }
  NonlinearEmmParameters physical(const Eigen::VectorXd& v) const {
    return NonlinearEmmParameters::from_vector(scale_.cwiseProduct(v));
  }

  Eigen::VectorXd operator()(const Eigen::VectorXd& v) const {
    const NonlinearEmmParameters p = physical(v);
    Eigen::VectorXd r(count_);
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < histories_.size(); ++i) {
      const NonlinearEmmHistory& h = histories_[i];
      const NonlinearEmmResponse response = simulate_nonlinear_emm(p, total_mass_, h);
      for (const Channel& channel : channels_[i]) {
        const int c = channel.index;
        const auto model = c < 3 ? response.slosh_torque.col(c) : response.slosh_force.col(c - 3);
        const auto measured = c < 3 ? h.torque.col(c) : h.force.col(c - 3);
        r.segment(row, h.time.size()) = (model - measured) * channel.weight;
        row += h.time.size();
      }
    }
    return r;
  }

  // Central differences: the step 1e-6 of the order-one unknowns leaves a truncation error of
  // order 1e-12 and a round-off error of order 1e-16 / 1e-6 = 1e-10 relative.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& v, const std::vector<bool>& fixed) const {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(count_, kCount);
    for (int i = 0; i < kCount; ++i) {
      if (fixed[static_cast<std::size_t>(i)]) {
        continue;
      }
      const double step = 1e-6 * std::max(1.0, std::abs(v(i)));
      Eigen::VectorXd plus = v;
      Eigen::VectorXd minus = v;
      plus(i) += step;
      minus(i) -= step;
      j.col(i) = ((*this)(plus) - (*this)(minus)) / (2.0 * step);
    }
    return j;
  }

 private:
  const std::vector<NonlinearEmmHistory>& histories_;
  double total_mass_;
  Eigen::VectorXd scale_;
  struct Channel {
    int index; // 0-2: Gamma_s x, y, z; 3-5: F_s x, y, z
    double weight;
  };
  std::vector<std::vector<Channel>> channels_; // per history
  Eigen::Index count_ = 0;
  int torque_channels_ = 0;
};

class LeastSquaresProblem final : public Ipopt::TNLP {
 public:
  LeastSquaresProblem(const Residuals& residuals, Eigen::VectorXd start, Eigen::VectorXd lower,
                      Eigen::VectorXd upper, std::vector<bool> fixed)
      : residuals_(residuals), start_(std::move(start)), lower_(std::move(lower)),
        upper_(std::move(upper)), fixed_(std::move(fixed)) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = kCount;
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = kCount * (kCount + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number*, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = lower_(i);
      x_u[i] = upper_(i);
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    std::copy(start_.data(), start_.data() + n, x);
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& value) override {
    const Eigen::VectorXd& r = residual_at(x, n);
    value = 0.5 * r.squaredNorm() / residuals_.channels();
    return std::isfinite(value);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    const Eigen::VectorXd& r = residual_at(x, n);
    const Eigen::VectorXd g = jacobian_at(x, n).transpose() * r / residuals_.channels();
    std::copy(g.data(), g.data() + n, grad);
    return g.allFinite();
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Number*) override {
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;
  }

  // The Gauss-Newton Hessian J^T J / n of the objective (lower triangle, row by row).
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number objective_factor,
              Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* rows,
              Ipopt::Index* cols, Ipopt::Number* values) override {
    int k = 0;
    if (values == nullptr) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j, ++k) {
          rows[k] = i;
          cols[k] = j;
        }
      }
      return true;
    }
    const Eigen::MatrixXd& jac = jacobian_at(x, n);
    const Eigen::MatrixXd h = objective_factor * jac.transpose() * jac / residuals_.channels();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j, ++k) {
        values[k] = h(i, j);
      }
    }
    return h.allFinite();
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  const Eigen::VectorXd& solution() const { return solution_; }

 private:
  const Eigen::VectorXd& residual_at(const Ipopt::Number* x, Ipopt::Index n) {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    if (residual_point_.size() != n || residual_point_ != v) {
      residual_point_ = v;
      residual_ = residuals_(residual_point_);
    }
    return residual_;
  }
  const Eigen::MatrixXd& jacobian_at(const Ipopt::Number* x, Ipopt::Index n) {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    if (jacobian_point_.size() != n || jacobian_point_ != v) {
      jacobian_point_ = v;
      jacobian_ = residuals_.jacobian(jacobian_point_, fixed_);
    }
    return jacobian_;
  }

  const Residuals& residuals_;
  Eigen::VectorXd start_, lower_, upper_;
  std::vector<bool> fixed_;
  Eigen::VectorXd residual_point_, residual_, jacobian_point_;
  Eigen::MatrixXd jacobian_;
  Eigen::VectorXd solution_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
};

void check_histories(const std::vector<NonlinearEmmHistory>& histories) {
  if (histories.empty()) {
    throw std::invalid_argument("nonlinear EMM fit: no histories given");
  }
  for (const NonlinearEmmHistory& h : histories) {
    const Eigen::Index n = h.time.size();
    const std::string name = "nonlinear EMM fit: history '" + h.name + "'";
    if (h.torque.rows() != n || h.torque.cols() != 3) {
      throw std::invalid_argument(name + ": the torque must have " + std::to_string(n) +
                                  " rows (the samples) of 3 columns (x, y, z)");
    }
    if (n < kMinimumSamples) {
      throw std::invalid_argument(name + " has " + std::to_string(n) +
                                  " samples; the fit needs at least " +
                                  std::to_string(kMinimumSamples));
    }
    if (has_force(h) && (h.force.rows() != n || h.force.cols() != 3)) {
      throw std::invalid_argument(name + ": the force must have " + std::to_string(n) +
                                  " rows (the samples) of 3 columns (x, y, z), or none");
    }
    if (!h.torque.allFinite() || !h.force.allFinite()) {
      throw std::invalid_argument(name + ": the torque contains NaN or infinite values");
    }
    const double dt = (h.time(n - 1) - h.time(0)) / static_cast<double>(n - 1);
    for (Eigen::Index k = 1; k < n; ++k) {
      if (std::abs(h.time(k) - h.time(k - 1) - dt) > 1e-6 * dt) {
        throw std::invalid_argument(name + " is not uniformly sampled near t = " +
                                    std::to_string(h.time(k)) + " s; resample it");
      }
    }
  }
}

struct Solution {
  Eigen::VectorXd point;
  std::string status;
  bool converged = false;
  int iterations = 0;
};

Solution solve(const Residuals& residuals, const Eigen::VectorXd& start,
               const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
               const std::vector<bool>& fixed, const NonlinearEmmFitOptions& options) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = detail::ipopt_application(
      {options.tolerance, options.max_iterations, options.print_level, false}, "nonlinear EMM fit");
  Ipopt::SmartPtr<LeastSquaresProblem> problem =
      new LeastSquaresProblem(residuals, start, lower, upper, fixed);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(problem);
  Solution solution;
  solution.status = detail::ipopt_status_text(status);
  solution.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (!solution.converged && status != Ipopt::Maximum_Iterations_Exceeded &&
      status != Ipopt::Search_Direction_Becomes_Too_Small) {
    throw std::runtime_error("nonlinear EMM fit: Ipopt failed with " + solution.status +
                             "; check the histories (units, the torque columns) and the start");
  }
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app->Statistics();
  if (Ipopt::IsValid(statistics)) {
    solution.iterations = statistics->IterationCount();
  }
  solution.point = problem->solution();
  return solution;
}

} // namespace

NonlinearEmmFit fit_nonlinear_emm(const std::vector<NonlinearEmmHistory>& histories,
                                  const NonlinearEmmFitOptions& options) {
  check_histories(histories);
  const bool with_force = std::all_of(histories.begin(), histories.end(), has_force);
  if (options.fit_rest_position && !with_force) {
    throw std::invalid_argument(
        "nonlinear EMM fit: fitting the rest position needs the slosh force of every history "
        "(from the torque alone only m_s |r_0|^2 is determined); give the forces or hold r_0");
  }
  const NonlinearEmmParameters& start = options.start;
  if (!(options.maximum_slosh_mass > 0.0) || !(options.total_mass > options.maximum_slosh_mass)) {
    throw std::invalid_argument(
        "nonlinear EMM fit: needs 0 < maximum slosh mass < total mass, got " +
        std::to_string(options.maximum_slosh_mass) + " kg and " +
        std::to_string(options.total_mass) + " kg");
  }
  if (!(options.maximum_non_rotating_inertia.minCoeff() >= 0.0) ||
      !options.maximum_non_rotating_inertia.allFinite()) {
    throw std::invalid_argument("nonlinear EMM fit: the maximum non-rotating inertias must be >= 0 "
                                "kg m^2");
  }
  if (!(start.slosh_mass > 0.0) || !(start.slosh_mass <= options.maximum_slosh_mass) ||
      !(start.natural_frequency.minCoeff() > 0.0) || !(start.damping_ratio.minCoeff() >= 0.0) ||
      !(start.non_rotating_inertia.minCoeff() >= 0.0) ||
      !(start.non_rotating_inertia.array() <= options.maximum_non_rotating_inertia.array()).all() ||
      !start.to_vector().allFinite()) {
    throw std::invalid_argument("nonlinear EMM fit: the start needs 0 < m_s <= the maximum slosh "
                                "mass, w_i > 0, zeta_i >= 0 and D_i within its bounds");
  }
  // Scales: the start's magnitudes, so that the unknowns start at order one; a damping ratio or an
  // inertia starting at zero is scaled by 0.05 and by m_s |r_0|^2 / 10 (a tenth of the slosh
  // mass's own inertia about O), a rest position at O by 0.1 m.
  const Eigen::VectorXd p0 = start.to_vector();
  Eigen::VectorXd scale = p0.cwiseAbs();
  const double inertia_scale =
      std::max(0.1 * start.slosh_mass * start.rest_position.squaredNorm(), 1e-9);
  for (int i = 0; i < kCount; ++i) {
    if (!(scale(i) > 0.0)) {
      scale(i) = i < 7 ? 0.05 : i < 10 ? 0.1 : inertia_scale;
    }
  }
  if (start.rest_position.norm() > 0.0) {
    scale.segment<3>(7).setConstant(start.rest_position.norm());
  }
  const Residuals residuals(histories, options.total_mass, scale);

  const double infinity = 1e19; // Ipopt's default nlp_upper_bound_inf
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(kCount, -infinity);
  Eigen::VectorXd upper = Eigen::VectorXd::Constant(kCount, infinity);
  // m_s: kept 1e-4 of its scale above zero, so the central differences stay at positive mass.
  lower(0) = 1e-4;
  upper(0) = options.maximum_slosh_mass / scale(0);
  lower.segment<3>(1).setConstant(1e-4);
  lower.segment<3>(4).setZero();
  lower.segment<3>(10).setZero();
  upper.segment<3>(10) = options.maximum_non_rotating_inertia.cwiseQuotient(scale.segment<3>(10));
  std::vector<bool> fixed(kCount, false);
  const Eigen::VectorXd v0 = p0.cwiseQuotient(scale);
  if (!options.fit_rest_position) {
    for (int i = 7; i < 10; ++i) {
      lower(i) = upper(i) = v0(i);
      fixed[static_cast<std::size_t>(i)] = true;
    }
  }

  // Two stages when r_0 is fitted: first with r_0 held at its start (the tank centre a case
  // gives), then everything free from there. Started with everything free, Ipopt tends to move
  // r_0 through the tank's axis towards the mirror solution, where the bound above stops it.
  NonlinearEmmFit fit;
  Eigen::VectorXd v = v0;
  std::vector<bool> rest_fixed = fixed;
  Eigen::VectorXd rest_lower = lower;
  Eigen::VectorXd rest_upper = upper;
  for (int i = 7; i < 10; ++i) {
    rest_fixed[static_cast<std::size_t>(i)] = true;
    rest_lower(i) = rest_upper(i) = v0(i);
  }
  const bool two_stages = options.fit_rest_position;
  if (two_stages) {
    const Solution first = solve(residuals, v, rest_lower, rest_upper, rest_fixed, options);
    fit.iterations += first.iterations;
    v = first.point;
  }
  const Solution last = solve(residuals, v, lower, upper, fixed, options);
  fit.iterations += last.iterations;
  fit.ipopt_status = last.status;
  fit.converged = last.converged;
  v = last.point;
  fit.parameters = residuals.physical(v);

  // Gauss-Newton covariance of the free parameters, in scaled units, then physical.
  const Eigen::VectorXd r = residuals(v);
  const Eigen::MatrixXd jacobian = residuals.jacobian(v, fixed);
  const auto free_count = static_cast<Eigen::Index>(std::count(fixed.begin(), fixed.end(), false));
  const double variance =
      r.squaredNorm() / std::max(static_cast<double>(r.size() - free_count), 1.0);
  const Eigen::MatrixXd covariance =
      variance *
      (jacobian.transpose() * jacobian).completeOrthogonalDecomposition().pseudoInverse();
  fit.standard_errors = covariance.diagonal().cwiseMax(0.0).cwiseSqrt().cwiseProduct(scale);
  fit.objective = 0.5 * r.squaredNorm() / residuals.channels();

  Eigen::Vector3d square_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_square_sum = Eigen::Vector3d::Zero();
  Eigen::Index samples = 0;
  for (const NonlinearEmmHistory& h : histories) {
    const NonlinearEmmResponse response =
        simulate_nonlinear_emm(fit.parameters, options.total_mass, h);
    fit.history_names.push_back(h.name);
    fit.fitted_torque.push_back(response.slosh_torque);
    square_sum += (response.slosh_torque - h.torque).colwise().squaredNorm().transpose();
    if (with_force) {
      force_square_sum += (response.slosh_force - h.force).colwise().squaredNorm().transpose();
    }
    samples += h.time.size();
  }
  fit.residual_std = (square_sum / static_cast<double>(samples)).cwiseSqrt();
  fit.fitted_force = with_force;
  fit.force_residual_std = (force_square_sum / static_cast<double>(samples)).cwiseSqrt();
  return fit;
}

} // namespace sloshkit::identify
