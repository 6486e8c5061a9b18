// Dynamic mode decomposition: x_k+1 = A x_k fitted to snapshot pairs, A's eigenvalues as frequency
// and damping, its modes as spatial shapes.
//
// Snapshots X = [x_0 .. x_m-2], Y = [x_1 .. x_m-1], X = U S V^T truncated to rank r.
//  - exact DMD (Tu et al., J. Comput. Dyn. 1 (2014) 391): A~ = U^T Y V S^-1, A~ W = W L,
//    modes Phi = Y V S^-1 W;
//  - forward-backward DMD (Dawson et al., Exp. Fluids 57 (2016) 42): A~ = (A~_f A~_b^-1)^(1/2)
//    from the forward and backward operators in the same basis, which cancels the noise bias of
//    the damping to first order;
//  - total-least-squares DMD (Hemati et al., Theor. Comput. Fluid Dyn. 31 (2017) 349): X and Y
//    projected on the leading r right singular vectors of [X; Y] before exact DMD.
// Rank: the optimal hard threshold of Gavish and Donoho (IEEE Trans. Inf. Theory 60 (2014) 5040)
// for unknown noise, tau = omega(beta) * median(s), omega(beta) ~ 0.56 b^3 - 0.95 b^2 + 1.82 b
// + 1.43 (their eq. 5), floored at the numerical rank. Delay (Hankel) embedding stacks `delays`
// time-shifted copies of the data, so a single torque channel (rank one) can carry oscillating
// modes. DMD with control (Proctor, Brunton and Kutz, SIAM J. Appl. Dyn. Syst. 15 (2016) 142): Y =
// A X + B U, [A B] = Y [X; U]^+ through the SVD of [X; U]. Continuous eigenvalues s =
// log(lambda)/dt; frequency |Im s| / 2 pi in Hz; damping ratio -Re s/|s|.
#pragma once

#include <Eigen/Dense>

#include <string>

namespace sloshkit::identify {

enum class DmdVariant { exact, forward_backward, total_least_squares };

struct DmdOptions {
  DmdVariant variant = DmdVariant::exact;
  int rank = 0;   // 0: optimal hard threshold
  int delays = 1; // Hankel embedding depth (1: none)
};

struct DmdModel {
  double dt = 0.0;
  int rank = 0;
  int delays = 1;
  Eigen::Index features = 0;         // columns of the original data
  Eigen::VectorXd singular_values;   // of X, all of them
  Eigen::VectorXcd eigenvalues;      // discrete, sorted by frequency
  Eigen::MatrixXcd modes;            // (features * delays) x rank
  Eigen::VectorXcd amplitudes;       // least-squares fit of the first snapshot
  double reconstruction_error = 0.0; // |X_reconstructed - X|_F / |X|_F over the fitted data
  Eigen::Index fitted_snapshots = 0; // m, the (embedded) snapshots fitted
  // Empty when the model can be used; otherwise why not (dmd_failure).
  std::string failure() const;

  Eigen::VectorXcd continuous_eigenvalues() const;
  Eigen::VectorXd frequencies_hz() const;
  Eigen::VectorXd damping_ratios() const;
  // Samples x features (the first delay block), starting at the first fitted sample.
  Eigen::MatrixXd reconstruct(Eigen::Index samples) const;
  // Prediction of another history from its first `delays` samples (delays x features): amplitudes
  // fitted to that embedded snapshot, then propagated; samples x features.
  Eigen::MatrixXd predict(const Eigen::MatrixXd& initial_samples, Eigen::Index samples) const;
};

// Why a fitted (discrete) model is no model, or "": a non-finite eigenvalue or error, or an
// eigenvalue that grows more than twofold over the fitted record, |lambda|^(m-1) > 2. A slosh
// record decays or at most holds its amplitude, and the fit reproduces it, so a mode that doubles
// within it is an artefact of an ill-conditioned fit (e.g. forward-backward DMD at a rank beyond
// the data's, whose backward operator is then near singular), and it swamps every prediction.
std::string dmd_failure(const Eigen::VectorXcd& eigenvalues, double error,
                        Eigen::Index fitted_snapshots);

// data: rows are samples (uniform step dt), columns are features.
DmdModel fit_dmd(const Eigen::MatrixXd& data, double dt, const DmdOptions& options);

// Rows samples - delays + 1, columns features * delays; block d holds the data shifted by d
// samples.
Eigen::MatrixXd hankel_embedding(const Eigen::MatrixXd& data, int delays);

// Number of singular values above the Gavish-Donoho threshold for a rows x cols matrix.
int optimal_hard_threshold_rank(const Eigen::VectorXd& singular_values, Eigen::Index rows,
                                Eigen::Index cols);

struct DmdcModel {
  double dt = 0.0;
  Eigen::MatrixXd state_matrix; // A, discrete
  Eigen::MatrixXd input_matrix; // B, discrete
  Eigen::VectorXcd eigenvalues; // of A
  int rank = 0;                 // rank kept of [X; U]
  double fit_error = 0.0;       // |Y - A X - B U|_F / |Y|_F
  Eigen::Index fitted_snapshots = 0;
  std::string failure() const; // as DmdModel::failure, on A's eigenvalues and fit error
  Eigen::VectorXcd continuous_eigenvalues() const;
  Eigen::VectorXd frequencies_hz() const;
  Eigen::VectorXd damping_ratios() const;
  // x_k+1 = A x_k + B u_k from x_0; samples x states.
  Eigen::MatrixXd simulate(const Eigen::VectorXd& initial_state,
                           const Eigen::MatrixXd& inputs) const;
};

// states: samples x n; inputs: samples x q (the input at sample k acts over [t_k, t_k+1]).
// rank 0: the numerical rank of [X; U].
DmdcModel fit_dmdc(const Eigen::MatrixXd& states, const Eigen::MatrixXd& inputs, double dt,
                   int rank = 0);

} // namespace sloshkit::identify
