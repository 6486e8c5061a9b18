// What the DMD models share: a discrete-time model's eigenvalues lambda (one step dt) as continuous
// ones, s = log(lambda) / dt (principal logarithm: frequencies up to the Nyquist frequency), the
// frequency |Im s| / 2 pi in Hz and damping ratio -Re s / |s| of each mode; and the least-squares
// operator G = Y Omega^+ of Y = G Omega through the SVD of Omega truncated to a rank.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace sloshkit::identify::detail {

Eigen::VectorXcd continuous_eigenvalues(const Eigen::VectorXcd& discrete, double dt);
Eigen::VectorXd frequencies_hz(const Eigen::VectorXcd& discrete, double dt);
Eigen::VectorXd damping_ratios(const Eigen::VectorXcd& discrete, double dt);
// Indices of the eigenvalues by frequency |arg lambda|, then by the sign of the imaginary part:
// a reproducible order for reports and model files.
std::vector<Eigen::Index> frequency_order(const Eigen::VectorXcd& discrete);

// Singular values above s_0 max(rows, cols) eps: the numerical rank of a rows x cols matrix.
int numerical_rank(const Eigen::VectorXd& singular_values, Eigen::Index rows, Eigen::Index cols);
// G = Y V_p S_p^-1 U_p^T from the thin SVD U S V^T of Omega.
Eigen::MatrixXd truncated_least_squares(const Eigen::BDCSVD<Eigen::MatrixXd>& svd,
                                        const Eigen::MatrixXd& targets, int rank);

} // namespace sloshkit::identify::detail
