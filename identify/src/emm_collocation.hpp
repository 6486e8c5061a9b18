// Hermite-Simpson direct collocation of a state-space model that is bilinear in its coefficients
// and states (private to identify). Used by the EMM output-error fit: constraint values, exact
// sparse Jacobian and Hessian, residuals, a sequential simulator and Gauss-Newton sensitivities.
//
// Separated Hermite-Simpson on [t_k, t_k+1] with midpoint m (Betts 2010, eq. 4.103-4.104):
//   x_m  = (x_k + x_k+1)/2 + H/8 (f_k - f_k+1)
//   x_k+1 = x_k + H/6 (f_k + 4 f_m + f_k+1)
// Unknowns are scaled, physical = scale * unknown, so that they are all of order one.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshkit::identify::detail {

// coefficient * (parameter p_a, or 1) * (state x_b, input u_c, or 1)
struct BilinearTerm {
  double coefficient = 1.0;
  int parameter = -1;
  int state = -1;
  int input = -1;
};

struct BilinearModel {
  std::vector<std::string> parameter_names;
  std::vector<double> parameter_lower_bounds; // -inf for a free coefficient
  int states = 0;
  int inputs = 0;
  std::vector<std::vector<BilinearTerm>> derivative; // x_i' = sum of terms, one list per state
  std::vector<BilinearTerm> output;                  // y = sum of terms
};

struct CollocationHistory {
  Eigen::VectorXd time;     // odd number of samples; odd samples are interval midpoints
  Eigen::MatrixXd inputs;   // samples x inputs
  Eigen::VectorXd measured; // y measured at every sample
};

struct Triplets {
  std::vector<int> rows;
  std::vector<int> cols;
  std::vector<double> values;
  void add(int row, int col, double value) {
    rows.push_back(row);
    cols.push_back(col);
    values.push_back(value);
  }
  void clear() {
    rows.clear();
    cols.clear();
    values.clear();
  }
};

class Collocation {
 public:
  Collocation(BilinearModel model, std::vector<CollocationHistory> histories,
              Eigen::VectorXd parameter_scale, Eigen::VectorXd state_scale, double output_scale);

  int variables() const { return variables_; }
  int constraints() const { return constraints_; }
  int observations() const { return observations_; }
  int parameter_count() const { return static_cast<int>(model_.parameter_names.size()); }
  const BilinearModel& model() const { return model_; }
  int histories() const { return static_cast<int>(state_offset_.size()); }
  int state_variable(int history, int sample, int state) const {
    return state_offset_[static_cast<std::size_t>(history)] + sample * model_.states + state;
  }

  void constraint_values(const double* v, double* g) const;
  void constraint_jacobian(const double* v, Triplets& out) const;
  // Scaled residuals (y - y_measured) / output_scale, stacked over the histories.
  Eigen::VectorXd residuals(const double* v) const;
  void residual_jacobian(const double* v, Triplets& out) const;
  // Lower triangle of objective_factor * Hessian(1/2 |r|^2 / n) + sum lambda_i Hessian(g_i).
  void hessian(const double* v, double objective_factor, const double* lambda, Triplets& out) const;
  double objective(const double* v) const;
  void objective_gradient(const double* v, double* gradient) const;

  // Scaled unknowns for physical parameters and physical state trajectories.
  Eigen::VectorXd pack(const Eigen::VectorXd& parameters,
                       const std::vector<Eigen::MatrixXd>& states) const;
  Eigen::VectorXd parameters(const Eigen::VectorXd& v) const;
  Eigen::VectorXd model_output(const Eigen::VectorXd& v, int history) const;

  // Gauss-Newton Jacobian of the scaled residuals with respect to the scaled parameters and initial
  // states (the states at later samples follow through the collocation equations).
  Eigen::MatrixXd sensitivity(const Eigen::VectorXd& v) const;

 private:
  // One defect equation: state `state`'s defect `defect` (0: midpoint, 1: end) on the interval of
  // history `history` that starts at sample `first` and lasts `interval` s; `row` is its
  // constraint index.
  struct DefectRow {
    int history;
    int first;
    double interval;
    int defect;
    int state;
    int row;
  };
  // Calls visit(const DefectRow&) for every defect equation, in constraint order.
  template <class Visit> void for_each_defect(Visit&& visit) const;

  double term_value(const BilinearTerm& term, const double* v, int history, int sample) const;
  // Adds d(weight * term)/dv to row `row`.
  void term_jacobian(const BilinearTerm& term, const double* v, int history, int sample, int row,
                     double weight, Triplets& out) const;

  BilinearModel model_;
  std::vector<CollocationHistory> histories_;
  Eigen::VectorXd parameter_scale_;
  Eigen::VectorXd state_scale_;
  double output_scale_;
  std::vector<int> state_offset_;
  std::vector<int> row_offset_;
  std::vector<int> observation_offset_;
  int variables_ = 0;
  int constraints_ = 0;
  int observations_ = 0;
};

// Sequential Hermite-Simpson simulation of the model with physical parameters from the initial
// state x0: returns the states (samples x states) at every sample of the history.
Eigen::MatrixXd simulate_collocation(const BilinearModel& model, const Eigen::VectorXd& parameters,
                                     const CollocationHistory& history,
                                     const Eigen::VectorXd& initial_state);
Eigen::VectorXd model_output(const BilinearModel& model, const Eigen::VectorXd& parameters,
                             const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs);

} // namespace sloshkit::identify::detail
