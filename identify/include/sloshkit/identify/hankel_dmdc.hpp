// Hankel DMD with control: DMD with control (Proctor, Brunton and Kutz, SIAM J. Appl. Dyn. Syst. 15
// (2016) 142) on a time-delay embedding of the outputs (Hankel DMD, Arbabi and Mezic, SIAM J. Appl.
// Dyn. Syst. 16 (2017) 2096), fitted jointly over several histories, for outputs that observe only
// part of the state (a slosh torque observes the position of the liquid, not its velocity).
//
// With n outputs y, m inputs u and q delays, at sample k:
//   state  x_k = [y_k; y_k-1; ...; y_k-q+1]            (n q)
//   input  v_k = [u_k+1; u_k; ...; u_k-q+1]            (m (q + 1))
//   x_k+1 = A x_k + B v_k,  the outputs being the first block of x.
// v_k holds the input at the sample being predicted, u_k+1, so that a load can answer within the
// step (the direct M Omega' term of a spring-mass slosh torque), and q + 1 input samples, so that a
// linear system of order n q driven by a piecewise-linear input (first-order hold) is represented
// exactly: y_k+1 = sum_{i=1..q} A_i y_k+1-i + sum_{i=0..q} B_i u_k+1-i is its sampled equation.
// Fit: X' = A X + B V over every sample of every history, each starting at rest (the samples
// before the first one are zero), [A B] = X' [X; V]^+ by the truncated SVD of [X; V] with every
// output and input channel scaled to unit RMS over all histories (the scaling is a diagonal
// similarity of A, so the eigenvalues do not depend on the units). Rank: the smallest p whose
// leading squared singular values hold `energy` of their sum (and no more than the numerical
// rank), or `rank` when set. The delay rows of A are fitted like the others (the literal DMDc
// operator): a kept rank below the full one makes them close to, not exactly, a shift.
// Continuous eigenvalues s = log(lambda) / dt; frequency |Im s| / 2 pi in Hz; damping -Re s / |s|.
// Free run: x_-1 = 0, the model iterated with the measured inputs only.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshkit::identify {

struct HankelDmdcHistory {
  Eigen::MatrixXd outputs; // samples x n
  Eigen::MatrixXd inputs;  // samples x m
};

struct HankelDmdcOptions {
  int delays = 2; // q >= 1
  int rank = 0;   // 0: the energy criterion
  // Fraction of the sum of squared singular values of the scaled [X; V] the kept rank holds.
  // 1 - 1e-13 drops the directions below about 3e-7 of the data's norm: combinations of channels
  // that are dependent to rounding (e.g. an input that is the exact sampled derivative of another),
  // and keeps the high differences of the delays a slow mode needs: the fourth-difference
  // direction of two modes (0.3 and 0.8 Hz) sampled at 0.01 s holds 4e-12 of the energy, and a
  // four-delay model without it misses the response (hankel_dmdc_test).
  double energy = 1.0 - 1e-13;
};

struct HankelDmdcModel {
  double dt = 0.0;
  int delays = 1;
  Eigen::Index outputs = 0;
  Eigen::Index inputs = 0;
  Eigen::MatrixXd state_matrix;    // A, (n q) x (n q)
  Eigen::MatrixXd input_matrix;    // B, (n q) x (m (q + 1))
  Eigen::VectorXcd eigenvalues;    // of A, discrete, sorted by frequency
  Eigen::VectorXd singular_values; // of the scaled [X; V]
  int rank = 0;                    // kept
  double fit_error = 0.0;          // |X' - A X - B V|_F / |X'|_F, scaled channels
  double spectral_radius() const;
  // Empty when the model can be used; otherwise why not: a non-finite A, B or fit error, or a
  // spectral radius >= 1 (the free run of a slosh load decays; a mode that does not grows or holds
  // without bound on its own).
  std::string failure() const;
  Eigen::VectorXcd continuous_eigenvalues() const;
  Eigen::VectorXd frequencies_hz() const;
  Eigen::VectorXd damping_ratios() const;
  // Free run from rest with inputs (samples x m): samples x n outputs.
  Eigen::MatrixXd simulate(const Eigen::MatrixXd& inputs) const;
  // One step of the free run, for a caller that receives the inputs one sample at a time: x_k from
  // x_k-1 and the stacked inputs [u_k; u_k-1; ...; u_k-q] (inputs before the start zero); the
  // outputs y_k are x_k's first n entries.
  Eigen::VectorXd step(const Eigen::VectorXd& previous_state,
                       const Eigen::VectorXd& stacked_inputs) const;
};

// Throws std::invalid_argument for no history, mismatched sizes, non-finite data, outputs that are
// zero in every history, a step dt <= 0, delays < 1 or fewer samples than regressors.
HankelDmdcModel fit_hankel_dmdc(const std::vector<HankelDmdcHistory>& histories, double dt,
                                const HankelDmdcOptions& options);

} // namespace sloshkit::identify
