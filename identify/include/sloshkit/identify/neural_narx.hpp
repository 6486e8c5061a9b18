// Neural NARX: a one-hidden-layer network on the lagged outputs and inputs of the polynomial NARX
// (narx.hpp: the same histories and the same lags), for several outputs at once (e.g. Gamma_s
// about x, y, z) driven by several inputs (Omega and Omega' about x, y, z):
//   r[k] = [y[k-1]; ...; y[k-n_y]; u[k]; ...; u[k-n_u+1]]   (zero before the first sample: rest)
//   z[k] = (r[k] - m_r) / s_r                                (standardised)
//   (y[k] - m_y) / s_y = W2 tanh(W1 z[k] + b1) + b2 + L z[k]
// m and s are the mean and standard deviation of each output and input over the training samples
// (a column constant in training gets s = 1 and contributes nothing); L is the optional linear skip
// term, so the network holds the linear ARX model as its W2 = 0 member and its hidden units fit
// what the linear recursion leaves (Sjoberg et al., "Nonlinear black-box modeling in system
// identification: a unified overview", Automatica 31, 1995).
// Fit, jointly over all training histories: the first 1 - f of every history is the training
// part, its last f the validation part. Start: W1 uniform in +-sqrt(6 / (d + H)) (Glorot & Bengio
// 2010) from a fixed seed (std::mt19937_64, whose output the C++ standard fixes, turned into
// doubles here, not by a library distribution), its columns of constant regressors zero, b1 = 0,
// W2 = 0, and b2, L the least-squares (minimum-norm) one-step fit: the linear ARX. Then L-BFGS on
// the one-step loss
//   J = 1 / (2 N n_y' s_e^2) sum_k |e[k]|^2 + lambda / 2 (|W1|_F^2 + |W2|_F^2),
// e[k] the standardised residual of every training-part sample of every history (N samples, n_y'
// outputs), s_e the RMS of the linear start's residual (J starts at 1/2 whatever the sample step:
// the one-step residual of a lightly damped mode shrinks as (w dt)^2);
// every `validation_interval` iterations the model runs in free run from rest over each whole
// training history, and its mean squared standardised error over the validation parts is kept;
// the fit stops after `patience` validations without improvement and returns the parameters of
// the best validation (the linear start among them). Deterministic: the same data and options
// give bit-identical weights, whatever the thread count (no reduction is threaded).
// A model whose free run is not finite, or leaves the training range by more than
// kDivergenceFactor (100) times the largest standardised training output, is refused.
#pragma once

#include "sloshkit/identify/narx.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace sloshkit::identify {

struct NeuralNarxOptions {
  std::vector<std::string> output_names;
  std::vector<std::string> input_names;
  int output_lags = 2; // n_y >= 1
  int input_lags = 1;  // n_u >= 1, as the polynomial NARX and for the same reason (narx.hpp)
  int hidden_units = 8;
  bool linear_skip = true;
  double weight_decay = 1e-5;         // lambda, on W1 and W2 in standardised units
  int max_iterations = 1000;          // L-BFGS iterations
  double validation_fraction = 0.2;   // f, the tail of every training history
  int validation_interval = 10;       // L-BFGS iterations between free-run validations
  int patience = 20;                  // validations without improvement before stopping
  std::uint64_t seed = 0x5eed5105ULL; // of W1's start
};

struct NeuralNarxModel {
  std::vector<std::string> output_names;
  std::vector<std::string> input_names;
  int output_lags = 2;
  int input_lags = 1;
  Eigen::VectorXd output_mean, output_scale; // m_y, s_y
  Eigen::VectorXd input_mean, input_scale;   // of u
  Eigen::MatrixXd hidden_weights;            // W1: hidden x regressors
  Eigen::VectorXd hidden_bias;               // b1
  Eigen::MatrixXd output_weights;            // W2: outputs x hidden
  Eigen::VectorXd output_bias;               // b2
  Eigen::MatrixXd skip_weights;              // L: outputs x regressors (zero without the skip)
  bool linear_skip = true;
  double residual_scale = 1.0; // s_e of the training loss J
  // A free run whose standardised output exceeds this diverges (kDivergenceFactor times the
  // largest standardised training output).
  double divergence_bound = 0.0;

  Eigen::Index regressors() const { return hidden_weights.cols(); }
  // The trained parameters in one vector: W1, b1, W2, b2 and (with the skip) L, column-major.
  Eigen::VectorXd parameters() const;
  void set_parameters(const Eigen::VectorXd& parameters);
  // Free run from rest (the outputs before the first sample are zero): samples x outputs.
  Eigen::MatrixXd simulate(const Eigen::MatrixXd& inputs) const;
  // One step of the free run, for a caller that receives the inputs one sample at a time: y_k from
  // the past outputs (output_lags x outputs, row i - 1 holding y_k-i) and the recent inputs
  // (input_lags x inputs, row i holding u_k-i), rows before the start zero (NarxModel::predict).
  Eigen::RowVectorXd predict(const Eigen::MatrixXd& past_outputs,
                             const Eigen::MatrixXd& recent_inputs) const;
  // Empty when `run` (a free run of this model) is finite and within the divergence bound, else
  // what is wrong with it.
  std::string free_run_failure(const Eigen::MatrixXd& run) const;
};

constexpr double kDivergenceFactor = 100.0;

struct NeuralNarxFit {
  NeuralNarxModel model;
  int iterations = 0;             // L-BFGS iterations run
  int best_iteration = 0;         // of the kept parameters (0: the linear start)
  std::string stop;               // why L-BFGS stopped (lbfgs.hpp), "callback" = early stopping
  double training_loss = 0.0;     // J at the kept parameters
  double linear_validation = 0.0; // RMS standardised free-run error on the validation parts: start
  double validation = 0.0;        // the same at the kept parameters
  std::string failure;            // empty, or why the model is refused (a training free run)
};

// Throws std::invalid_argument for bad options, mismatched sizes, non-finite data or too few
// samples.
NeuralNarxFit fit_neural_narx(const std::vector<NarxHistory>& histories,
                              const NeuralNarxOptions& options);

// The one-step training loss J of `model` over every sample of `histories` (their standardised
// residuals, with the model's standardisation), and its gradient with respect to parameters()
// when `gradient` is not null.
double neural_narx_loss(const NeuralNarxModel& model, const std::vector<NarxHistory>& histories,
                        double weight_decay, Eigen::VectorXd* gradient);

// The model file: the equations as comments, the names, lags and sample step, then m_y, s_y,
// m_u, s_u, W1, b1, W2, b2 and L as comma-separated rows at full precision.
void write_neural_narx_model_file(std::ostream& out, const NeuralNarxModel& model,
                                  double sample_step);

} // namespace sloshkit::identify
