// Hermite-Simpson collocation of a bilinear state-space model: defects, exact derivatives,
// simulation and Gauss-Newton sensitivities. Equations in emm_collocation.hpp.
#include "emm_collocation.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sloshkit::identify::detail {
namespace {

// The node weights with which f enters the two defects of an interval of length H:
// defect 1 (midpoint): -H/8 f_k + H/8 f_k+1; defect 2 (end): -H/6 (f_k + 4 f_m + f_k+1).
struct NodeWeight {
  int node; // 0 = start, 1 = midpoint, 2 = end
  double weight;
};

std::vector<NodeWeight> defect_weights(int defect, double interval) {
  if (defect == 0) {
    return {{0, -interval / 8.0}, {2, interval / 8.0}};
  }
  return {{0, -interval / 6.0}, {1, -4.0 * interval / 6.0}, {2, -interval / 6.0}};
}

// Linear part of the defects in the scaled states: defect 1 = v_m - v_k/2 - v_k+1/2,
// defect 2 = v_k+1 - v_k.
std::vector<NodeWeight> defect_linear(int defect) {
  if (defect == 0) {
    return {{1, 1.0}, {0, -0.5}, {2, -0.5}};
  }
  return {{2, 1.0}, {0, -1.0}};
}

} // namespace

Collocation::Collocation(BilinearModel model, std::vector<CollocationHistory> histories,
                         Eigen::VectorXd parameter_scale, Eigen::VectorXd state_scale,
                         double output_scale)
    : model_(std::move(model)), histories_(std::move(histories)),
      parameter_scale_(std::move(parameter_scale)), state_scale_(std::move(state_scale)),
      output_scale_(output_scale) {
  int offset = parameter_count();
  int rows = 0;
  int observations = 0;
  for (const CollocationHistory& history : histories_) {
    const auto samples = static_cast<int>(history.time.size());
    if (samples < 3 || samples % 2 == 0) {
      throw std::invalid_argument("collocation needs an odd number (>= 3) of samples");
    }
    state_offset_.push_back(offset);
    row_offset_.push_back(rows);
    observation_offset_.push_back(observations);
    offset += samples * model_.states;
    rows += (samples - 1) * model_.states;
    observations += samples;
  }
  variables_ = offset;
  constraints_ = rows;
  observations_ = observations;
}

double Collocation::term_value(const BilinearTerm& term, const double* v, int history,
                               int sample) const {
  double value = term.coefficient;
  if (term.parameter >= 0) {
    value *= parameter_scale_(term.parameter) * v[term.parameter];
  }
  if (term.state >= 0) {
    value *= state_scale_(term.state) * v[state_variable(history, sample, term.state)];
  } else if (term.input >= 0) {
    value *= histories_[static_cast<std::size_t>(history)].inputs(sample, term.input);
  }
  return value;
}

void Collocation::term_jacobian(const BilinearTerm& term, const double* v, int history, int sample,
                                int row, double weight, Triplets& out) const {
  double other = term.coefficient * weight; // the factor not containing the parameter
  if (term.state >= 0) {
    other *= state_scale_(term.state) * v[state_variable(history, sample, term.state)];
  } else if (term.input >= 0) {
    other *= histories_[static_cast<std::size_t>(history)].inputs(sample, term.input);
  }
  if (term.parameter >= 0) {
    out.add(row, term.parameter, parameter_scale_(term.parameter) * other);
  }
  if (term.state >= 0) {
    double factor = term.coefficient * weight * state_scale_(term.state);
    if (term.parameter >= 0) {
      factor *= parameter_scale_(term.parameter) * v[term.parameter];
    }
    out.add(row, state_variable(history, sample, term.state), factor);
  }
}

template <class Visit> void Collocation::for_each_defect(Visit&& visit) const {
  const int nx = model_.states;
  for (std::size_t h = 0; h < histories_.size(); ++h) {
    const CollocationHistory& history = histories_[h];
    const auto intervals = static_cast<int>(history.time.size() - 1) / 2;
    for (int j = 0; j < intervals; ++j) {
      const int first = 2 * j;
      const double interval = history.time(first + 2) - history.time(first);
      for (int defect = 0; defect < 2; ++defect) {
        for (int i = 0; i < nx; ++i) {
          visit(DefectRow{static_cast<int>(h), first, interval, defect, i,
                          row_offset_[h] + (2 * j + defect) * nx + i});
        }
      }
    }
  }
}

void Collocation::constraint_values(const double* v, double* g) const {
  for_each_defect([&](const DefectRow& d) {
    double value = 0.0;
    for (const NodeWeight& linear : defect_linear(d.defect)) {
      value += linear.weight * v[state_variable(d.history, d.first + linear.node, d.state)];
    }
    for (const NodeWeight& node : defect_weights(d.defect, d.interval)) {
      double f = 0.0;
      for (const BilinearTerm& term : model_.derivative[static_cast<std::size_t>(d.state)]) {
        f += term_value(term, v, d.history, d.first + node.node);
      }
      value += node.weight / state_scale_(d.state) * f;
    }
    g[d.row] = value;
  });
}

void Collocation::constraint_jacobian(const double* v, Triplets& out) const {
  for_each_defect([&](const DefectRow& d) {
    for (const NodeWeight& linear : defect_linear(d.defect)) {
      out.add(d.row, state_variable(d.history, d.first + linear.node, d.state), linear.weight);
    }
    for (const NodeWeight& node : defect_weights(d.defect, d.interval)) {
      for (const BilinearTerm& term : model_.derivative[static_cast<std::size_t>(d.state)]) {
        term_jacobian(term, v, d.history, d.first + node.node, d.row,
                      node.weight / state_scale_(d.state), out);
      }
    }
  });
}

Eigen::VectorXd Collocation::residuals(const double* v) const {
  Eigen::VectorXd r(observations_);
  for (std::size_t h = 0; h < histories_.size(); ++h) {
    const CollocationHistory& history = histories_[h];
    for (Eigen::Index k = 0; k < history.time.size(); ++k) {
      double y = 0.0;
      for (const BilinearTerm& term : model_.output) {
        y += term_value(term, v, static_cast<int>(h), static_cast<int>(k));
      }
      r(observation_offset_[h] + k) = (y - history.measured(k)) / output_scale_;
    }
  }
  return r;
}

void Collocation::residual_jacobian(const double* v, Triplets& out) const {
  for (std::size_t h = 0; h < histories_.size(); ++h) {
    for (Eigen::Index k = 0; k < histories_[h].time.size(); ++k) {
      for (const BilinearTerm& term : model_.output) {
        term_jacobian(term, v, static_cast<int>(h), static_cast<int>(k),
                      observation_offset_[h] + static_cast<int>(k), 1.0 / output_scale_, out);
      }
    }
  }
}

double Collocation::objective(const double* v) const {
  return 0.5 * residuals(v).squaredNorm() / observations_;
}

void Collocation::objective_gradient(const double* v, double* gradient) const {
  std::fill(gradient, gradient + variables_, 0.0);
  const Eigen::VectorXd r = residuals(v);
  Triplets jacobian;
  residual_jacobian(v, jacobian);
  for (std::size_t e = 0; e < jacobian.values.size(); ++e) {
    gradient[jacobian.cols[e]] += r(jacobian.rows[e]) * jacobian.values[e] / observations_;
  }
}

void Collocation::hessian(const double* v, double objective_factor, const double* lambda,
                          Triplets& out) const {
  // Constraints: only parameter x state products have second derivatives.
  for_each_defect([&](const DefectRow& d) {
    const double multiplier = lambda == nullptr ? 0.0 : lambda[d.row];
    for (const NodeWeight& node : defect_weights(d.defect, d.interval)) {
      for (const BilinearTerm& term : model_.derivative[static_cast<std::size_t>(d.state)]) {
        if (term.parameter >= 0 && term.state >= 0) {
          out.add(state_variable(d.history, d.first + node.node, term.state), term.parameter,
                  multiplier * node.weight / state_scale_(d.state) * term.coefficient *
                      parameter_scale_(term.parameter) * state_scale_(term.state));
        }
      }
    }
  });
  // Objective: (grad r grad r^T + r Hessian(r)) * factor / n for every observation.
  const double factor = objective_factor / observations_;
  const Eigen::VectorXd r = residuals(v);
  Triplets row_gradient;
  std::vector<std::pair<int, double>> merged;
  for (std::size_t h = 0; h < histories_.size(); ++h) {
    for (Eigen::Index k = 0; k < histories_[h].time.size(); ++k) {
      const auto hi = static_cast<int>(h);
      const auto ki = static_cast<int>(k);
      row_gradient.clear();
      for (const BilinearTerm& term : model_.output) {
        term_jacobian(term, v, hi, ki, 0, 1.0 / output_scale_, row_gradient);
      }
      merged.clear();
      for (std::size_t e = 0; e < row_gradient.cols.size(); ++e) {
        auto found = std::find_if(merged.begin(), merged.end(), [&](const auto& entry) {
          return entry.first == row_gradient.cols[e];
        });
        if (found == merged.end()) {
          merged.emplace_back(row_gradient.cols[e], row_gradient.values[e]);
        } else {
          found->second += row_gradient.values[e];
        }
      }
      for (std::size_t a = 0; a < merged.size(); ++a) {
        for (std::size_t b = 0; b <= a; ++b) {
          const int row = std::max(merged[a].first, merged[b].first);
          const int col = std::min(merged[a].first, merged[b].first);
          out.add(row, col, factor * merged[a].second * merged[b].second);
        }
      }
      const double residual = r(observation_offset_[h] + k);
      for (const BilinearTerm& term : model_.output) {
        if (term.parameter >= 0 && term.state >= 0) {
          out.add(state_variable(hi, ki, term.state), term.parameter,
                  factor * residual * term.coefficient * parameter_scale_(term.parameter) *
                      state_scale_(term.state) / output_scale_);
        }
      }
    }
  }
}

Eigen::VectorXd Collocation::pack(const Eigen::VectorXd& parameters,
                                  const std::vector<Eigen::MatrixXd>& states) const {
  Eigen::VectorXd v(variables_);
  for (int a = 0; a < parameter_count(); ++a) {
    v(a) = parameters(a) / parameter_scale_(a);
  }
  for (std::size_t h = 0; h < histories_.size(); ++h) {
    for (Eigen::Index k = 0; k < states[h].rows(); ++k) {
      for (int i = 0; i < model_.states; ++i) {
        v(state_variable(static_cast<int>(h), static_cast<int>(k), i)) =
            states[h](k, i) / state_scale_(i);
      }
    }
  }
  return v;
}

Eigen::VectorXd Collocation::parameters(const Eigen::VectorXd& v) const {
  return v.head(parameter_count()).cwiseProduct(parameter_scale_);
}

Eigen::VectorXd Collocation::model_output(const Eigen::VectorXd& v, int history) const {
  const Eigen::VectorXd r = residuals(v.data());
  const CollocationHistory& h = histories_[static_cast<std::size_t>(history)];
  return r.segment(observation_offset_[static_cast<std::size_t>(history)], h.time.size()) *
             output_scale_ +
         h.measured;
}

Eigen::MatrixXd Collocation::sensitivity(const Eigen::VectorXd& v) const {
  const int nx = model_.states;
  const int np = parameter_count();
  const auto histories = static_cast<int>(histories_.size());
  const int unknowns = np + nx * histories; // parameters and initial states
  // Column map: theta columns first (parameters, then the initial states of each history), the
  // remaining states compactly after.
  std::vector<int> theta_column(static_cast<std::size_t>(variables_), -1);
  std::vector<int> rest_column(static_cast<std::size_t>(variables_), -1);
  for (int a = 0; a < np; ++a) {
    theta_column[static_cast<std::size_t>(a)] = a;
  }
  int rest = 0;
  for (int h = 0; h < histories; ++h) {
    for (Eigen::Index k = 0; k < histories_[static_cast<std::size_t>(h)].time.size(); ++k) {
      for (int i = 0; i < nx; ++i) {
        const auto variable = static_cast<std::size_t>(state_variable(h, static_cast<int>(k), i));
        if (k == 0) {
          theta_column[variable] = np + h * nx + i;
        } else {
          rest_column[variable] = rest++;
        }
      }
    }
  }
  Triplets jacobian;
  constraint_jacobian(v.data(), jacobian);
  std::vector<Eigen::Triplet<double>> rest_entries;
  Eigen::MatrixXd theta_part = Eigen::MatrixXd::Zero(constraints_, unknowns);
  for (std::size_t e = 0; e < jacobian.values.size(); ++e) {
    const auto col = static_cast<std::size_t>(jacobian.cols[e]);
    if (theta_column[col] >= 0) {
      theta_part(jacobian.rows[e], theta_column[col]) += jacobian.values[e];
    } else {
      rest_entries.emplace_back(jacobian.rows[e], rest_column[col], jacobian.values[e]);
    }
  }
  Eigen::SparseMatrix<double> rest_matrix(constraints_, rest);
  rest_matrix.setFromTriplets(rest_entries.begin(), rest_entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> solver;
  solver.compute(rest_matrix);
  if (solver.info() != Eigen::Success) {
    throw std::runtime_error("EMM fit: the collocation Jacobian is singular at the solution; "
                             "standard errors are undefined (" +
                             solver.lastErrorMessage() + ")");
  }
  const Eigen::MatrixXd state_sensitivity = solver.solve(-theta_part);
  Triplets output_jacobian;
  residual_jacobian(v.data(), output_jacobian);
  Eigen::MatrixXd result = Eigen::MatrixXd::Zero(observations_, unknowns);
  for (std::size_t e = 0; e < output_jacobian.values.size(); ++e) {
    const auto col = static_cast<std::size_t>(output_jacobian.cols[e]);
    if (theta_column[col] >= 0) {
      result(output_jacobian.rows[e], theta_column[col]) += output_jacobian.values[e];
    } else {
      result.row(output_jacobian.rows[e]) +=
          output_jacobian.values[e] * state_sensitivity.row(rest_column[col]);
    }
  }
  return result;
}

namespace {

// x' = F x + g(u) for the physical parameters.
void linear_form(const BilinearModel& model, const Eigen::VectorXd& parameters,
                 Eigen::MatrixXd& state_matrix) {
  state_matrix = Eigen::MatrixXd::Zero(model.states, model.states);
  for (int i = 0; i < model.states; ++i) {
    for (const BilinearTerm& term : model.derivative[static_cast<std::size_t>(i)]) {
      if (term.state >= 0) {
        state_matrix(i, term.state) +=
            term.coefficient * (term.parameter >= 0 ? parameters(term.parameter) : 1.0);
      }
    }
  }
}

Eigen::VectorXd forcing(const BilinearModel& model, const Eigen::VectorXd& parameters,
                        const Eigen::MatrixXd& inputs, Eigen::Index sample) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model.states);
  for (int i = 0; i < model.states; ++i) {
    for (const BilinearTerm& term : model.derivative[static_cast<std::size_t>(i)]) {
      if (term.state >= 0) {
        continue;
      }
      double value = term.coefficient * (term.parameter >= 0 ? parameters(term.parameter) : 1.0);
      if (term.input >= 0) {
        value *= inputs(sample, term.input);
      }
      g(i) += value;
    }
  }
  return g;
}

} // namespace

Eigen::MatrixXd simulate_collocation(const BilinearModel& model, const Eigen::VectorXd& parameters,
                                     const CollocationHistory& history,
                                     const Eigen::VectorXd& initial_state) {
  const int nx = model.states;
  const Eigen::Index samples = history.time.size();
  Eigen::MatrixXd state_matrix;
  linear_form(model, parameters, state_matrix);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(nx, nx);
  Eigen::MatrixXd states(samples, nx);
  states.row(0) = initial_state.transpose();
  double factored_interval = -1.0;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  for (Eigen::Index first = 0; first + 2 < samples; first += 2) {
    const double interval = history.time(first + 2) - history.time(first);
    if (std::abs(interval - factored_interval) > 1e-12 * interval) {
      // Unknowns [x_m; x_k+1] of the two Hermite-Simpson defects, linear for fixed parameters.
      Eigen::MatrixXd system(2 * nx, 2 * nx);
      system << identity, -0.5 * identity + interval / 8.0 * state_matrix,
          -4.0 * interval / 6.0 * state_matrix, identity - interval / 6.0 * state_matrix;
      lu.compute(system);
      factored_interval = interval;
    }
    const Eigen::VectorXd x = states.row(first).transpose();
    const Eigen::VectorXd g0 = forcing(model, parameters, history.inputs, first);
    const Eigen::VectorXd gm = forcing(model, parameters, history.inputs, first + 1);
    const Eigen::VectorXd g1 = forcing(model, parameters, history.inputs, first + 2);
    Eigen::VectorXd rhs(2 * nx);
    rhs.head(nx) = 0.5 * x + interval / 8.0 * (state_matrix * x + g0 - g1);
    rhs.tail(nx) = x + interval / 6.0 * (state_matrix * x + g0 + 4.0 * gm + g1);
    const Eigen::VectorXd solution = lu.solve(rhs);
    states.row(first + 1) = solution.head(nx).transpose();
    states.row(first + 2) = solution.tail(nx).transpose();
  }
  return states;
}

Eigen::VectorXd model_output(const BilinearModel& model, const Eigen::VectorXd& parameters,
                             const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(states.rows());
  for (Eigen::Index k = 0; k < states.rows(); ++k) {
    for (const BilinearTerm& term : model.output) {
      double value = term.coefficient * (term.parameter >= 0 ? parameters(term.parameter) : 1.0);
      if (term.state >= 0) {
        value *= states(k, term.state);
      } else if (term.input >= 0) {
        value *= inputs(k, term.input);
      }
      y(k) += value;
    }
  }
  return y;
}

} // namespace sloshkit::identify::detail
