// The three-axis nonlinear equivalent mechanical model (EMM): one slosh mass in the rotating,
// accelerating body frame, fitted to the slosh torque of all three axes at once.
//
// A slosh mass m_s at r = r_0 + q (q its displacement from the rest point r_0, body frame, from
// the spacecraft's wet centre of mass O) is held by springs and dampers along the body axes,
// k_i = m_s w_i^2 and c_i = 2 m_s zeta_i w_i. The rest of the liquid moves with the tank, except
// a massless inertia D (diagonal, body axes) that does not turn with it (the liquid that a
// rotation about the tank's own axis leaves behind). Newton's law for the mass in the body frame
// (Omega, Omega' the body rate and its derivative, a_O the acceleration of O):
//     m_s (a_O + Omega' x r + Omega x (Omega x r) + 2 Omega x q' + q'') = -m_s (K q + C q'),
// K = diag(w_i^2), C = diag(2 zeta_i w_i). With the liquid frozen at rest as reference (the slosh
// loads of docs/equations.md), the slosh force and torque on the spacecraft are
//     F_s     = -m_s a_rel,  a_rel = q'' + Omega' x q + Omega x (Omega x q) + 2 Omega x q',
//     Gamma_s = r_0 x F_s + q x (m_s (K q + C q')) + D Omega' + Omega x (D Omega),
// the spring/damper reaction m_s (K q + C q') acting at r minus the frozen mass's load at r_0.
// O is the wet centre of mass, so a_O = F_s / M (M the spacecraft's total mass, no external
// force): the mass sees its own reaction, and eliminating a_O gives
//     a_rel = -(K q + C q' + Omega' x r_0 + Omega x (Omega x r_0)) / (1 - m_s / M).
// The inputs are the body rate and its derivative of all three axes; the model is nonlinear in
// them (the centrifugal and Coriolis terms) and in the state (q x K q for unequal w_i).
//
// Simulation: from rest, RK4 with one step per sample and the inputs linear between samples (as
// the coupling's plants see the frame motion).
//
// What the torque determines: q is linear in r_0 (the drive is linear in r_0, the rest of the
// equation linear in q), so scaling r_0 and q by s and m_s by 1 / s^2 leaves Gamma_s unchanged up
// to the small 1 - m_s / M; and (r_0, q) -> (-r_0, -q) leaves it unchanged exactly. From the torque
// alone m_s and r_0 are one parameter (the mass's inertia m_s |r_0|^2): r_0 is then held at the
// tank centre the case gives. The slosh force F_s (which scales as 1 / s and changes sign with
// r_0) separates them: with the force of every history in the fit, r_0 is fitted too.
//
// Fit: output error by simulation and least squares,
// solved with Ipopt on the parameters (scaled to order one) with bounds m_s in (0, m_max],
// w_i > 0, zeta_i >= 0, D_i in [0, D_max,i] (a liquid part that stays behind when the tank turns
// lowers the torque the tank needs, so its slosh torque D Omega' has the sign of Omega'); gradient
// J^T r and the Gauss-Newton Hessian J^T J from the sensitivity J of the residuals to the
// parameters (central differences of the simulation). The torque residual of each fitted channel of
// each history is scaled by its RMS there and by the square root of its sample count: the objective
// is the sum of the channels' squared NRMSE, what the scores measure. Standard errors:
// Gauss-Newton, cov = s^2 (J^T J)^-1, s^2 = SSR / (n - p).
#pragma once

#include <Eigen/Dense>

#include <iosfwd>
#include <string>
#include <vector>

namespace sloshkit::identify {

struct NonlinearEmmParameters {
  double slosh_mass = 0.0;                                        // m_s, kg
  Eigen::Vector3d natural_frequency = Eigen::Vector3d::Ones();    // w_x, w_y, w_z, rad/s
  Eigen::Vector3d damping_ratio = Eigen::Vector3d::Zero();        // zeta_x, zeta_y, zeta_z
  Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();        // r_0, m from O, body frame
  Eigen::Vector3d non_rotating_inertia = Eigen::Vector3d::Zero(); // D_x, D_y, D_z, kg m^2

  static constexpr int count = 13;
  // (m_s, w_x..z, zeta_x..z, r_0 x..z, D_x..z)
  Eigen::VectorXd to_vector() const;
  static NonlinearEmmParameters from_vector(const Eigen::VectorXd& v);
  static const std::vector<std::string>& names();
};

// One measured history of all three axes, uniformly sampled (rows are samples, columns x, y, z).
struct NonlinearEmmHistory {
  std::string name;
  Eigen::VectorXd time;            // s
  Eigen::MatrixXd rate;            // Omega, rad/s
  Eigen::MatrixXd rate_derivative; // Omega', rad/s^2
  Eigen::MatrixXd torque;          // Gamma_s, N m (not needed to simulate)
  Eigen::MatrixXd force;           // F_s, N (optional: fitted too when every history has it)
  std::string fitted_axes = "xyz"; // the axes whose Gamma_s the fit matches (e.g. those excited)
};

struct NonlinearEmmResponse {
  Eigen::MatrixXd slosh_torque; // Gamma_s, N m
  Eigen::MatrixXd slosh_force;  // F_s, N
  Eigen::MatrixXd displacement; // q, m
  Eigen::Matrix<double, 6, 1> final_state =
      Eigen::Matrix<double, 6, 1>::Zero(); // (q, q') at the end
};

// Simulates the model on a history's inputs, from rest or (for a caller that receives the inputs
// a sample at a time, the campaign's coupled run) from the state (q, q') at the first sample.
// total_mass is M, kg (> m_s).
NonlinearEmmResponse simulate_nonlinear_emm(
    const NonlinearEmmParameters& parameters, double total_mass, const NonlinearEmmHistory& history,
    const Eigen::Matrix<double, 6, 1>& initial_state = Eigen::Matrix<double, 6, 1>::Zero());

struct NonlinearEmmFitOptions {
  double total_mass = 0.0;         // M, kg: spacecraft with its liquid
  double maximum_slosh_mass = 0.0; // upper bound of m_s, kg (the liquid mass)
  // Upper bounds of D_x, D_y, D_z, kg m^2 (lower bound 0): at most the liquid's inertia about
  // that axis through its centre, e.g. m_l rho^2 with rho the largest distance of a liquid point
  // from the axis. Unbounded, D fits the measured body rate itself: in a free coast
  // I_sat Omega' = Gamma_s, so D = I_sat reproduces the torque of an axis without wheel torque
  // from Omega' alone, which is no slosh model.
  Eigen::Vector3d maximum_non_rotating_inertia = Eigen::Vector3d::Zero();
  NonlinearEmmParameters start; // Ipopt's starting point
  // true: r_0 is fitted too, which needs the force of every history (see above); false: r_0
  // stays at start.rest_position
  bool fit_rest_position = false;
  double tolerance = 1e-10; // Ipopt tol
  int max_iterations = 200; // Ipopt max_iter
  int print_level = 0;      // Ipopt print_level
};

struct NonlinearEmmFit {
  NonlinearEmmParameters parameters;
  Eigen::VectorXd standard_errors; // in the order of NonlinearEmmParameters::names(); 0 if fixed
  std::vector<std::string> history_names;
  std::vector<Eigen::MatrixXd> fitted_torque;             // model Gamma_s on each training history
  Eigen::Vector3d residual_std = Eigen::Vector3d::Zero(); // torque, per axis, N m
  bool fitted_force = false;                              // F_s was in the objective
  Eigen::Vector3d force_residual_std = Eigen::Vector3d::Zero(); // per axis, N (if fitted)
  double objective = 0.0; // 1/2 mean of the scaled residuals^2
  std::string ipopt_status;
  bool converged = false;
  int iterations = 0;
};

// Fits the model jointly to all histories and all three axes. Throws std::invalid_argument for bad
// input (mismatched sizes, non-uniform sampling, NaN, too few samples, a zero torque, a bad start
// or bound) and std::runtime_error when Ipopt fails outright.
NonlinearEmmFit fit_nonlinear_emm(const std::vector<NonlinearEmmHistory>& histories,
                                  const NonlinearEmmFitOptions& options);

// The model file (TOML): model = "nonlinear_emm", the parameters in SI with their standard errors
// as comments, and total_mass.
void write_nonlinear_emm_model_file(std::ostream& out, const NonlinearEmmFit& fit,
                                    double total_mass);

} // namespace sloshkit::identify
