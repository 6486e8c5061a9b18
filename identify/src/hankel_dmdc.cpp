// Hankel DMD with control over several histories (hankel_dmdc.hpp).
#include "sloshkit/identify/hankel_dmdc.hpp"

#include "dmd_support.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

// Sample k of a history, zero before its first sample (a history starts at rest).
Eigen::VectorXd sample(const Eigen::MatrixXd& data, Eigen::Index k) {
  return k >= 0 ? Eigen::VectorXd(data.row(k).transpose()) : Eigen::VectorXd::Zero(data.cols());
}

// The stacked delays [s_k; s_k-1; ...; s_k-count+1].
Eigen::VectorXd delayed(const Eigen::MatrixXd& data, Eigen::Index k, int count) {
  Eigen::VectorXd out(data.cols() * count);
  for (int i = 0; i < count; ++i) {
    out.segment(i * data.cols(), data.cols()) = sample(data, k - i);
  }
  return out;
}

// RMS of every column over all histories; 1 for a column that is zero throughout (its rows of
// [X; V] are zero and carry no singular value).
template <class Member>
Eigen::VectorXd channel_rms(const std::vector<HankelDmdcHistory>& histories, Member member) {
  const Eigen::Index columns = (histories.front().*member).cols();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(columns);
  double count = 0.0;
  for (const HankelDmdcHistory& h : histories) {
    sum += (h.*member).colwise().squaredNorm().transpose();
    count += static_cast<double>((h.*member).rows());
  }
  Eigen::VectorXd rms = (sum / count).cwiseSqrt();
  for (Eigen::Index c = 0; c < columns; ++c) {
    rms(c) = rms(c) > 0.0 ? rms(c) : 1.0;
  }
  return rms;
}

void check(const std::vector<HankelDmdcHistory>& histories, double dt,
           const HankelDmdcOptions& options) {
  if (histories.empty()) {
    throw std::invalid_argument("Hankel DMDc: no training history");
  }
  if (!(dt > 0.0)) {
    throw std::invalid_argument("Hankel DMDc: the time step dt must be > 0");
  }
  if (options.delays < 1 || options.rank < 0 || !(options.energy > 0.0 && options.energy <= 1.0)) {
    throw std::invalid_argument("Hankel DMDc: delays must be >= 1, rank >= 0 (0: by energy) and "
                                "energy in (0, 1]");
  }
  const Eigen::Index n = histories.front().outputs.cols();
  const Eigen::Index m = histories.front().inputs.cols();
  bool moved = false;
  for (const HankelDmdcHistory& h : histories) {
    if (h.outputs.cols() != n || h.inputs.cols() != m || h.outputs.rows() != h.inputs.rows()) {
      throw std::invalid_argument(
          "Hankel DMDc: a history has " + std::to_string(h.outputs.cols()) + " outputs and " +
          std::to_string(h.inputs.cols()) + " inputs over " + std::to_string(h.outputs.rows()) +
          " and " + std::to_string(h.inputs.rows()) + " samples; expected " + std::to_string(n) +
          " and " + std::to_string(m) + " over equal samples");
    }
    if (!h.outputs.allFinite() || !h.inputs.allFinite()) {
      throw std::invalid_argument("Hankel DMDc: a history holds NaN or infinite values");
    }
    moved = moved || !h.outputs.isZero(0.0);
  }
  if (n == 0 || !moved) {
    throw std::invalid_argument("Hankel DMDc: the outputs are zero in every history; nothing "
                                "to fit");
  }
}

} // namespace

double HankelDmdcModel::spectral_radius() const {
  return eigenvalues.size() > 0 ? eigenvalues.cwiseAbs().maxCoeff() : 0.0;
}

std::string HankelDmdcModel::failure() const {
  if (!state_matrix.allFinite() || !input_matrix.allFinite() || !std::isfinite(fit_error)) {
    return "the fit is not finite (A, B or the fit error is NaN or infinite)";
  }
  if (!(spectral_radius() < 1.0)) {
    std::ostringstream text;
    text << "the fit is unstable: the spectral radius of A is " << spectral_radius() << " >= 1";
    return text.str();
  }
  return "";
}

Eigen::VectorXcd HankelDmdcModel::continuous_eigenvalues() const {
  return detail::continuous_eigenvalues(eigenvalues, dt);
}
Eigen::VectorXd HankelDmdcModel::frequencies_hz() const {
  return detail::frequencies_hz(eigenvalues, dt);
}
Eigen::VectorXd HankelDmdcModel::damping_ratios() const {
  return detail::damping_ratios(eigenvalues, dt);
}

Eigen::MatrixXd HankelDmdcModel::simulate(const Eigen::MatrixXd& u) const {
  if (u.cols() != inputs) {
    throw std::invalid_argument("Hankel DMDc simulate: " + std::to_string(u.cols()) +
                                " inputs given, the model has " + std::to_string(inputs));
  }
  Eigen::MatrixXd y(u.rows(), outputs);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(state_matrix.rows()); // x_-1: at rest
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    x = step(x, delayed(u, k, delays + 1));
    y.row(k) = x.head(outputs).transpose();
  }
  return y;
}

Eigen::VectorXd HankelDmdcModel::step(const Eigen::VectorXd& previous_state,
                                      const Eigen::VectorXd& stacked_inputs) const {
  return state_matrix * previous_state + input_matrix * stacked_inputs; // x_k from x_k-1, v_k-1
}

HankelDmdcModel fit_hankel_dmdc(const std::vector<HankelDmdcHistory>& histories, double dt,
                                const HankelDmdcOptions& options) {
  check(histories, dt, options);
  const int q = options.delays;
  const Eigen::Index n = histories.front().outputs.cols();
  const Eigen::Index m = histories.front().inputs.cols();
  const Eigen::Index states = n * q;
  const Eigen::Index regressors = states + m * (q + 1);
  Eigen::Index columns = 0;
  for (const HankelDmdcHistory& h : histories) {
    columns += h.outputs.rows();
  }
  if (columns < 2 * regressors) {
    throw std::invalid_argument("Hankel DMDc: " + std::to_string(columns) + " samples for " +
                                std::to_string(regressors) +
                                " regressors; need at least twice as many samples");
  }
  const Eigen::VectorXd output_scale = channel_rms(histories, &HankelDmdcHistory::outputs);
  const Eigen::VectorXd input_scale = channel_rms(histories, &HankelDmdcHistory::inputs);
  // One column per sample k of every history: [x_k-1; v_k-1] and x_k, in scaled channels.
  Eigen::MatrixXd omega(regressors, columns);
  Eigen::MatrixXd shifted(states, columns);
  Eigen::Index column = 0;
  for (const HankelDmdcHistory& h : histories) {
    const Eigen::MatrixXd y = h.outputs * output_scale.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd u = h.inputs * input_scale.cwiseInverse().asDiagonal();
    for (Eigen::Index k = 0; k < y.rows(); ++k, ++column) {
      omega.col(column) << delayed(y, k - 1, q), delayed(u, k, q + 1);
      shifted.col(column) = delayed(y, k, q);
    }
  }

  Eigen::BDCSVD<Eigen::MatrixXd> svd(omega, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const int available = detail::numerical_rank(s, omega.rows(), omega.cols());
  int p = options.rank;
  if (p == 0) {
    const double total = s.squaredNorm();
    double held = 0.0;
    while (p < available && held < options.energy * total) {
      held += s(p) * s(p);
      ++p;
    }
  }
  p = std::min(p, available);
  const Eigen::MatrixXd g = detail::truncated_least_squares(svd, shifted, p);
  HankelDmdcModel model;
  model.dt = dt;
  model.delays = q;
  model.outputs = n;
  model.inputs = m;
  model.singular_values = s;
  model.rank = p;
  model.fit_error = (shifted - g * omega).norm() / shifted.norm();
  // Back to physical channels: A = D_y A~ D_y^-1, B = D_y B~ D_u^-1.
  const Eigen::VectorXd state_scale = output_scale.replicate(q, 1);
  const Eigen::VectorXd regressor_input_scale = input_scale.replicate(q + 1, 1);
  model.state_matrix =
      state_scale.asDiagonal() * g.leftCols(states) * state_scale.cwiseInverse().asDiagonal();
  model.input_matrix = state_scale.asDiagonal() * g.rightCols(m * (q + 1)) *
                       regressor_input_scale.cwiseInverse().asDiagonal();
  const Eigen::VectorXcd lambda = model.state_matrix.eigenvalues();
  const std::vector<Eigen::Index> order = detail::frequency_order(lambda);
  model.eigenvalues.resize(lambda.size());
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    model.eigenvalues(i) = lambda(order[static_cast<std::size_t>(i)]);
  }
  return model;
}

} // namespace sloshkit::identify
