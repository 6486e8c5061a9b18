// The NARX slosh plant (narx_plant.hpp).
#include "narx_plant.hpp"

#include "sloshkit/coupling/checkpoint_io.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace sloshkit::cli {
namespace {

const std::vector<std::string> kOutputNames{"gamma_s_x", "gamma_s_y", "gamma_s_z"};
const std::vector<std::string> kInputNames{"omega_x",     "omega_y",     "omega_z",
                                           "omega_dot_x", "omega_dot_y", "omega_dot_z"};

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

// Index of each name in `allowed`; throws naming the first that is not there or repeats.
std::vector<int> indices_in(const std::vector<std::string>& names,
                            const std::vector<std::string>& allowed, const std::string& what) {
  std::vector<int> indices;
  for (const std::string& name : names) {
    const auto at = std::find(allowed.begin(), allowed.end(), name);
    if (at == allowed.end()) {
      throw std::invalid_argument("the model's " + what + " '" + name +
                                  "' is not one the NARX plant supplies (" + listed(allowed) + ")");
    }
    const int index = static_cast<int>(at - allowed.begin());
    if (std::find(indices.begin(), indices.end(), index) != indices.end()) {
      throw std::invalid_argument("the model's " + what + " '" + name + "' appears twice");
    }
    indices.push_back(index);
  }
  return indices;
}

} // namespace

NarxPlant::NarxPlant(identify::NarxModel model, double sample_step,
                     const coupling::FrozenLiquid& liquid)
    : model_(std::move(model)), sample_step_(sample_step), liquid_(liquid) {
  if (!(sample_step_ > 0.0) || !std::isfinite(sample_step_)) {
    throw std::invalid_argument("the model's sample step must be > 0 s");
  }
  output_axes_ = indices_in(model_.output_names, kOutputNames, "output");
  input_sources_ = indices_in(model_.input_names, kInputNames, "input");
  if (output_axes_.empty()) {
    throw std::invalid_argument("the model has no output");
  }
  if (!model_.stable()) {
    throw std::invalid_argument("the model's output recursion is unstable (spectral radius " +
                                std::to_string(model_.spectral_radius) + " >= 1)");
  }
  rest_.outputs =
      Eigen::MatrixXd::Zero(model_.output_lags, static_cast<Eigen::Index>(output_axes_.size()));
  rest_.inputs =
      Eigen::MatrixXd::Zero(model_.input_lags, static_cast<Eigen::Index>(input_sources_.size()));
  accepted_ = rest_;
  trial_ = rest_;
}

Eigen::RowVectorXd NarxPlant::inputs_of(const vof::FrameMotion& motion) const {
  Eigen::RowVectorXd u(static_cast<Eigen::Index>(input_sources_.size()));
  for (std::size_t j = 0; j < input_sources_.size(); ++j) {
    const int source = input_sources_[j];
    u(static_cast<Eigen::Index>(j)) =
        source < 3 ? motion.angular_velocity(source) : motion.angular_acceleration(source - 3);
  }
  return u;
}

Eigen::Vector3d NarxPlant::torque_of(const Eigen::RowVectorXd& outputs) const {
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < output_axes_.size(); ++c) {
    torque(output_axes_[c]) = outputs(static_cast<Eigen::Index>(c));
  }
  return torque;
}

NarxPlant::Window NarxPlant::advanced(const Window& past, const vof::FrameMotion& motion) const {
  Window next;
  next.inputs.resize(past.inputs.rows(), past.inputs.cols());
  next.inputs.row(0) = inputs_of(motion);
  next.inputs.bottomRows(past.inputs.rows() - 1) = past.inputs.topRows(past.inputs.rows() - 1);
  next.outputs.resize(past.outputs.rows(), past.outputs.cols());
  next.outputs.row(0) = model_.predict(past.outputs, next.inputs);
  next.outputs.bottomRows(past.outputs.rows() - 1) = past.outputs.topRows(past.outputs.rows() - 1);
  return next;
}

coupling::SloshLoads NarxPlant::start(const vof::FrameMotion& motion) {
  accepted_ = advanced(rest_, motion);
  trial_ = accepted_;
  return coupling::loads_from_slosh_part(liquid_, motion, Eigen::Vector3d::Zero(),
                                         torque_of(accepted_.outputs.row(0)));
}

coupling::SloshLoads NarxPlant::trial_step(const vof::FrameMotion& /*start*/,
                                           const vof::FrameMotion& end, double dt) {
  // One model sample per coupling step: the recursion is defined on the fitted sample step only.
  if (!(std::abs(dt - sample_step_) <= 1e-9 * sample_step_)) {
    throw std::invalid_argument("NARX plant: coupling step " + std::to_string(dt) +
                                " s, but the model's sample step is " +
                                std::to_string(sample_step_) + " s");
  }
  trial_ = advanced(accepted_, end);
  return coupling::loads_from_slosh_part(liquid_, end, Eigen::Vector3d::Zero(),
                                         torque_of(trial_.outputs.row(0)));
}

void NarxPlant::accept() {
  accepted_ = trial_;
}

coupling::LiquidDiagnostics NarxPlant::diagnostics() const {
  coupling::LiquidDiagnostics d;
  d.centre_of_mass = liquid_.centre;
  return d;
}

void NarxPlant::write_state(std::ostream& out) const {
  coupling::checkpoint::put(out, std::string("narx"));
  for (const Eigen::MatrixXd* m : {&accepted_.outputs, &accepted_.inputs}) {
    coupling::checkpoint::put(out, static_cast<long>(m->rows()));
    coupling::checkpoint::put(out, static_cast<long>(m->cols()));
    for (Eigen::Index i = 0; i < m->rows(); ++i) {
      for (Eigen::Index j = 0; j < m->cols(); ++j) {
        coupling::checkpoint::put(out, (*m)(i, j));
      }
    }
  }
}

void NarxPlant::read_state(std::istream& in) {
  coupling::checkpoint::expect(in, "narx");
  Window state = rest_;
  for (Eigen::MatrixXd* m : {&state.outputs, &state.inputs}) {
    const long rows = coupling::checkpoint::get_long(in);
    const long cols = coupling::checkpoint::get_long(in);
    if (rows != m->rows() || cols != m->cols()) {
      throw std::runtime_error("NARX plant checkpoint: a " + std::to_string(rows) + " x " +
                               std::to_string(cols) + " window; this model's is " +
                               std::to_string(m->rows()) + " x " + std::to_string(m->cols()));
    }
    for (Eigen::Index i = 0; i < m->rows(); ++i) {
      for (Eigen::Index j = 0; j < m->cols(); ++j) {
        (*m)(i, j) = coupling::checkpoint::get_double(in);
      }
    }
  }
  accepted_ = state;
  trial_ = state;
}

} // namespace sloshkit::cli
