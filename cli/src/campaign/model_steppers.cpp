// The campaign's models as steppers (model_steppers.hpp).
#include "campaign/model_steppers.hpp"

#include <limits>
#include <stdexcept>

namespace sloshkit::cli::campaign {
namespace id = sloshkit::identify;

namespace {

// The three-axis models' input row: Omega x, y, z, then Omega' x, y, z.
Eigen::RowVectorXd input_row(const Eigen::RowVector3d& rate,
                             const Eigen::RowVector3d& rate_derivative) {
  Eigen::RowVectorXd u(6);
  u << rate, rate_derivative;
  return u;
}

// The EMMs of the fitted axes, each on its own Omega, Omega'; two samples per step.
class EmmStepper final : public SloshStepper {
 public:
  EmmStepper(std::vector<id::EmmAxisModel> axes, double dt) : axes_(std::move(axes)), dt_(dt) {}
  int block() const override { return 2; }
  Eigen::Vector3d start(const Eigen::RowVector3d& rate,
                        const Eigen::RowVector3d& rate_derivative) override {
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    states_.clear();
    inputs_.clear();
    trial_states_.clear();
    for (const id::EmmAxisModel& axis : axes_) {
      const int a = axis_of(axis);
      const Eigen::RowVector2d u(rate(a), rate_derivative(a));
      states_.push_back(Eigen::VectorXd::Zero(id::emm_state_count(axis.fit.kind)));
      inputs_.push_back(u);
      torque(a) = id::continue_emm(axis.fit.kind, axis.fit.parameters, states_.back(),
                                   Eigen::VectorXd::Zero(1), u)
                      .torque(0);
    }
    trial_states_ = states_;
    return torque;
  }
  Eigen::MatrixXd trial(const Eigen::MatrixXd& rate,
                        const Eigen::MatrixXd& rate_derivative) override {
    Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(2, 3);
    const Eigen::Vector3d time(0.0, dt_, 2.0 * dt_);
    trial_inputs_.resize(axes_.size());
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      const int a = axis_of(axes_[i]);
      Eigen::MatrixXd u(3, 2);
      u.row(0) = inputs_[i];
      u.block(1, 0, 2, 1) = rate.col(a);
      u.block(1, 1, 2, 1) = rate_derivative.col(a);
      const id::EmmRun run =
          id::continue_emm(axes_[i].fit.kind, axes_[i].fit.parameters, states_[i], time, u);
      torque.col(a) = run.torque.tail(2);
      trial_states_[i] = run.states.row(2).transpose();
      trial_inputs_[i] = u.row(2);
    }
    return torque;
  }
  void accept() override {
    states_ = trial_states_;
    inputs_ = trial_inputs_;
  }

 private:
  static int axis_of(const id::EmmAxisModel& axis) {
    return axis.axis == "x" ? 0 : axis.axis == "y" ? 1 : 2;
  }
  std::vector<id::EmmAxisModel> axes_;
  double dt_;
  std::vector<Eigen::VectorXd> states_, trial_states_;
  std::vector<Eigen::RowVector2d> inputs_, trial_inputs_;
};

// A NARX-type model's one-step predictor on its lagged Gamma_s and inputs.
template <class Model> class LaggedStepper final : public SloshStepper {
 public:
  explicit LaggedStepper(const Model& model) : model_(model) {}
  Eigen::Vector3d start(const Eigen::RowVector3d& rate,
                        const Eigen::RowVector3d& rate_derivative) override {
    past_outputs_ = Eigen::MatrixXd::Zero(model_.output_lags, 3);
    recent_inputs_ = Eigen::MatrixXd::Zero(model_.input_lags, 6);
    trial(rate, rate_derivative);
    accept();
    return past_outputs_.row(0).transpose();
  }
  Eigen::MatrixXd trial(const Eigen::MatrixXd& rate,
                        const Eigen::MatrixXd& rate_derivative) override {
    trial_inputs_.resize(recent_inputs_.rows(), 6);
    trial_inputs_.row(0) = input_row(rate.row(0), rate_derivative.row(0));
    trial_inputs_.bottomRows(recent_inputs_.rows() - 1) =
        recent_inputs_.topRows(recent_inputs_.rows() - 1);
    trial_output_ = model_.predict(past_outputs_, trial_inputs_);
    return trial_output_;
  }
  void accept() override {
    recent_inputs_ = trial_inputs_;
    const Eigen::Index lags = past_outputs_.rows();
    const Eigen::MatrixXd older = past_outputs_.topRows(lags - 1);
    past_outputs_.bottomRows(lags - 1) = older;
    past_outputs_.row(0) = trial_output_;
  }

 private:
  const Model& model_;
  Eigen::MatrixXd past_outputs_, recent_inputs_, trial_inputs_;
  Eigen::RowVectorXd trial_output_;
};

class DmdcStepper final : public SloshStepper {
 public:
  explicit DmdcStepper(const id::HankelDmdcModel& model) : model_(model) {}
  Eigen::Vector3d start(const Eigen::RowVector3d& rate,
                        const Eigen::RowVector3d& rate_derivative) override {
    state_ = Eigen::VectorXd::Zero(model_.state_matrix.rows()); // x_-1: at rest
    stacked_ = Eigen::VectorXd::Zero(model_.input_matrix.cols());
    trial(rate, rate_derivative);
    accept();
    return state_.head<3>();
  }
  Eigen::MatrixXd trial(const Eigen::MatrixXd& rate,
                        const Eigen::MatrixXd& rate_derivative) override {
    const Eigen::Index m = model_.inputs;
    trial_stacked_.resize(stacked_.size());
    trial_stacked_.head(m) = input_row(rate.row(0), rate_derivative.row(0)).transpose();
    trial_stacked_.tail(stacked_.size() - m) = stacked_.head(stacked_.size() - m);
    trial_state_ = model_.step(state_, trial_stacked_);
    return trial_state_.head<3>().transpose();
  }
  void accept() override {
    state_ = trial_state_;
    stacked_ = trial_stacked_;
  }

 private:
  const id::HankelDmdcModel& model_;
  Eigen::VectorXd state_, stacked_, trial_state_, trial_stacked_;
};

class SindyStepper final : public SloshStepper {
 public:
  SindyStepper(const id::SindyModel& model, double dt) : model_(model), time_(0.0, dt) {}
  Eigen::Vector3d start(const Eigen::RowVector3d& rate,
                        const Eigen::RowVector3d& rate_derivative) override {
    state_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model_.state_names.size()));
    input_ = input_row(rate, rate_derivative);
    return state_.head<3>();
  }
  Eigen::MatrixXd trial(const Eigen::MatrixXd& rate,
                        const Eigen::MatrixXd& rate_derivative) override {
    Eigen::MatrixXd u(2, 6);
    u.row(0) = input_;
    u.row(1) = input_row(rate.row(0), rate_derivative.row(0));
    trial_input_ = u.row(1);
    try {
      trial_state_ = model_.simulate(state_, time_, u).row(1).transpose();
    } catch (const std::runtime_error&) { // the step diverged: no finite torque
      trial_state_.setConstant(state_.size(), std::numeric_limits<double>::quiet_NaN());
    }
    return trial_state_.head<3>().transpose();
  }
  void accept() override {
    state_ = trial_state_;
    input_ = trial_input_;
  }

 private:
  const id::SindyModel& model_;
  Eigen::Vector2d time_;
  Eigen::VectorXd state_, trial_state_;
  Eigen::RowVectorXd input_, trial_input_;
};

class NonlinearEmmStepper final : public SloshStepper {
 public:
  NonlinearEmmStepper(const id::NonlinearEmmParameters& model, double total_mass, double dt)
      : model_(model), total_mass_(total_mass) {
    step_.name = "coupled run";
    step_.time = Eigen::Vector2d(0.0, dt);
    step_.rate.resize(2, 3);
    step_.rate_derivative.resize(2, 3);
  }
  Eigen::Vector3d start(const Eigen::RowVector3d& rate,
                        const Eigen::RowVector3d& rate_derivative) override {
    state_.setZero();
    step_.rate.row(0) = rate;
    step_.rate.row(1) = rate;
    step_.rate_derivative.row(0) = rate_derivative;
    step_.rate_derivative.row(1) = rate_derivative;
    const id::NonlinearEmmResponse first =
        id::simulate_nonlinear_emm(model_, total_mass_, step_, state_);
    return first.slosh_torque.row(0).transpose(); // the torque of the state at rest there
  }
  Eigen::MatrixXd trial(const Eigen::MatrixXd& rate,
                        const Eigen::MatrixXd& rate_derivative) override {
    trial_ = step_;
    trial_.rate.row(1) = rate.row(0);
    trial_.rate_derivative.row(1) = rate_derivative.row(0);
    const id::NonlinearEmmResponse response =
        id::simulate_nonlinear_emm(model_, total_mass_, trial_, state_);
    trial_state_ = response.final_state;
    return response.slosh_torque.bottomRows(1);
  }
  void accept() override {
    state_ = trial_state_;
    step_.rate.row(0) = trial_.rate.row(1);
    step_.rate_derivative.row(0) = trial_.rate_derivative.row(1);
  }

 private:
  const id::NonlinearEmmParameters& model_;
  double total_mass_;
  id::NonlinearEmmHistory step_, trial_;
  Eigen::Matrix<double, 6, 1> state_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> trial_state_ = Eigen::Matrix<double, 6, 1>::Zero();
};

} // namespace

std::unique_ptr<SloshStepper> emm_stepper(const std::vector<id::EmmAxisModel>& axes, double dt) {
  return std::make_unique<EmmStepper>(axes, dt);
}

std::unique_ptr<SloshStepper> narx_stepper(const id::NarxModel& model) {
  return std::make_unique<LaggedStepper<id::NarxModel>>(model);
}

std::unique_ptr<SloshStepper> neural_narx_stepper(const id::NeuralNarxModel& model) {
  return std::make_unique<LaggedStepper<id::NeuralNarxModel>>(model);
}

std::unique_ptr<SloshStepper> dmdc_stepper(const id::HankelDmdcModel& model) {
  return std::make_unique<DmdcStepper>(model);
}

std::unique_ptr<SloshStepper> sindy_stepper(const id::SindyModel& model, double dt) {
  return std::make_unique<SindyStepper>(model, dt);
}

std::unique_ptr<SloshStepper> nonlinear_emm_stepper(const id::NonlinearEmmParameters& model,
                                                    double total_mass, double dt) {
  return std::make_unique<NonlinearEmmStepper>(model, total_mass, dt);
}

} // namespace sloshkit::cli::campaign
