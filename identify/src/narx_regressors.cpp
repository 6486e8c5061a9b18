// The NARX regressor row (narx_regressors.hpp).
#include "narx_regressors.hpp"

namespace sloshkit::identify::detail {
namespace {

// The column order, in one place: output(i, c) is y_c[k-i] for i = 1 .. n_y, feature(i, j) is
// f_j[k-i] for i = 0 .. n_u - 1.
template <class Output, class Feature>
void fill_row(Eigen::Index outputs, Eigen::Index features, int output_lags, int input_lags,
              const Output& output, const Feature& feature,
              Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) {
  Eigen::Index column = 0;
  for (int i = 1; i <= output_lags; ++i) {
    for (Eigen::Index c = 0; c < outputs; ++c) {
      row(column++) = output(i, c);
    }
  }
  for (int i = 0; i < input_lags; ++i) {
    for (Eigen::Index j = 0; j < features; ++j) {
      row(column++) = feature(i, j);
    }
  }
}

} // namespace

void fill_narx_row(const Eigen::MatrixXd& outputs, const Eigen::MatrixXd& features, Eigen::Index k,
                   int output_lags, int input_lags,
                   Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) {
  fill_row(
      outputs.cols(), features.cols(), output_lags, input_lags,
      [&](int i, Eigen::Index c) { return k - i >= 0 ? outputs(k - i, c) : 0.0; },
      [&](int i, Eigen::Index j) { return k - i >= 0 ? features(k - i, j) : 0.0; }, row);
}

void fill_narx_window_row(const Eigen::MatrixXd& past_outputs,
                          const Eigen::MatrixXd& recent_features, int output_lags, int input_lags,
                          Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) {
  fill_row(
      past_outputs.cols(), recent_features.cols(), output_lags, input_lags,
      [&](int i, Eigen::Index c) { return past_outputs(i - 1, c); },
      [&](int i, Eigen::Index j) { return recent_features(i, j); }, row);
}

} // namespace sloshkit::identify::detail
