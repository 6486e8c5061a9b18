// The campaign's fits and scores (model_scores.hpp): identify::fit_emm per axis over the training
// histories of that axis and identify::simulate_emm on the held-out ones; the NARX, neural NARX,
// SINDy, Hankel DMDc and nonlinear EMM over all training histories at once.
#include "campaign/model_scores.hpp"

#include "campaign/coupled_run.hpp"
#include "campaign/model_steppers.hpp"
#include "campaign/number_text.hpp"
#include "sloshkit/identify/differentiation.hpp"
#include "sloshkit/identify/emm_fit.hpp"
#include "sloshkit/identify/hankel_dmdc.hpp"
#include "sloshkit/identify/narx.hpp"
#include "sloshkit/identify/narx_model_file.hpp"
#include "sloshkit/identify/neural_narx.hpp"
#include "sloshkit/identify/nonlinear_emm.hpp"
#include "sloshkit/identify/sindy.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sloshkit::cli::campaign {
namespace id = sloshkit::identify;

namespace {

int axis_index(const std::string& axis) {
  return axis == "x" ? 0 : axis == "y" ? 1 : 2;
}

id::EmmHistory emm_history(const ManoeuvreHistory& history, const std::string& axis) {
  id::EmmHistory h;
  h.name = history.manoeuvre.name;
  h.time = history.data.column("time");
  h.rate = history.data.column("omega_" + axis);
  h.rate_derivative = history.data.column("omega_dot_" + axis);
  h.torque = history.data.column("gamma_s_" + axis);
  return h;
}

Prediction prediction(const std::string& model, const ManoeuvreHistory& history,
                      const std::string& axis, const Eigen::VectorXd& time,
                      const Eigen::VectorXd& predicted) {
  Prediction p;
  p.model = model;
  p.manoeuvre = history.manoeuvre.name;
  p.signal = "gamma_s_" + axis;
  p.unit = history.data.unit(p.signal);
  const Eigen::Index n = std::min(time.size(), predicted.size());
  p.time = time.head(n);
  p.measured = history.data.column(p.signal).head(n);
  p.predicted = predicted.head(n);
  const double dt = (p.time(n - 1) - p.time(0)) / static_cast<double>(n - 1);
  p.score = id::score_prediction(p.predicted, p.measured, dt);
  return p;
}

// Scores a three-axis model's free run of every training and held-out history on Gamma_s of each
// excited axis. simulate(h) returns the run at the times of h, Gamma_s x, y, z in its first three
// columns, or an empty matrix when the model could not run (it has recorded the failure); a run
// that is not finite is a failure ("<model>: the <run> of '<manoeuvre>' is not finite").
template <class Simulate>
void score_free_runs(ModelResult& result, const std::vector<ManoeuvreHistory>& training,
                     const std::vector<ManoeuvreHistory>& held_out, const std::string& run,
                     const Simulate& simulate) {
  const auto score = [&](const ManoeuvreHistory& h, std::vector<Prediction>& into) {
    const Eigen::MatrixXd torque = simulate(h);
    if (torque.size() == 0) {
      return;
    }
    const Eigen::VectorXd time = h.data.column("time");
    for (const std::string& axis : excited_axes(h.manoeuvre)) {
      into.push_back(prediction(result.model, h, axis, time, torque.col(axis_index(axis))));
    }
    if (!torque.allFinite()) {
      result.failures.push_back(result.model + ": the " + run + " of '" + h.manoeuvre.name +
                                "' is not finite");
    }
  };
  for (const ManoeuvreHistory& h : training) {
    score(h, result.training_fit);
  }
  for (const ManoeuvreHistory& h : held_out) {
    score(h, result.held_out);
  }
}

// The coupled run (coupled_run.hpp) of every held-out manoeuvre, the model made fresh for each by
// make_stepper(history).
template <class MakeStepper>
void run_coupled_held_out(ModelResult& result, const std::vector<ManoeuvreHistory>& held_out,
                          const Spacecraft& spacecraft, const MakeStepper& make_stepper) {
  for (const ManoeuvreHistory& h : held_out) {
    const std::unique_ptr<SloshStepper> model = make_stepper(h);
    result.coupled.push_back(
        run_coupled(*model, h, spacecraft.inertia, spacecraft.disturbance_torque));
  }
}

double sample_step(const ManoeuvreHistory& history) {
  return id::median_step(history.data, "time");
}

/// Distance of the tank centre from the body axis through O: the lever of a tangential slosh mass.
double lever_arm(const Eigen::Vector3d& tank_centre, const std::string& axis) {
  Eigen::Vector3d off_axis = tank_centre;
  off_axis(axis_index(axis)) = 0.0;
  return off_axis.norm();
}

// Below this the tank sits on the axis (well inside any real tank's radius), and a mass moving
// tangentially about the axis has no lever to act through.
constexpr double kMinimumLeverArm = 1e-3; // m

const std::vector<std::string> kNarxOutputs{"gamma_s_x", "gamma_s_y", "gamma_s_z"};
const std::vector<std::string> kNarxInputs{"omega_x",     "omega_y",     "omega_z",
                                           "omega_dot_x", "omega_dot_y", "omega_dot_z"};

id::NarxHistory narx_history(const ManoeuvreHistory& history) {
  return {id::select_columns(history.data, kNarxOutputs).values,
          id::select_columns(history.data, kNarxInputs).values};
}

std::vector<id::NarxHistory> narx_histories(const std::vector<ManoeuvreHistory>& training) {
  std::vector<id::NarxHistory> histories;
  for (const ManoeuvreHistory& h : training) {
    histories.push_back(narx_history(h));
  }
  return histories;
}

// The options of either NARX for the torques and rates, the rest at their defaults.
template <class Options> Options narx_options() {
  Options options;
  options.output_names = kNarxOutputs;
  options.input_names = kNarxInputs;
  return options;
}

// One model of the three torques driven by the three rates and their derivatives, fitted over all
// training histories at once, each held-out manoeuvre simulated in free run from rest.
ModelResult fit_and_score_narx(const std::vector<ManoeuvreHistory>& training,
                               const std::vector<ManoeuvreHistory>& held_out,
                               const Spacecraft& spacecraft) {
  ModelResult result;
  result.model = "narx";
  const id::NarxModel narx =
      id::fit_narx(narx_histories(training), narx_options<id::NarxOptions>());
  score_free_runs(result, training, held_out, "free run", [&](const ManoeuvreHistory& h) {
    return Eigen::MatrixXd(narx.simulate(narx_history(h).inputs));
  });
  run_coupled_held_out(result, held_out, spacecraft,
                       [&](const ManoeuvreHistory&) { return narx_stepper(narx); });
  if (!narx.stable()) {
    result.failures.push_back("narx: the output recursion is unstable (spectral radius " +
                              number_text(narx.spectral_radius, 8) + " >= 1)");
  }
  std::ostringstream tables;
  tables << "Polynomial NARX, " << narx.output_lags << " output lags, " << narx.input_lags
         << " input lag(s), input monomials up to degree " << narx.input_degree << ": "
         << narx.terms() << " of " << narx.coefficients.size()
         << " coefficients kept by STLSQ; spectral radius of the output recursion "
         << number_text(narx.spectral_radius, 8) << ".\n\n| regressor |";
  for (const std::string& output : kNarxOutputs) {
    tables << " " << output << " |";
  }
  tables << "\n|---|---|---|---|\n";
  for (Eigen::Index j = 0; j < narx.coefficients.rows(); ++j) {
    const std::string& name = narx.regressor_names[static_cast<std::size_t>(j)];
    if (!narx.coefficients.row(j).isZero(0.0)) {
      tables << "| " << name << " |";
      for (Eigen::Index c = 0; c < narx.coefficients.cols(); ++c) {
        tables << " " << number_text(narx.coefficients(j, c), 6) << " |";
      }
      tables << "\n";
    }
  }
  tables << "\n";
  result.coefficients_markdown = tables.str();
  if (result.failures.empty()) {
    std::ostringstream file;
    id::write_narx_model_file(file, {narx, id::median_step(training.front().data, "time")});
    result.model_file_name = model_file_name("narx");
    result.model_file_text = file.str();
  }
  return result;
}

// The neural NARX of the same torques, rates and lags as the NARX (identify/neural_narx.hpp),
// fitted over all training histories at once, every history simulated in free run from rest; a
// free run that diverges, or one of a training history, refuses the model.
ModelResult fit_and_score_neural_narx(const std::vector<ManoeuvreHistory>& training,
                                      const std::vector<ManoeuvreHistory>& held_out,
                                      const Spacecraft& spacecraft) {
  ModelResult result;
  result.model = "neural_narx";
  const id::NeuralNarxFit fit =
      id::fit_neural_narx(narx_histories(training), narx_options<id::NeuralNarxOptions>());
  const id::NeuralNarxModel& model = fit.model;
  if (!fit.failure.empty()) {
    result.failures.push_back("neural_narx: " + fit.failure);
  }
  score_free_runs(result, training, held_out, "free run", [&](const ManoeuvreHistory& h) {
    Eigen::MatrixXd run = model.simulate(narx_history(h).inputs);
    const std::string failure = model.free_run_failure(run);
    if (run.allFinite() && !failure.empty()) { // score_free_runs reports a run not finite
      result.failures.push_back("neural_narx: " + failure + " ('" + h.manoeuvre.name + "')");
    }
    return run;
  });
  run_coupled_held_out(result, held_out, spacecraft,
                       [&](const ManoeuvreHistory&) { return neural_narx_stepper(model); });
  const double dt = id::median_step(training.front().data, "time");
  std::ostringstream tables;
  tables << "Neural NARX, " << model.output_lags << " output lags, " << model.input_lags
         << " input lag(s), " << model.hidden_weights.rows() << " tanh units"
         << (model.linear_skip ? " and a linear skip term" : "") << ", "
         << model.parameters().size() << " parameters, sample step " << number_text(dt, 6)
         << " s: L-BFGS " << fit.iterations << " iterations (stop: " << fit.stop
         << "), parameters of iteration " << fit.best_iteration
         << " kept (early stopping); RMS standardised free-run error on the validation tails "
         << number_text(fit.linear_validation, 4) << " for the linear start, "
         << number_text(fit.validation, 4) << " kept; one-step loss "
         << number_text(fit.training_loss, 4) << ". The weights are in `"
         << model_file_name("neural_narx") << "`.\n\n";
  result.coefficients_markdown = tables.str();
  if (result.failures.empty()) {
    std::ostringstream file;
    id::write_neural_narx_model_file(file, model, dt);
    result.model_file_name = model_file_name("neural_narx");
    result.model_file_text = file.str();
  }
  return result;
}

// SINDy with control on the second-order state (Gamma_s, Gamma_s') of the three axes, driven by
// Omega and Omega'; Gamma_s' is the Savitzky-Golay derivative of the recorded torque (cubic over
// 21 samples), and the state derivatives are taken the same way.
constexpr int kSindyHalfWindow = 10;

const std::vector<std::string> kSindyStates{"gamma_s_x",     "gamma_s_y",     "gamma_s_z",
                                            "gamma_s_dot_x", "gamma_s_dot_y", "gamma_s_dot_z"};

id::SindyHistory sindy_history(const ManoeuvreHistory& history) {
  id::SindyHistory h;
  h.time = history.data.column("time");
  const double dt = id::median_step(history.data, "time");
  const Eigen::MatrixXd torque = id::select_columns(history.data, kNarxOutputs).values;
  h.states.resize(torque.rows(), 6);
  h.states.leftCols(3) = torque;
  for (Eigen::Index c = 0; c < 3; ++c) {
    h.states.col(3 + c) = id::savitzky_golay(torque.col(c), dt, kSindyHalfWindow, 3, 1);
  }
  h.inputs = id::select_columns(history.data, kNarxInputs).values;
  return h;
}

// Fitted on all training histories at once; each history simulated (RK4) from rest.
ModelResult fit_and_score_sindy(const std::vector<ManoeuvreHistory>& training,
                                const std::vector<ManoeuvreHistory>& held_out,
                                const Spacecraft& spacecraft) {
  ModelResult result;
  result.model = "sindy";
  std::vector<id::SindyHistory> histories;
  for (const ManoeuvreHistory& h : training) {
    histories.push_back(sindy_history(h));
  }
  id::SindyOptions options;
  options.state_names = kSindyStates;
  options.input_names = kNarxInputs;
  options.library.polynomial_degree = 2; // the products Omega_i Omega_j, Omega_i Omega'_j, ...
  options.library.include_constant = false;
  options.derivative.method = id::DerivativeMethod::savitzky_golay;
  options.derivative.half_window = kSindyHalfWindow;
  const id::SindyModel sindy = id::fit_sindy(histories, options);
  score_free_runs(result, training, held_out, "simulation", [&](const ManoeuvreHistory& h) {
    const id::SindyHistory history = sindy_history(h);
    try {
      return Eigen::MatrixXd(
          sindy.simulate(Eigen::VectorXd::Zero(6), history.time, history.inputs));
    } catch (const std::runtime_error& error) { // diverged: no prediction of this history
      result.failures.push_back("sindy: the simulation of '" + h.manoeuvre.name +
                                "' failed: " + error.what());
      return Eigen::MatrixXd();
    }
  });
  run_coupled_held_out(result, held_out, spacecraft, [&](const ManoeuvreHistory& h) {
    return sindy_stepper(sindy, sample_step(h));
  });
  result.coefficients_markdown = "SINDy with control, threshold " + number_text(sindy.threshold) +
                                 " (normalised), library: monomials of the states and inputs up to "
                                 "degree 2; Gamma_s' is the Savitzky-Golay derivative of the "
                                 "torque (cubic, 21 samples).\n\n```\n" +
                                 sindy.equations(6) + "```\n\n";
  if (result.failures.empty()) {
    result.model_file_name = model_file_name("sindy");
    result.model_file_text = sindy.equations(17);
  }
  return result;
}

const std::vector<std::string> kSloshForce{"force_s_x", "force_s_y", "force_s_z"};

// Hankel DMDc of the load channels, Gamma_s and F_s about x, y, z (Gamma_s first: the columns
// score_free_runs reads), driven by Omega and Omega' about x, y, z. Two delays: the sampled
// equation of one linear mode per channel seen through its load (hankel_dmdc.hpp), and with six
// channels observing the same liquid, room for up to six oscillating modes.
constexpr int kDmdcDelays = 2;
// An eigenvalue below this decays by 1e-9 in one step, faster than any sampled dynamics: what the
// fit leaves of a channel that never moved (its rows of A are zero).
constexpr double kVanishingEigenvalue = 1e-9;

const std::vector<std::string> kDmdcOutputs{"gamma_s_x", "gamma_s_y", "gamma_s_z",
                                            "force_s_x", "force_s_y", "force_s_z"};

id::HankelDmdcHistory dmdc_history(const ManoeuvreHistory& history) {
  return {id::select_columns(history.data, kDmdcOutputs).values,
          id::select_columns(history.data, kNarxInputs).values};
}

std::string complex_text(std::complex<double> z, int digits) {
  return number_text(z.real(), digits) + (z.imag() < 0.0 ? " - " : " + ") +
         number_text(std::abs(z.imag()), digits) + "i";
}

// Fitted over all training histories at once, every history simulated in free run from rest.
ModelResult fit_and_score_dmdc(const std::vector<ManoeuvreHistory>& training,
                               const std::vector<ManoeuvreHistory>& held_out,
                               const Spacecraft& spacecraft) {
  ModelResult result;
  result.model = "dmdc";
  std::vector<id::HankelDmdcHistory> histories;
  for (const ManoeuvreHistory& h : training) {
    histories.push_back(dmdc_history(h));
  }
  const double dt = id::median_step(training.front().data, "time");
  id::HankelDmdcOptions options;
  options.delays = kDmdcDelays;
  const id::HankelDmdcModel dmdc = id::fit_hankel_dmdc(histories, dt, options);
  const std::string failure = dmdc.failure();
  if (!failure.empty()) {
    result.failures.push_back("dmdc: " + failure);
  }
  score_free_runs(result, training, held_out, "free run", [&](const ManoeuvreHistory& h) {
    return Eigen::MatrixXd(dmdc.simulate(dmdc_history(h).inputs));
  });
  run_coupled_held_out(result, held_out, spacecraft,
                       [&](const ManoeuvreHistory&) { return dmdc_stepper(dmdc); });
  std::ostringstream tables;
  tables << "Hankel DMDc of Gamma_s and F_s (x, y, z), " << dmdc.delays
         << " delays, inputs Omega and Omega' (x, y, z) at " << dmdc.delays + 1
         << " samples, sample step " << number_text(dt, 6) << " s: rank " << dmdc.rank << " of "
         << dmdc.singular_values.size() << " kept (energy " << number_text(options.energy, 14)
         << "), fit error " << number_text(dmdc.fit_error, 3) << ", spectral radius of A "
         << number_text(dmdc.spectral_radius(), 8)
         << ". Continuous eigenvalue s = log(lambda) / dt, frequency = abs(Im s) / (2 pi), "
            "damping ratio = -Re s / abs(s):\n\n"
         << "| discrete eigenvalue | continuous eigenvalue [1/s] | frequency [Hz] | damping ratio "
            "|\n|---|---|---|---|\n";
  const Eigen::VectorXcd continuous = dmdc.continuous_eigenvalues();
  const Eigen::VectorXd frequencies = dmdc.frequencies_hz();
  const Eigen::VectorXd damping = dmdc.damping_ratios();
  int vanishing = 0;
  for (Eigen::Index i = 0; i < dmdc.eigenvalues.size(); ++i) {
    if (std::abs(dmdc.eigenvalues(i)) < kVanishingEigenvalue) {
      ++vanishing;
      continue;
    }
    tables << "| " << complex_text(dmdc.eigenvalues(i), 8) << " | "
           << complex_text(continuous(i), 6) << " | " << number_text(frequencies(i), 5) << " | "
           << number_text(damping(i), 4) << " |\n";
  }
  tables << "\n";
  if (vanishing > 0) {
    tables << vanishing << " eigenvalue(s) below " << number_text(kVanishingEigenvalue, 1)
           << " in magnitude (the delays of channels that never moved, or directions the kept "
              "rank drops) are left out: they vanish within a step and have no continuous "
              "counterpart.\n\n";
  }
  result.coefficients_markdown = tables.str();
  if (result.failures.empty()) {
    std::ostringstream file;
    const auto names = [](const std::vector<std::string>& list) {
      std::string text;
      for (const std::string& name : list) {
        text += (text.empty() ? "" : ",") + name;
      }
      return text;
    };
    const Eigen::IOFormat csv(Eigen::FullPrecision, Eigen::DontAlignCols, ",", "\n");
    file << "# Hankel DMDc (hankel_dmdc.hpp): x[k+1] = A x[k] + B v[k], x[k] = [y[k]; ...; "
            "y[k-q+1]], v[k] = [u[k+1]; ...; u[k-q+1]], y[-1] = ... = 0 (from rest)\n"
         << "# sample step " << number_text(dt, 10) << " s, delays q = " << dmdc.delays << ", rank "
         << dmdc.rank << "\n# outputs y: " << names(kDmdcOutputs)
         << "\n# inputs u: " << names(kNarxInputs) << "\n# A: " << dmdc.state_matrix.rows() << " x "
         << dmdc.state_matrix.cols() << "\n"
         << dmdc.state_matrix.format(csv) << "\n# B: " << dmdc.input_matrix.rows() << " x "
         << dmdc.input_matrix.cols() << "\n"
         << dmdc.input_matrix.format(csv) << "\n";
    result.model_file_name = model_file_name("dmdc");
    result.model_file_text = file.str();
  }
  return result;
}

// Gamma_s is fitted on the axes the manoeuvre excites (those it is scored on), F_s on all three.
id::NonlinearEmmHistory nonlinear_emm_history(const ManoeuvreHistory& history) {
  return {history.manoeuvre.name,
          history.data.column("time"),
          id::select_columns(history.data, {"omega_x", "omega_y", "omega_z"}).values,
          id::select_columns(history.data, {"omega_dot_x", "omega_dot_y", "omega_dot_z"}).values,
          id::select_columns(history.data, kNarxOutputs).values,
          id::select_columns(history.data, kSloshForce).values,
          history.manoeuvre.axes};
}

// The start: half the liquid at the tank centre, one natural frequency for the three spring axes
// (the median dominant frequency of the training torques), damping ratio 0.05, no non-rotating
// inertia. The fit holds r_0 first, then frees it (identify/nonlinear_emm.hpp).
id::NonlinearEmmFitOptions nonlinear_emm_options(const std::vector<ManoeuvreHistory>& training,
                                                 const Spacecraft& spacecraft) {
  std::vector<double> frequencies;
  for (const ManoeuvreHistory& h : training) {
    const double dt = id::median_step(h.data, "time");
    for (const std::string& axis : excited_axes(h.manoeuvre)) {
      frequencies.push_back(id::dominant_frequency(h.data.column("gamma_s_" + axis), dt));
    }
  }
  std::nth_element(frequencies.begin(), frequencies.begin() + frequencies.size() / 2,
                   frequencies.end());
  id::NonlinearEmmFitOptions o;
  o.total_mass = spacecraft.total_mass;
  o.maximum_slosh_mass = spacecraft.liquid_mass;
  o.maximum_non_rotating_inertia = spacecraft.liquid_inertia_bound;
  o.start.slosh_mass = 0.5 * spacecraft.liquid_mass;
  o.start.natural_frequency.setConstant(2.0 * M_PI * frequencies[frequencies.size() / 2]);
  o.start.damping_ratio.setConstant(0.05);
  o.start.rest_position = spacecraft.tank_centre;
  o.fit_rest_position = true;
  return o;
}

ModelResult fit_and_score_nonlinear_emm(const std::vector<ManoeuvreHistory>& training,
                                        const std::vector<ManoeuvreHistory>& held_out,
                                        const Spacecraft& spacecraft) {
  ModelResult result;
  result.model = "nonlinear_emm";
  std::vector<id::NonlinearEmmHistory> histories;
  for (const ManoeuvreHistory& h : training) {
    histories.push_back(nonlinear_emm_history(h));
  }
  const id::NonlinearEmmFit fit =
      id::fit_nonlinear_emm(histories, nonlinear_emm_options(training, spacecraft));
  if (!fit.converged) {
    result.failures.push_back("nonlinear_emm: Ipopt returned " + fit.ipopt_status + " after " +
                              std::to_string(fit.iterations) + " iterations");
  }
  score_free_runs(result, training, held_out, "simulation", [&](const ManoeuvreHistory& h) {
    return Eigen::MatrixXd(
        id::simulate_nonlinear_emm(fit.parameters, spacecraft.total_mass, nonlinear_emm_history(h))
            .slosh_torque);
  });
  run_coupled_held_out(result, held_out, spacecraft, [&](const ManoeuvreHistory& h) {
    return nonlinear_emm_stepper(fit.parameters, spacecraft.total_mass, sample_step(h));
  });
  std::ostringstream tables;
  tables << "One slosh mass on springs along the body axes in the rotating frame, fitted to "
            "Gamma_s and F_s of the three axes over "
         << training.size() << " training histories (total mass "
         << number_text(spacecraft.total_mass, 6) << " kg; Ipopt " << fit.ipopt_status << ", "
         << fit.iterations << " iterations):\n\n"
         << "| parameter | value | standard error |\n|---|---|---|\n";
  const Eigen::VectorXd values = fit.parameters.to_vector();
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    tables << "| " << id::NonlinearEmmParameters::names()[static_cast<std::size_t>(i)] << " | "
           << number_text(values(i), 8) << " | " << number_text(fit.standard_errors(i), 3)
           << " |\n";
  }
  tables << "\nNatural frequencies "
         << number_text(fit.parameters.natural_frequency(0) / (2 * M_PI), 5) << ", "
         << number_text(fit.parameters.natural_frequency(1) / (2 * M_PI), 5) << ", "
         << number_text(fit.parameters.natural_frequency(2) / (2 * M_PI), 5)
         << " Hz (x, y, z springs); residual standard deviation of Gamma_s "
         << number_text(fit.residual_std(0), 3) << ", " << number_text(fit.residual_std(1), 3)
         << ", " << number_text(fit.residual_std(2), 3) << " N m and of F_s "
         << number_text(fit.force_residual_std(0), 3) << ", "
         << number_text(fit.force_residual_std(1), 3) << ", "
         << number_text(fit.force_residual_std(2), 3) << " N.\n\n";
  result.coefficients_markdown = tables.str();
  if (result.failures.empty()) {
    std::ostringstream file;
    id::write_nonlinear_emm_model_file(file, fit, spacecraft.total_mass);
    result.model_file_name = model_file_name("nonlinear_emm");
    result.model_file_text = file.str();
  }
  return result;
}

} // namespace

std::string model_file_name(const std::string& model) {
  return model == "narx"          ? "narx_model.csv"
         : model == "neural_narx" ? "neural_narx_model.txt"
         : model == "sindy"       ? "sindy_model.txt"
         : model == "dmdc"        ? "dmdc_model.txt"
                                  : model + "_model.toml";
}

bool unstable_in_loop(const ModelResult& model) {
  return std::any_of(model.coupled.begin(), model.coupled.end(),
                     [](const CoupledRun& run) { return !run.bounded; });
}

std::vector<std::string> excited_axes(const Manoeuvre& manoeuvre) {
  std::vector<std::string> axes;
  for (const char a : manoeuvre.axes) {
    axes.emplace_back(1, a);
  }
  return axes;
}

ModelResult fit_and_score(const std::string& model, const std::vector<ManoeuvreHistory>& training,
                          const std::vector<ManoeuvreHistory>& held_out,
                          const Spacecraft& spacecraft) {
  if (model == "nonlinear_emm") {
    return fit_and_score_nonlinear_emm(training, held_out, spacecraft);
  }
  if (model == "narx") {
    return fit_and_score_narx(training, held_out, spacecraft);
  }
  if (model == "neural_narx") {
    return fit_and_score_neural_narx(training, held_out, spacecraft);
  }
  if (model == "sindy") {
    return fit_and_score_sindy(training, held_out, spacecraft);
  }
  if (model == "dmdc") {
    return fit_and_score_dmdc(training, held_out, spacecraft);
  }
  if (model != "four_coefficient" && model != "spring_mass" && model != "two_mode_spring_mass") {
    throw std::invalid_argument("campaign: unknown model '" + model + "'");
  }
  ModelResult result;
  result.model = model;
  std::ostringstream tables;
  std::vector<id::EmmAxisModel> axes;
  for (const std::string axis : {"x", "y", "z"}) {
    std::vector<id::EmmHistory> histories;
    std::vector<const ManoeuvreHistory*> sources;
    for (const ManoeuvreHistory& h : training) {
      if (h.manoeuvre.axes.find(axis) != std::string::npos) {
        histories.push_back(emm_history(h, axis));
        sources.push_back(&h);
      }
    }
    if (histories.empty()) {
      continue;
    }
    id::EmmFitOptions options;
    options.kind = model == "spring_mass"            ? id::EmmKind::spring_mass
                   : model == "two_mode_spring_mass" ? id::EmmKind::two_mode_spring_mass
                                                     : id::EmmKind::four_coefficient;
    const bool spring_mass = options.kind != id::EmmKind::four_coefficient;
    if (spring_mass) {
      options.maximum_slosh_mass = spacecraft.liquid_mass;
      options.lever_arm = lever_arm(spacecraft.tank_centre, axis);
      if (options.lever_arm < kMinimumLeverArm) {
        tables << "Axis " << axis << ": the tank centre lies on the axis (lever arm "
               << number_text(options.lever_arm, 3)
               << " m), so a tangential slosh mass has no lever; not fitted.\n\n";
        continue;
      }
    }
    const id::EmmFitResult fit = id::fit_emm(histories, options);
    if (!fit.converged) {
      result.failures.push_back(model + " axis " + axis + ": Ipopt returned " + fit.ipopt_status +
                                " after " + std::to_string(fit.iterations) + " iterations");
    }
    if (!fit.degenerate.empty()) {
      result.failures.push_back(model + " axis " + axis + " is degenerate: " + fit.degenerate);
    }
    tables << "Axis " << axis << " (" << histories.size() << " training histories; Ipopt "
           << fit.ipopt_status << ", " << fit.iterations << " iterations):\n\n"
           << "| coefficient | value | standard error |\n|---|---|---|\n";
    for (Eigen::Index a = 0; a < fit.parameters.size(); ++a) {
      tables << "| " << fit.parameter_names[static_cast<std::size_t>(a)] << " | "
             << number_text(fit.parameters(a), 8) << " | " << number_text(fit.standard_errors(a), 3)
             << " |\n";
    }
    tables << "\nNatural frequency " << number_text(fit.natural_frequency / (2.0 * M_PI), 5)
           << " Hz (" << number_text(fit.natural_frequency, 6) << " +- "
           << number_text(fit.natural_frequency_error, 2) << " rad/s), damping ratio "
           << number_text(fit.damping_ratio, 5) << " +- "
           << number_text(fit.damping_ratio_error, 2);
    if (spring_mass) {
      tables << ", slosh mass " << number_text(fit.slosh_mass, 6) << " kg at lever arm "
             << number_text(fit.lever_arm, 4) << " m";
    }
    if (options.kind == id::EmmKind::two_mode_spring_mass) {
      const id::EmmMode& second = fit.second_mode;
      tables << "; second mode " << number_text(second.natural_frequency / (2.0 * M_PI), 5)
             << " Hz (" << number_text(second.natural_frequency, 6) << " +- "
             << number_text(second.natural_frequency_error, 2) << " rad/s), damping ratio "
             << number_text(second.damping_ratio, 5) << " +- "
             << number_text(second.damping_ratio_error, 2) << ", slosh mass "
             << number_text(second.slosh_mass, 6) << " kg";
    }
    tables << ".\n\n";
    if (fit.slosh_mass_on_bound) {
      result.slosh_mass_on_bound = true;
      result.notes.push_back(model + " axis " + axis + ": the slosh mass (" +
                             number_text(fit.slosh_mass + fit.second_mode.slosh_mass, 6) +
                             " kg) ends on its bound, the liquid's " +
                             number_text(spacecraft.liquid_mass, 6) +
                             " kg: the data ask for more mass than the tank holds");
    }
    for (std::size_t h = 0; h < histories.size(); ++h) {
      result.training_fit.push_back(
          prediction(model, *sources[h], axis, fit.fitted_time[h], fit.fitted_torque[h]));
    }
    for (const ManoeuvreHistory& h : held_out) {
      if (h.manoeuvre.axes.find(axis) == std::string::npos) {
        continue;
      }
      const id::EmmHistory history = emm_history(h, axis);
      result.held_out.push_back(prediction(model, h, axis, history.time,
                                           id::simulate_emm(fit.kind, fit.parameters, history)));
    }
    axes.push_back({axis, fit});
  }
  run_coupled_held_out(result, held_out, spacecraft, [&](const ManoeuvreHistory& h) {
    return emm_stepper(axes, sample_step(h));
  });
  result.coefficients_markdown = tables.str();
  if (result.failures.empty() && !axes.empty()) {
    std::ostringstream file;
    id::write_emm_model_file(file, axes);
    result.model_file_name = model_file_name(model);
    result.model_file_text = file.str();
  }
  return result;
}

} // namespace sloshkit::cli::campaign
