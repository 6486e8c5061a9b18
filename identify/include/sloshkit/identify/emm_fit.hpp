// Equivalent mechanical model (EMM) identification by output-error fitting with Ipopt.
//
// Models, per axis (SI: Gamma_s in N m, Omega in rad/s, t in s):
//  - four_coefficient (the SPICEsat paper's DEMETER-based EMM):
//        Gamma_s'' = -A_s Omega - B_s Omega' - C_s Gamma_s' - K_s Gamma_s
//  - spring_mass (a slosh mass m on a spring/damper, attached at lever arm L from the rotation
//  axis,
//    moving tangentially): m (x'' + L Omega') = -m w^2 x - 2 m zeta w x', and the slosh torque
//    beyond the frozen liquid Gamma_s = -m L x''. With z = m L x and the slosh inertia M = m L^2:
//        z'' = -K z - C z' - M Omega',   Gamma_s = K z + C z' + M Omega',   K = w^2, C = 2 zeta w.
//    A torque history fixes M = m L^2; the mass follows from the attachment point L the user gives.
//    (A pendulum of length l behaves the same with w^2 = a/l for the apparent acceleration a.)
//  - two_mode_spring_mass: two such masses at the same lever arm (two slosh modes),
//        z_i'' = -K_i z_i - C_i z_i' - M_i Omega',   Gamma_s = sum_i (K_i z_i + C_i z_i' + M_i
//        Omega'),
//    parameters K_1 C_1 M_1 K_2 C_2 M_2; started from the one-mode equation error, the second mode
//    at twice its frequency with a quarter of its inertia.
//
// Output error: the model, driven by the measured Omega and Omega', must reproduce the measured
// Gamma_s. Direct collocation, separated Hermite-Simpson (Betts, "Practical Methods for Optimal
// Control", 2nd ed., sec. 4.6): the samples are grouped in pairs, every odd sample is the midpoint
// of an interval [t_2k, t_2k+2], so the inputs are known exactly at the collocation points and the
// scheme is fourth order. Unknowns: the coefficients (shared by all histories) and the states at
// every sample of every history (so the initial states are unknown too). Constraints: the
// collocation equations. Objective: 1/2 sum (Gamma_model - Gamma_measured)^2. Jacobian and Hessian
// are exact and sparse (the model is bilinear in coefficients and states). Bounds K > 0, C >= 0,
// M >= 0 and, with maximum_slosh_mass, sum M_i <= m_max L^2 (one linear constraint).
// The starting point is an equation-error least-squares fit on Savitzky-Golay derivatives.
// Standard errors: Gauss-Newton, cov = s^2 (J^T J)^-1 with J the sensitivity of the fitted torque
// to (coefficients, initial states) through the collocation equations, s^2 = SSR / (n - p).
#pragma once

#include <Eigen/Dense>

#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace sloshkit::identify {

enum class EmmKind { four_coefficient, spring_mass, two_mode_spring_mass };

// One measured history of one axis, uniformly sampled.
struct EmmHistory {
  std::string name;
  Eigen::VectorXd time;            // s
  Eigen::VectorXd rate;            // Omega, rad/s
  Eigen::VectorXd rate_derivative; // Omega', rad/s^2 (empty: Savitzky-Golay derivative of Omega)
  Eigen::VectorXd torque;          // Gamma_s, N m
};

struct EmmFitOptions {
  EmmKind kind = EmmKind::four_coefficient;
  double lever_arm = 0.15;       // spring_mass: attachment point distance from the axis, m
  double tolerance = 1e-10;      // Ipopt tol
  int max_iterations = 300;      // Ipopt max_iter
  int print_level = 0;           // Ipopt print_level (0 = silent)
  int smoothing_half_window = 0; // Savitzky-Golay half window for the start; 0 = automatic
  // Ipopt's starting coefficients, in the order of EmmFitResult::parameter_names, within the
  // bounds (K > 0, C >= 0, M >= 0); empty: the equation-error estimate.
  Eigen::VectorXd start;
  // The states at every history's first sample held at zero (the liquid at rest when the record
  // starts) instead of fitted; the standard errors are then those of the coefficients alone.
  bool initial_state_at_rest = false;
  // Spring-mass models: the upper bound of the slosh mass (of the sum of both modes' masses,
  // two_mode_spring_mass), kg; the liquid's mass is the physical limit. Infinite: unbounded.
  double maximum_slosh_mass = std::numeric_limits<double>::infinity();
};

// One slosh mode of a fit: frequency and damping with their standard errors, and (spring-mass
// models) the slosh mass M / L^2.
struct EmmMode {
  double natural_frequency = 0.0; // rad/s
  double natural_frequency_error = 0.0;
  double damping_ratio = 0.0;
  double damping_ratio_error = 0.0;
  double slosh_mass = 0.0; // kg
};

struct EmmFitResult {
  EmmKind kind = EmmKind::four_coefficient;
  // four_coefficient: A_s B_s C_s K_s; spring_mass: K C M; two_mode_spring_mass: K_1 C_1 M_1 K_2
  // C_2 M_2
  std::vector<std::string> parameter_names;
  Eigen::VectorXd parameters;
  Eigen::VectorXd standard_errors;
  Eigen::VectorXd equation_error_start; // the equation-error estimate Ipopt started from
  double natural_frequency = 0.0;       // rad/s, sqrt(K)
  double natural_frequency_error = 0.0; // standard error
  double damping_ratio = 0.0;           // C / (2 sqrt(K))
  double damping_ratio_error = 0.0;
  double slosh_mass = 0.0; // spring_mass only: M / L^2, kg
  double lever_arm = 0.0;  // spring_mass only: L, m
  EmmMode second_mode;     // two_mode_spring_mass only: K_2, C_2, M_2
  // Spring-mass models: the slosh mass (both modes' together) ended on maximum_slosh_mass, within
  // 1e-4 of it: the data asked for more mass than the bound allows.
  bool slosh_mass_on_bound = false;
  std::vector<std::string> history_names;
  std::vector<Eigen::VectorXd> fitted_time;   // samples used (an even count drops the last one)
  std::vector<Eigen::VectorXd> fitted_torque; // model output at those samples
  std::vector<double> nrmse;                  // per history, RMS(error) / RMS(measured)
  double residual_std = 0.0;                  // s, N m
  std::string ipopt_status;
  bool converged = false;
  // Non-empty when the fit is degenerate: every coefficient through which the rate drives the
  // slosh (four_coefficient: A_s and B_s; spring_mass: M) is within two standard errors of zero,
  // so the fitted model barely responds to a manoeuvre (e.g. a spring-mass fit ending at a slosh
  // mass of 1e-11 kg). Such a fit is no model; callers must not write it as one.
  std::string degenerate;
  int iterations = 0;
};

// Fits one model jointly to all histories. Throws std::invalid_argument for bad input (mismatched
// lengths, non-uniform sampling, NaN, too few samples) and std::runtime_error carrying Ipopt's
// status if the optimisation fails outright.
EmmFitResult fit_emm(const std::vector<EmmHistory>& histories, const EmmFitOptions& options);

// Simulates a fitted model on a history's inputs (Omega, Omega') with the same Hermite-Simpson
// scheme; returns Gamma_s at every sample (an even count drops the last one). From rest, or, with
// fit_initial_state, from the initial state that fits the history's torque best in least squares
// (for a record that starts mid-manoeuvre, e.g. the test part of a time split).
Eigen::VectorXd simulate_emm(EmmKind kind, const Eigen::VectorXd& parameters,
                             const EmmHistory& history, bool fit_initial_state = false);

// The number of states of a model's ODE: 2 (four_coefficient: Gamma_s, Gamma_s'; spring_mass: z,
// z'), 4 (two_mode_spring_mass).
int emm_state_count(EmmKind kind);

// simulate_emm's scheme continued from `state` at time(0), for a caller that receives the inputs a
// pair of samples at a time (the campaign's coupled run): `time` an odd number of uniformly spaced
// samples, `inputs` Omega and Omega' at each (samples x 2). Returns the states and Gamma_s at every
// sample. simulate_emm is this from the history's first sample.
struct EmmRun {
  Eigen::MatrixXd states; // samples x emm_state_count(kind)
  Eigen::VectorXd torque; // Gamma_s, N m
};
EmmRun continue_emm(EmmKind kind, const Eigen::VectorXd& parameters, const Eigen::VectorXd& state,
                    const Eigen::VectorXd& time, const Eigen::MatrixXd& inputs);

// The model file the coupling's EMM plant reads (TOML; format in docs/coupling.md, `slosh run`).
struct EmmAxisModel {
  std::string axis; // "x", "y" or "z"
  EmmFitResult fit;
};
void write_emm_model_file(std::ostream& out, const std::vector<EmmAxisModel>& axes);

} // namespace sloshkit::identify
