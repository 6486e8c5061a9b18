#pragma once
// Fitting the campaign's reduced models on its training histories and scoring them on its held-out
// ones. Every model is fitted jointly over all training histories, axis by axis: the histories of
// axis a are the training manoeuvres that command a torque about a. A held-out manoeuvre is
// simulated from rest with its measured body rate Omega_a and Omega'_a (the model never sees its
// torque) and scored on Gamma_s,a: NRMSE, peak error and dominant frequency (identify/scoring.hpp);
// and run coupled to the rigid spacecraft, its torque fed back into the rate (coupled_run.hpp).
//   four_coefficient  Gamma_s'' = -A_s Omega - B_s Omega' - C_s Gamma_s' - K_s Gamma_s
//   spring_mass       the slosh mass on a spring at lever arm L, L the distance of the tank centre
//                     from the axis (from the base case's tank.centre_from_cog)
//   two_mode_spring_mass  two such masses (two slosh modes) at the same lever arm
//                     (both: 0 <= slosh mass, the two modes' together, <= the liquid's mass)
//   narx              one polynomial NARX of Gamma_s about x, y, z driven by Omega and Omega' about
//                     x, y, z and their products (identify/narx.hpp), fitted over all training
//                     histories at once and scored in free run; unstable or non-finite: a failure
//   neural_narx       one neural NARX (a tanh layer and a linear skip term) on the NARX's lagged
//                     torques and rates (identify/neural_narx.hpp), fitted by L-BFGS over all
//                     training histories at once, scored in free run; a free run that is not
//                     finite or diverges: a failure
//   sindy             SINDy with control on (Gamma_s, Gamma_s') of x, y, z with inputs Omega,
//                     Omega' of x, y, z, monomials to degree 2 (the rate products among them)
//   dmdc              one Hankel DMD with control of Gamma_s and F_s about x, y, z (two delays)
//                     driven by Omega and Omega' about x, y, z (identify/hankel_dmdc.hpp), fitted
//                     over all training histories at once and scored in free run; a spectral
//                     radius >= 1 or a free run that is not finite: a failure
//   nonlinear_emm     one slosh mass on springs in the rotating body frame, driven by Omega and
//                     Omega' of x, y, z (identify/nonlinear_emm.hpp), fitted to Gamma_s and F_s of
//                     all axes over all training histories at once, scored in free run from rest

#include "campaign/plan.hpp"
#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/scoring.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshkit::cli::campaign {

/// The history of one manoeuvre's run, uniformly sampled.
struct ManoeuvreHistory {
  Manoeuvre manoeuvre;
  identify::Dataset data;
};

/// A model's prediction of one signal of one held-out manoeuvre.
struct Prediction {
  std::string model;
  std::string manoeuvre;
  std::string signal; ///< history column, e.g. gamma_s_x
  std::string unit;
  Eigen::VectorXd time;
  Eigen::VectorXd measured;
  Eigen::VectorXd predicted;
  identify::PredictionScore score;
};

/// A model's coupled (feedback) free run on one held-out manoeuvre (coupled_run.hpp).
struct CoupledRun {
  std::string manoeuvre;
  Eigen::VectorXd time;          ///< s, the samples run (up to the divergence)
  Eigen::MatrixXd rate;          ///< the simulated Omega, samples x 3, rad/s
  Eigen::MatrixXd slosh_torque;  ///< the model's Gamma_s, samples x 3, N m
  double rate_bound = 0.0;       ///< rad/s: kRateBoundFactor x the measured peak |Omega|
  bool bounded = true;           ///< finite and within rate_bound over the whole history
  double divergence_time = 0.0;  ///< s, when not bounded
  std::string divergence;        ///< why, when not bounded
  std::vector<std::string> axes; ///< the axes the manoeuvre excites
  /// Per axis: RMS(Omega - Omega measured) / RMS(Omega measured) over the samples run.
  std::vector<double> rate_nrmse;
};

struct ModelResult {
  std::string model;
  std::vector<std::string> failures; ///< fits that did not converge or are degenerate
  std::vector<std::string> notes;    ///< e.g. a slosh mass that ends on its bound
  /// The fitted slosh mass of some axis ends on the liquid's mass: the data ask for more liquid
  /// than the tank holds, so the model is not a physical one and is not recommended.
  bool slosh_mass_on_bound = false;
  std::string coefficients_markdown; ///< tables of the fitted coefficients with standard errors
  std::string model_file_name;       ///< empty: no model file (a failed fit writes none)
  std::string model_file_text;
  std::vector<Prediction> training_fit; ///< the fitted output on the training histories
  std::vector<Prediction> held_out;
  std::vector<CoupledRun>
      coupled; ///< one per held-out manoeuvre (none for a fit that failed outright)
};

/// Whether any of the model's coupled runs diverges: a model unstable in the loop.
bool unstable_in_loop(const ModelResult& model);

/// The file a fitted model is written to: <model>_model.toml for the EMMs (the EMM plant's format),
/// narx_model.csv for the NARX coefficients, neural_narx_model.txt for the neural NARX weights,
/// sindy_model.txt and dmdc_model.txt.
std::string model_file_name(const std::string& model);

/// The axes ("x", "y", "z") a manoeuvre excites.
std::vector<std::string> excited_axes(const Manoeuvre& manoeuvre);

/// What the models need of the base case.
struct Spacecraft {
  Eigen::Vector3d tank_centre = Eigen::Vector3d::Zero(); ///< from O in body axes, m
  double liquid_mass = 0.0;                              ///< kg
  double total_mass = 0.0;                               ///< dry and liquid, kg
  /// Per body axis, m_l rho^2 with rho the largest distance of a tank point from the axis through
  /// the tank centre: a bound of the liquid's inertia about any parallel axis through its centre of
  /// mass, kg m^2.
  Eigen::Vector3d liquid_inertia_bound = Eigen::Vector3d::Zero();
  /// I_sat: the spacecraft about O with its liquid frozen at rest, kg m^2.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d disturbance_torque = Eigen::Vector3d::Zero(); ///< constant, body frame, N m
};

/// Fits `model` (one of known_models()) and scores it. Throws std::invalid_argument for histories
/// without the needed columns.
ModelResult fit_and_score(const std::string& model, const std::vector<ManoeuvreHistory>& training,
                          const std::vector<ManoeuvreHistory>& held_out,
                          const Spacecraft& spacecraft);

} // namespace sloshkit::cli::campaign
