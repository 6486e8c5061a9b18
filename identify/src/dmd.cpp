// Exact, forward-backward and total-least-squares DMD with the optimal hard threshold, delay
// embedding, and DMD with control. Equations and references in dmd.hpp.
#include "sloshkit/identify/dmd.hpp"

#include "dmd_support.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshkit::identify {
namespace {

using Complex = std::complex<double>;

void require_data(const Eigen::MatrixXd& data, double dt, const char* what) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument(std::string(what) + ": the time step dt must be > 0");
  }
  if (data.rows() < 3) {
    throw std::invalid_argument(std::string(what) + ": needs at least 3 samples, got " +
                                std::to_string(data.rows()));
  }
  if (!data.allFinite()) {
    throw std::invalid_argument(std::string(what) + ": the data contain NaN or infinite values");
  }
}

} // namespace

Eigen::MatrixXd hankel_embedding(const Eigen::MatrixXd& data, int delays) {
  if (delays < 1 || delays >= data.rows()) {
    throw std::invalid_argument("Hankel embedding: delays must be in [1, samples - 1], got " +
                                std::to_string(delays));
  }
  const Eigen::Index rows = data.rows() - delays + 1;
  Eigen::MatrixXd out(rows, data.cols() * delays);
  for (int d = 0; d < delays; ++d) {
    out.middleCols(d * data.cols(), data.cols()) = data.middleRows(d, rows);
  }
  return out;
}

int optimal_hard_threshold_rank(const Eigen::VectorXd& singular_values, Eigen::Index rows,
                                Eigen::Index cols) {
  if (singular_values.size() == 0) {
    return 0;
  }
  const double beta =
      static_cast<double>(std::min(rows, cols)) / static_cast<double>(std::max(rows, cols));
  const double omega = 0.56 * beta * beta * beta - 0.95 * beta * beta + 1.82 * beta + 1.43;
  std::vector<double> sorted(singular_values.data(),
                             singular_values.data() + singular_values.size());
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double numerical = singular_values(0) * static_cast<double>(std::max(rows, cols)) *
                           std::numeric_limits<double>::epsilon() * 10.0;
  const double threshold = std::max(omega * median, numerical);
  int rank = 0;
  for (Eigen::Index i = 0; i < singular_values.size(); ++i) {
    rank += singular_values(i) > threshold ? 1 : 0;
  }
  return std::max(rank, 1);
}

Eigen::VectorXcd DmdModel::continuous_eigenvalues() const {
  return detail::continuous_eigenvalues(eigenvalues, dt);
}
Eigen::VectorXd DmdModel::frequencies_hz() const {
  return detail::frequencies_hz(eigenvalues, dt);
}
Eigen::VectorXd DmdModel::damping_ratios() const {
  return detail::damping_ratios(eigenvalues, dt);
}

Eigen::MatrixXd DmdModel::reconstruct(Eigen::Index samples) const {
  Eigen::MatrixXd out(samples, features);
  Eigen::VectorXcd power = amplitudes;
  for (Eigen::Index k = 0; k < samples; ++k) {
    out.row(k) = (modes.topRows(features) * power).real().transpose();
    power = power.cwiseProduct(eigenvalues);
  }
  return out;
}

Eigen::MatrixXd DmdModel::predict(const Eigen::MatrixXd& initial_samples,
                                  Eigen::Index samples) const {
  if (initial_samples.rows() != delays || initial_samples.cols() != features) {
    throw std::invalid_argument("DMD predict: needs the first " + std::to_string(delays) +
                                " samples of " + std::to_string(features) + " features");
  }
  Eigen::VectorXcd snapshot(delays * features);
  for (int d = 0; d < delays; ++d) {
    snapshot.segment(d * features, features) = initial_samples.row(d).transpose().cast<Complex>();
  }
  DmdModel shifted = *this;
  shifted.amplitudes = modes.colPivHouseholderQr().solve(snapshot);
  return shifted.reconstruct(samples);
}

DmdModel fit_dmd(const Eigen::MatrixXd& data, double dt, const DmdOptions& options) {
  require_data(data, dt, "DMD");
  const Eigen::MatrixXd embedded =
      options.delays > 1 ? hankel_embedding(data, options.delays) : data;
  // Columns are snapshots from here on.
  const Eigen::Index m = embedded.rows();
  Eigen::MatrixXd x = embedded.topRows(m - 1).transpose();
  Eigen::MatrixXd y = embedded.bottomRows(m - 1).transpose();
  DmdModel model;
  model.dt = dt;
  model.delays = options.delays;
  model.features = data.cols();

  Eigen::BDCSVD<Eigen::MatrixXd> svd(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
  model.singular_values = svd.singularValues();
  const int available = static_cast<int>(svd.nonzeroSingularValues());
  int rank = options.rank > 0
                 ? options.rank
                 : optimal_hard_threshold_rank(model.singular_values, x.rows(), x.cols());
  if (rank > available) {
    throw std::invalid_argument("DMD: rank " + std::to_string(rank) + " exceeds the data's rank " +
                                std::to_string(available) + "; use a smaller rank or more samples");
  }
  model.rank = rank;
  if (options.variant == DmdVariant::total_least_squares) {
    Eigen::MatrixXd stacked(2 * x.rows(), x.cols());
    stacked << x, y;
    Eigen::BDCSVD<Eigen::MatrixXd> joint(stacked, Eigen::ComputeThinV);
    const Eigen::MatrixXd v = joint.matrixV().leftCols(rank);
    const Eigen::MatrixXd projector = v * v.transpose();
    x = x * projector;
    y = y * projector;
    svd.compute(x, Eigen::ComputeThinU | Eigen::ComputeThinV);
  }
  const Eigen::MatrixXd u = svd.matrixU().leftCols(rank);
  const Eigen::MatrixXd v = svd.matrixV().leftCols(rank);
  const Eigen::VectorXd s_inverse = svd.singularValues().head(rank).cwiseInverse();
  const Eigen::MatrixXd y_v_s = y * v * s_inverse.asDiagonal();
  const Eigen::MatrixXd forward = u.transpose() * y_v_s;
  Eigen::MatrixXcd reduced;
  if (options.variant == DmdVariant::forward_backward) {
    const Eigen::MatrixXd x_reduced = u.transpose() * x;
    const Eigen::MatrixXd y_reduced = u.transpose() * y;
    const Eigen::MatrixXd backward =
        x_reduced * y_reduced.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::MatrixXcd product =
        (forward * backward.inverse()).cast<Complex>(); // A_f A_b^-1 ~ A^2
    reduced = product.sqrt();
  } else {
    reduced = forward.cast<Complex>();
  }
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eigen(reduced);
  if (eigen.info() != Eigen::Success) {
    throw std::runtime_error("DMD: the eigenvalue problem of the reduced operator failed");
  }
  const Eigen::VectorXcd lambda = eigen.eigenvalues();
  const std::vector<Eigen::Index> order = detail::frequency_order(lambda);
  model.eigenvalues.resize(rank);
  Eigen::MatrixXcd w(rank, rank);
  for (int i = 0; i < rank; ++i) {
    model.eigenvalues(i) = lambda(order[static_cast<std::size_t>(i)]);
    w.col(i) = eigen.eigenvectors().col(order[static_cast<std::size_t>(i)]);
  }
  // Exact modes for exact and TLS DMD; projected modes U W for forward-backward DMD, whose operator
  // is not Y V S^-1 based.
  model.modes = options.variant == DmdVariant::forward_backward
                    ? Eigen::MatrixXcd(u.cast<Complex>() * w)
                    : Eigen::MatrixXcd(y_v_s.cast<Complex>() * w);
  const Eigen::VectorXcd first = embedded.row(0).transpose().cast<Complex>();
  model.amplitudes = model.modes.colPivHouseholderQr().solve(first);
  // Reconstruction of the whole embedded record.
  Eigen::MatrixXd reconstructed(m, embedded.cols());
  Eigen::VectorXcd power = model.amplitudes;
  for (Eigen::Index k = 0; k < m; ++k) {
    reconstructed.row(k) = (model.modes * power).real().transpose();
    power = power.cwiseProduct(model.eigenvalues);
  }
  model.reconstruction_error = (reconstructed - embedded).norm() / embedded.norm();
  model.fitted_snapshots = m;
  return model;
}

Eigen::VectorXcd DmdcModel::continuous_eigenvalues() const {
  return detail::continuous_eigenvalues(eigenvalues, dt);
}
Eigen::VectorXd DmdcModel::frequencies_hz() const {
  return detail::frequencies_hz(eigenvalues, dt);
}
Eigen::VectorXd DmdcModel::damping_ratios() const {
  return detail::damping_ratios(eigenvalues, dt);
}

Eigen::MatrixXd DmdcModel::simulate(const Eigen::VectorXd& initial_state,
                                    const Eigen::MatrixXd& inputs) const {
  Eigen::MatrixXd out(inputs.rows(), initial_state.size());
  Eigen::VectorXd x = initial_state;
  for (Eigen::Index k = 0; k < inputs.rows(); ++k) {
    out.row(k) = x.transpose();
    x = state_matrix * x + input_matrix * inputs.row(k).transpose();
  }
  return out;
}

DmdcModel fit_dmdc(const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs, double dt,
                   int rank) {
  require_data(states, dt, "DMDc");
  if (inputs.rows() != states.rows()) {
    throw std::invalid_argument("DMDc: states and inputs must have the same number of samples (" +
                                std::to_string(states.rows()) + " vs " +
                                std::to_string(inputs.rows()) + ")");
  }
  if (!inputs.allFinite()) {
    throw std::invalid_argument("DMDc: the inputs contain NaN or infinite values");
  }
  const Eigen::Index n = states.cols();
  const Eigen::Index q = inputs.cols();
  const Eigen::Index m = states.rows() - 1;
  if (m < n + q) {
    throw std::invalid_argument("DMDc: " + std::to_string(m) + " snapshot pairs cannot determine " +
                                std::to_string(n + q) + " columns of [A B]; supply at least " +
                                std::to_string(n + q + 1) + " samples");
  }
  Eigen::MatrixXd omega(n + q, m);
  omega << states.topRows(m).transpose(), inputs.topRows(m).transpose();
  const Eigen::MatrixXd y = states.bottomRows(m).transpose();
  Eigen::BDCSVD<Eigen::MatrixXd> svd(omega, Eigen::ComputeThinU | Eigen::ComputeThinV);
  int p = detail::numerical_rank(svd.singularValues(), omega.rows(), omega.cols());
  if (rank > 0) {
    p = std::min(p, rank);
  }
  DmdcModel model;
  model.dt = dt;
  model.rank = p;
  const Eigen::MatrixXd g = detail::truncated_least_squares(svd, y, p);
  model.state_matrix = g.leftCols(n);
  model.input_matrix = g.rightCols(q);
  model.eigenvalues = model.state_matrix.eigenvalues();
  model.fit_error = (y - g * omega).norm() / y.norm();
  model.fitted_snapshots = m + 1;
  return model;
}

std::string dmd_failure(const Eigen::VectorXcd& eigenvalues, double error,
                        Eigen::Index fitted_snapshots) {
  if (!eigenvalues.allFinite() || !std::isfinite(error)) {
    return "the fit is not finite (an eigenvalue or the fit error is NaN or infinite)";
  }
  const double largest = eigenvalues.size() > 0 ? eigenvalues.cwiseAbs().maxCoeff() : 0.0;
  const double growth =
      std::pow(largest, static_cast<double>(std::max<Eigen::Index>(fitted_snapshots - 1, 0)));
  if (!(growth <= 2.0)) {
    std::ostringstream text;
    text << "the fit is unstable: its largest eigenvalue |lambda| = " << largest << " grows "
         << growth << "-fold over the " << fitted_snapshots << " fitted snapshots (allowed: 2)";
    return text.str();
  }
  return "";
}

std::string DmdModel::failure() const {
  return dmd_failure(eigenvalues, reconstruction_error, fitted_snapshots);
}

std::string DmdcModel::failure() const {
  return dmd_failure(eigenvalues, fit_error, fitted_snapshots);
}

} // namespace sloshkit::identify
