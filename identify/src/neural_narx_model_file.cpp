// The neural NARX model file (neural_narx.hpp).
#include "sloshkit/identify/neural_narx.hpp"

#include <ostream>

namespace sloshkit::identify {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    text += (text.empty() ? "" : ",") + name;
  }
  return text;
}

} // namespace

void write_neural_narx_model_file(std::ostream& out, const NeuralNarxModel& model,
                                  double sample_step) {
  const Eigen::IOFormat csv(Eigen::FullPrecision, Eigen::DontAlignCols, ",", "\n");
  const auto block = [&](const char* name, const auto& matrix) {
    out << "# " << name << ": " << matrix.rows() << " x " << matrix.cols() << "\n"
        << matrix.format(csv) << "\n";
  };
  out << "# neural NARX (neural_narx.hpp): (y[k] - m_y) / s_y = W2 tanh(W1 z[k] + b1) + b2"
      << (model.linear_skip ? " + L z[k]" : "") << ", z[k] = (r[k] - m_r) / s_r,\n"
      << "# r[k] = [y[k-1]; ...; y[k-n_y]; u[k]; ...; u[k-n_u+1]], zero before the first sample "
         "(from rest); m_r, s_r: m_y, s_y and m_u, s_u repeated per lag\n"
      << "# sample step " << sample_step << " s, output lags n_y = " << model.output_lags
      << ", input lags n_u = " << model.input_lags << ", hidden units "
      << model.hidden_weights.rows() << "\n# outputs y: " << joined(model.output_names)
      << "\n# inputs u: " << joined(model.input_names) << "\n";
  block("m_y", model.output_mean.transpose());
  block("s_y", model.output_scale.transpose());
  block("m_u", model.input_mean.transpose());
  block("s_u", model.input_scale.transpose());
  block("W1", model.hidden_weights);
  block("b1", model.hidden_bias.transpose());
  block("W2", model.output_weights);
  block("b2", model.output_bias.transpose());
  if (model.linear_skip) {
    block("L", model.skip_weights);
  }
}

} // namespace sloshkit::identify
