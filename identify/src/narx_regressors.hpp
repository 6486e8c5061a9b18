// The regressor row of the NARX models (private to identify), shared by the polynomial NARX
// (narx.hpp) and the neural NARX (neural_narx.hpp) so that both read their lags the same way.
#pragma once

#include <Eigen/Dense>

namespace sloshkit::identify::detail {

// Row k: the lagged outputs y[k-1] .. y[k-n_y] (lag slowest, output fastest), then the input
// features f[k] .. f[k-n_u+1] (lag slowest, feature fastest). A history starts at rest: a lag
// before its first sample is zero.
void fill_narx_row(const Eigen::MatrixXd& outputs, const Eigen::MatrixXd& features, Eigen::Index k,
                   int output_lags, int input_lags,
                   Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row);

// The same row from the last samples only: past_outputs row i - 1 is y[k-i], recent_features row i
// is f[k-i] (a one-step predictor's window).
void fill_narx_window_row(const Eigen::MatrixXd& past_outputs,
                          const Eigen::MatrixXd& recent_features, int output_lags, int input_lags,
                          Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row);

} // namespace sloshkit::identify::detail
