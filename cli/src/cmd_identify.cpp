// `slosh identify`: fits a reduced model to history CSVs and scores it on held-out histories.
//   --model four_coefficient | spring_mass   EMM fit with Ipopt (per axis, --rate/--torque columns)
//   --model sindy                            SINDy with control (--states, --inputs)
//   --model dmd | dmdc                       DMD of --channels (optionally delay-embedded) / DMDc
// Training histories (--train) are fitted; test histories (--test, or the part after --split-time
// of every training history) are predicted from rest / from their first samples and scored:
// NRMSE, peak error, dominant-frequency error, each marked interpolation or extrapolation (the test
// input's peak within or beyond the training inputs' peak). Outputs in --output, all or nothing:
//   emm_model.toml (EMM; the coupling's EMM plant reads it) or sindy_model.txt / dmd_model.txt,
//   report.md (tables), plot.svg (measured against predicted for every scored history).
// An EMM fit that Ipopt does not converge (e.g. --max-iterations reached) or that is degenerate
// (the rate's coefficients indistinguishable from zero, emm_fit.hpp), and a DMD or DMDc fit that
// is not finite or unstable (dmd_failure, dmd.hpp), is a solver failure:
// report.md and plot.svg are still written, the model file is not, and the exit status is 3.
// A SINDy model whose simulation of a history diverges keeps its model file (the coefficients are
// the fit's result); the report records the failure and the exit status is 3.
#include "commands.hpp"
#include "report/svg_plot.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/dmd.hpp"
#include "sloshkit/identify/emm_fit.hpp"
#include "sloshkit/identify/scoring.hpp"
#include "sloshkit/identify/sindy.hpp"
#include "sloshkit/table/units.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sloshkit::cli {
namespace {

namespace id = sloshkit::identify;
namespace fs = std::filesystem;

struct IdentifyOptions {
  std::string model = "four_coefficient";
  std::vector<std::string> train;
  std::vector<std::string> test;
  std::string time = "time";
  std::string rate;
  std::string rate_derivative;
  std::string torque;
  std::vector<std::string> axes{"x"};
  std::string axis; // the axis being fitted (set per axis from `axes`)
  double lever_arm = 0.15;
  int max_iterations = id::EmmFitOptions{}.max_iterations;
  std::vector<double> emm_start;      // Ipopt's starting coefficients (empty: equation error)
  std::string initial_state = "free"; // EMM: "free" (fitted) or "rest" (zero at the first sample)
  std::vector<std::string> states;
  std::vector<std::string> inputs;
  std::vector<std::string> channels;
  int degree = 2;
  int fourier = 0;
  std::vector<std::string> terms;
  double threshold = 0.05;
  std::string optimizer = "stlsq";
  std::string derivative = "finite_difference";
  std::vector<std::string> derivative_columns; // given state derivatives, one per state
  int sg_window = 2 * id::DerivativeOptions{}.half_window + 1;
  int sg_order = id::DerivativeOptions{}.polynomial_order;
  bool sg_given = false;
  double ridge = 0.0;
  bool no_constant = false;
  bool weak = false;
  int weak_window = 101;
  int cv_folds = 0;
  int ensemble = 0;
  int delays = 1;
  int rank = 0;
  std::string dmd_variant = "exact";
  double dt = 0.0;
  double min_frequency = 0.0;
  double split_time = std::numeric_limits<double>::quiet_NaN(); // NaN: no --split-time
  bool split_time_given = false;
  double from = -std::numeric_limits<double>::infinity(); // --from / --to: the time window kept
  double to = std::numeric_limits<double>::infinity();
  bool window_given = false;
  std::string output;
};

// One scored history: what was measured and what the model predicted.
struct Scored {
  std::string name;
  std::string role;   // "fit" or "held-out"
  std::string regime; // "interpolation" or "extrapolation" (held-out only)
  std::string signal;
  std::string unit;
  Eigen::VectorXd time;
  Eigen::VectorXd measured;
  Eigen::VectorXd predicted;
  id::PredictionScore score;
};

std::string fixed(double value, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << value;
  return s.str();
}

// The columns a model reads from every history and the quantity each must hold (units.hpp);
// std::nullopt: a SINDy or DMD column, used in the unit it is given in. Column defaults follow
// the coupling's history: omega_<axis>, omega_dot_<axis> (if present), gamma_s_<axis>.
std::vector<std::pair<std::string, std::optional<table::Quantity>>>
model_columns(const IdentifyOptions& options, const table::NumericTable& history) {
  std::vector<std::pair<std::string, std::optional<table::Quantity>>> columns{
      {options.time, table::Quantity::time}};
  if (options.model == "four_coefficient" || options.model == "spring_mass") {
    for (const std::string& axis : options.axes) {
      if (axis != "x" && axis != "y" && axis != "z") {
        continue; // refused with its message by run_emm
      }
      columns.emplace_back(options.rate.empty() ? "omega_" + axis : options.rate,
                           table::Quantity::rate);
      columns.emplace_back(options.torque.empty() ? "gamma_s_" + axis : options.torque,
                           table::Quantity::torque);
      const std::string derivative =
          options.rate_derivative.empty() ? "omega_dot_" + axis : options.rate_derivative;
      if (!options.rate_derivative.empty() || history.find(derivative) >= 0) {
        columns.emplace_back(derivative, table::Quantity::angular_acceleration);
      }
    }
  } else {
    for (const auto* names :
         {&options.states, &options.inputs, &options.channels, &options.derivative_columns}) {
      for (const std::string& name : *names) {
        columns.emplace_back(name, std::nullopt);
      }
    }
  }
  return columns;
}

// Reads one history: checks and converts to SI the units of the columns the model reads (notes
// say which columns and conversions), requires increasing time; resamples it at --dt, or, when
// its steps are not uniform (the coupling shortens its last step to land on end_time), at its
// median step, which keeps every sample of a uniform part unchanged. Such resampling is recorded
// in `notes`.
id::Dataset load_history(const std::string& path, const IdentifyOptions& options,
                         std::vector<std::string>& notes) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open history file '" + path + "'");
  }
  table::NumericTable history = table::read_numeric_csv(in, path);
  std::vector<table::ColumnReading> readings;
  for (const auto& [name, quantity] : model_columns(options, history)) {
    if (quantity) {
      readings.push_back(table::convert_column(history, name, *quantity));
    } else {
      const std::string& unit = history.units[history.index(name)];
      readings.push_back({name, unit, unit, 1.0});
    }
  }
  table::require_increasing(history, options.time);
  notes.push_back("`" + path + "`: columns used " + table::describe(readings));
  const id::Dataset data = id::dataset_of(history);
  if (options.dt > 0.0) {
    return id::resample_uniform(data, options.time, options.dt);
  }
  if (data.samples() < 3) {
    throw InputError(path + ": a history needs at least 3 samples, got " +
                     std::to_string(data.samples()));
  }
  bool resampled = false;
  id::Dataset uniform = id::uniform_history(data, options.time, &resampled);
  if (resampled) {
    notes.push_back("`" + path + "` is not uniformly sampled; resampled at its median step " +
                    fixed(id::median_step(data, options.time), 6) +
                    " s (linear interpolation; set --dt to choose)");
  }
  return uniform;
}

// --from / --to: the samples with from <= t <= to, at least 3 of them.
id::Dataset windowed(const id::Dataset& data, const IdentifyOptions& options) {
  if (!options.window_given) {
    return data;
  }
  const Eigen::VectorXd t = data.column(options.time);
  Eigen::Index inside = 0;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    inside += t(i) >= options.from && t(i) <= options.to ? 1 : 0;
  }
  if (inside < 3) {
    throw InputError("--from " + fixed(options.from, 6) + " --to " + fixed(options.to, 6) +
                     " keeps " + std::to_string(inside) + " samples of " + data.source +
                     ", whose time runs from " + fixed(t(0), 6) + " s to " +
                     fixed(t(t.size() - 1), 6) + " s; a history needs at least 3");
  }
  id::Dataset out = id::time_window(data, options.time, options.from, options.to);
  // A window that cuts the start is named like the test part of a split: it starts mid-record.
  if (options.from > t(0)) {
    out.source += " (t >= " + fixed(options.from, 6) + " s)";
  }
  if (options.to < t(t.size() - 1)) {
    out.source += " (t <= " + fixed(options.to, 6) + " s)";
  }
  return out;
}

// --split-time T must be a finite time inside the history: first time < T < last time.
void check_split_time(const IdentifyOptions& options, const id::Dataset& data) {
  if (!std::isfinite(options.split_time)) {
    throw InputError("--split-time " + fixed(options.split_time, 6) +
                     ": the split time must be a finite number of seconds");
  }
  const Eigen::VectorXd t = data.column(options.time);
  if (!(options.split_time > t(0) && options.split_time < t(t.size() - 1))) {
    throw InputError("--split-time " + fixed(options.split_time, 6) + " s lies outside " +
                     data.source + "'s time range; allowed: " + fixed(t(0), 6) + " s < T < " +
                     fixed(t(t.size() - 1), 6) + " s");
  }
}

double step_of(const Eigen::VectorXd& t) {
  return (t(t.size() - 1) - t(0)) / static_cast<double>(t.size() - 1);
}

Scored make_scored(const std::string& name, const std::string& role, const std::string& signal,
                   const std::string& unit, const Eigen::VectorXd& time,
                   const Eigen::VectorXd& measured, const Eigen::VectorXd& predicted,
                   double min_frequency) {
  Scored s;
  s.name = name;
  s.role = role;
  s.signal = signal;
  s.unit = unit;
  const Eigen::Index n = std::min(measured.size(), predicted.size());
  s.time = time.head(n);
  s.measured = measured.head(n);
  s.predicted = predicted.head(n);
  s.score = id::score_prediction(s.predicted, s.measured, step_of(s.time), min_frequency);
  return s;
}

std::string regime(double test_peak, double training_peak) {
  return test_peak <= training_peak * (1.0 + 1e-9) ? "interpolation" : "extrapolation";
}

void write_score_table(std::ostream& out, const std::vector<Scored>& scored) {
  out << "| history | signal | role | regime | NRMSE | peak error | f measured [Hz] | "
         "f model [Hz] | frequency error |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Scored& s : scored) {
    out << "| " << s.name << " | " << s.signal << " | " << s.role << " | "
        << (s.regime.empty() ? "-" : s.regime) << " | " << fixed(s.score.nrmse, 4) << " | "
        << fixed(s.score.peak_error, 3) << " | " << fixed(s.score.measured_frequency, 5) << " | "
        << fixed(s.score.predicted_frequency, 5) << " | " << fixed(s.score.frequency_error, 3)
        << " |\n";
  }
}

std::vector<report::LinePlot> plot_panels(const std::vector<Scored>& scored) {
  std::vector<report::LinePlot> panels;
  for (const Scored& s : scored) {
    report::LinePlot panel;
    panel.options.title = s.name + " (" + s.role + (s.regime.empty() ? "" : ", " + s.regime) +
                          "): NRMSE " + fixed(s.score.nrmse, 3);
    panel.options.x_label = "time [s]";
    panel.options.y_label = s.signal + (s.unit.empty() ? "" : " [" + s.unit + "]");
    panel.options.y_range_series = 1; // the measured history sets the scale
    panel.series.push_back(report::series_of("measured", s.time, s.measured, "#1f77b4"));
    panel.series.push_back(report::series_of("model", s.time, s.predicted, "#d62728", true));
    panels.push_back(panel);
  }
  return panels;
}

struct Histories {
  std::vector<id::Dataset> train;
  std::vector<id::Dataset> test;
  std::vector<std::string> notes;
};

Histories load_histories(const IdentifyOptions& options) {
  Histories h;
  if (options.window_given && !(options.from < options.to)) {
    throw InputError("--from " + fixed(options.from, 6) + " --to " + fixed(options.to, 6) +
                     ": the time window needs from < to");
  }
  for (const std::string& path : options.train) {
    id::Dataset data = windowed(load_history(path, options, h.notes), options);
    if (options.split_time_given) {
      check_split_time(options, data);
      auto [before, after] = id::split_at_time(data, options.time, options.split_time);
      before.source = data.source + " (t < " + fixed(options.split_time, 6) + " s)";
      after.source = data.source + " (t >= " + fixed(options.split_time, 6) + " s)";
      h.train.push_back(before);
      h.test.push_back(after);
    } else {
      h.train.push_back(data);
    }
  }
  for (const std::string& path : options.test) {
    h.test.push_back(windowed(load_history(path, options, h.notes), options));
  }
  return h;
}

id::EmmHistory emm_history(const id::Dataset& data, const IdentifyOptions& options) {
  id::EmmHistory h;
  h.name = data.source;
  h.time = data.column(options.time);
  h.rate = data.column(options.rate);
  if (!options.rate_derivative.empty()) {
    h.rate_derivative = data.column(options.rate_derivative);
  }
  h.torque = data.column(options.torque);
  if ((std::isfinite(options.split_time) || options.window_given) && h.time(0) > 0.0) {
    h.time = h.time.array() - h.time(0);
  }
  return h;
}

// Fits one axis; `given.axis` names it.
id::EmmFitResult run_emm_axis(const IdentifyOptions& given, const Histories& histories,
                              std::ostream& report, std::vector<Scored>& scored) {
  // Column defaults follow the coupling's history: omega_<axis>, omega_dot_<axis>, gamma_s_<axis>.
  IdentifyOptions options = given;
  if (options.rate.empty()) {
    options.rate = "omega_" + options.axis;
  }
  if (options.torque.empty()) {
    options.torque = "gamma_s_" + options.axis;
  }
  if (options.rate_derivative.empty() &&
      histories.train.front().has_column("omega_dot_" + options.axis)) {
    options.rate_derivative = "omega_dot_" + options.axis;
  }
  std::vector<id::EmmHistory> train;
  double training_peak = 0.0;
  for (const id::Dataset& d : histories.train) {
    train.push_back(emm_history(d, options));
    training_peak = std::max(training_peak, train.back().rate.cwiseAbs().maxCoeff());
  }
  id::EmmFitOptions fit_options;
  fit_options.kind =
      options.model == "spring_mass" ? id::EmmKind::spring_mass : id::EmmKind::four_coefficient;
  fit_options.lever_arm = options.lever_arm;
  fit_options.max_iterations = options.max_iterations;
  fit_options.initial_state_at_rest = options.initial_state == "rest";
  fit_options.start = Eigen::Map<const Eigen::VectorXd>(
      options.emm_start.data(), static_cast<Eigen::Index>(options.emm_start.size()));
  const auto start = std::chrono::steady_clock::now();
  const id::EmmFitResult fit = id::fit_emm(train, fit_options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string unit = histories.train.front().unit(options.torque);
  for (std::size_t h = 0; h < train.size(); ++h) {
    scored.push_back(make_scored(train[h].name, "fit", options.torque, unit, fit.fitted_time[h],
                                 train[h].torque, fit.fitted_torque[h], options.min_frequency));
  }
  for (const id::Dataset& d : histories.test) {
    const id::EmmHistory h = emm_history(d, options);
    // A time-split test part starts mid-manoeuvre: its initial state is fitted, not zero.
    const bool mid_record = d.source.find(" (t >= ") != std::string::npos;
    Scored s = make_scored(h.name, "held-out", options.torque, unit, h.time, h.torque,
                           id::simulate_emm(fit.kind, fit.parameters, h, mid_record),
                           options.min_frequency);
    s.regime = regime(h.rate.cwiseAbs().maxCoeff(), training_peak);
    scored.push_back(s);
  }
  report << "## Model: " << options.model << " (axis " << options.axis << ")\n\n";
  report << "Output-error fit, Hermite-Simpson collocation, Ipopt (MUMPS): **" << fit.ipopt_status
         << "** after " << fit.iterations << " iterations, " << fixed(seconds, 3) << " s"
         << (options.emm_start.empty() ? ", from the equation-error start"
                                       : ", from the --emm-start values")
         << (fit_options.initial_state_at_rest
                 ? "; every training history's initial slosh state held at rest"
                 : "; initial slosh states fitted")
         << ".\n\n";
  if (!fit.converged) {
    report << "**Not converged** (--max-iterations " << options.max_iterations
           << "): the coefficients below are Ipopt's last iterate, not a fit; no model file is "
              "written.\n\n";
  }
  if (!fit.degenerate.empty()) {
    report << "**Degenerate fit:** " << fit.degenerate << "; no model file is written.\n\n";
  }
  report << "| coefficient | value | standard error | equation-error start |\n|---|---|---|---|\n";
  for (Eigen::Index a = 0; a < fit.parameters.size(); ++a) {
    report << "| " << fit.parameter_names[static_cast<std::size_t>(a)] << " | "
           << fixed(fit.parameters(a), 8) << " | " << fixed(fit.standard_errors(a), 3) << " | "
           << fixed(fit.equation_error_start(a), 6) << " |\n";
  }
  report << "\nNatural frequency " << fixed(fit.natural_frequency, 6) << " +- "
         << fixed(fit.natural_frequency_error, 2) << " rad/s ("
         << fixed(fit.natural_frequency / (2.0 * M_PI), 6) << " Hz), damping ratio "
         << fixed(fit.damping_ratio, 6) << " +- " << fixed(fit.damping_ratio_error, 2)
         << ", residual standard deviation " << fixed(fit.residual_std, 4) << " " << unit << ".\n";
  if (fit.kind == id::EmmKind::spring_mass) {
    report << "Slosh mass " << fixed(fit.slosh_mass, 6) << " kg at lever arm "
           << fixed(fit.lever_arm, 4) << " m.\n";
  }
  report << "\nHeld-out histories are simulated from rest with the measured rate (the test part "
            "of a --split-time split from its least-squares initial state).\n\n";
  return fit;
}

// Returns one message per axis whose fit did not converge; emm_model.toml is staged only when
// every axis converged.
std::vector<std::string> run_emm(const IdentifyOptions& options, const Histories& histories,
                                 OutputFiles& files, std::ostream& report,
                                 std::vector<Scored>& scored) {
  if (options.axes.size() > 1 &&
      (!options.rate.empty() || !options.torque.empty() || !options.rate_derivative.empty())) {
    throw InputError("--rate, --rate-derivative and --torque name one axis's columns; with several "
                     "--axis values the defaults omega_<axis>, omega_dot_<axis>, gamma_s_<axis> "
                     "are used");
  }
  std::vector<id::EmmAxisModel> axes;
  for (const std::string& axis : options.axes) {
    if (axis != "x" && axis != "y" && axis != "z") {
      throw InputError("--axis must be x, y or z, got '" + axis + "'");
    }
    for (const id::EmmAxisModel& done : axes) {
      if (done.axis == axis) {
        throw InputError("--axis lists '" + axis + "' twice");
      }
    }
    IdentifyOptions one = options;
    one.axis = axis;
    axes.push_back({axis, run_emm_axis(one, histories, report, scored)});
  }
  std::vector<std::string> failures;
  for (const id::EmmAxisModel& done : axes) {
    if (!done.fit.converged) {
      failures.push_back("the EMM fit of axis " + done.axis + " did not converge: Ipopt returned " +
                         done.fit.ipopt_status + " after " + std::to_string(done.fit.iterations) +
                         " iterations (--max-iterations " + std::to_string(options.max_iterations) +
                         ")");
    }
    if (!done.fit.degenerate.empty()) {
      failures.push_back("the " + options.model + " fit of axis " + done.axis +
                         " is degenerate: " + done.fit.degenerate);
    }
  }
  if (failures.empty()) {
    files.stage("emm_model.toml", [&](std::ostream& out) { id::write_emm_model_file(out, axes); });
  }
  return failures;
}

// Refuses the SINDy settings that contradict each other or are out of range.
void check_sindy_options(const IdentifyOptions& options) {
  if (options.states.empty()) {
    throw InputError("--model sindy needs --states (the columns whose derivatives are modelled)");
  }
  if (!options.derivative_columns.empty()) {
    if (options.derivative_columns.size() != options.states.size()) {
      throw InputError("--derivative-columns names " +
                       std::to_string(options.derivative_columns.size()) + " columns for " +
                       std::to_string(options.states.size()) +
                       " --states; give one derivative column per state, in the same order");
    }
    if (options.weak) {
      throw InputError("--derivative-columns and --weak exclude each other: the weak form "
                       "never uses derivatives");
    }
  }
  if (options.sg_given) {
    if (options.derivative != "savitzky_golay") {
      throw InputError("--sg-window and --sg-order apply to --derivative savitzky_golay, not " +
                       options.derivative);
    }
    if (options.sg_window < 3 || options.sg_window % 2 == 0) {
      throw InputError("--sg-window " + std::to_string(options.sg_window) +
                       ": the Savitzky-Golay window must be an odd number of samples >= 3");
    }
    if (options.sg_order < 1 || options.sg_order >= options.sg_window) {
      throw InputError("--sg-order " + std::to_string(options.sg_order) +
                       ": the Savitzky-Golay polynomial order must be >= 1 (a derivative) and "
                       "below the window (" +
                       std::to_string(options.sg_window) + " samples)");
    }
  }
  if (!std::isfinite(options.ridge) || options.ridge < 0.0) {
    throw InputError("--ridge " + fixed(options.ridge, 6) +
                     ": the ridge weight must be a finite number >= 0");
  }
  if (options.ridge > 0.0 && options.optimizer != "stlsq") {
    throw InputError("--ridge applies to --optimizer stlsq (SR3 has its own relaxation)");
  }
}

// Terms kept per threshold (SindyModel::path): the user sees which terms a threshold drops.
void write_threshold_path(std::ostream& report, const id::SindyModel& model) {
  const bool cv = !model.cv_errors.empty();
  report << "### Threshold path\n\nThe model refitted on all rows at every threshold "
            "(normalised: the share of a derivative's RMS one term must explain); terms kept per "
            "equation, and the terms dropped on the way from the threshold above."
         << (cv ? " CV error: mean normalised validation MSE." : "") << "\n\n| threshold |";
  for (const std::string& s : model.state_names) {
    report << " " << s << "' terms |";
  }
  report << (cv ? " CV error |" : "") << " dropped |\n|---|";
  for (std::size_t i = 0; i < model.state_names.size() + (cv ? 2 : 1); ++i) {
    report << "---|";
  }
  report << "\n";
  for (std::size_t k = 0; k < model.path_thresholds.size(); ++k) {
    const Eigen::MatrixXd& xi = model.path_coefficients[k];
    report << "| " << fixed(model.path_thresholds[k], 4)
           << (model.path_thresholds[k] == model.threshold ? " (used)" : "") << " |";
    for (Eigen::Index i = 0; i < xi.cols(); ++i) {
      report << " " << (xi.col(i).array() != 0.0).count() << " |";
    }
    if (cv) {
      report << " " << fixed(model.cv_errors[k], 4) << " |";
    }
    std::string dropped;
    for (Eigen::Index i = 0; k > 0 && i < xi.cols(); ++i) {
      for (Eigen::Index j = 0; j < xi.rows(); ++j) {
        if (model.path_coefficients[k - 1](j, i) != 0.0 && xi(j, i) == 0.0) {
          dropped += (dropped.empty() ? "" : ", ") +
                     model.state_names[static_cast<std::size_t>(i)] +
                     "': " + model.feature_names[static_cast<std::size_t>(j)];
        }
      }
    }
    report << " " << (dropped.empty() ? "-" : dropped) << " |\n";
  }
  report << "\n";
}

// Returns a message per history whose simulation diverged; the model file is staged regardless,
// so the fitted coefficients are never lost.
std::vector<std::string> run_sindy(const IdentifyOptions& options, const Histories& histories,
                                   OutputFiles& files, std::ostream& report,
                                   std::vector<Scored>& scored) {
  check_sindy_options(options);
  id::SindyOptions sindy;
  sindy.state_names = options.states;
  sindy.input_names = options.inputs;
  sindy.library.polynomial_degree = options.degree;
  sindy.library.fourier_harmonics = options.fourier;
  sindy.library.include_constant = !options.no_constant;
  std::vector<std::string> variables = options.states;
  variables.insert(variables.end(), options.inputs.begin(), options.inputs.end());
  for (const std::string& text : options.terms) {
    sindy.library.custom_terms.push_back(id::parse_custom_term(text, variables));
  }
  sindy.threshold = options.threshold;
  sindy.ridge = options.ridge;
  sindy.threshold_path = true;
  sindy.optimizer =
      options.optimizer == "sr3" ? id::SindyOptimizer::sr3 : id::SindyOptimizer::stlsq;
  sindy.derivative.method = options.derivative == "savitzky_golay"
                                ? id::DerivativeMethod::savitzky_golay
                                : id::DerivativeMethod::finite_difference;
  sindy.derivative.half_window = (options.sg_window - 1) / 2;
  sindy.derivative.polynomial_order = options.sg_order;
  sindy.weak_form = options.weak;
  sindy.weak_window_samples = options.weak_window;
  sindy.cross_validation_folds = options.cv_folds;
  sindy.ensemble_models = options.ensemble;
  auto to_history = [&](const id::Dataset& d) {
    id::SindyHistory h;
    h.time = d.column(options.time);
    h.states = id::select_columns(d, options.states).values;
    h.inputs = options.inputs.empty() ? Eigen::MatrixXd(h.time.size(), 0)
                                      : id::select_columns(d, options.inputs).values;
    if (!options.derivative_columns.empty()) {
      h.state_derivatives = id::select_columns(d, options.derivative_columns).values;
    }
    return h;
  };
  std::vector<id::SindyHistory> train;
  for (const id::Dataset& d : histories.train) {
    train.push_back(to_history(d));
  }
  const auto start = std::chrono::steady_clock::now();
  const id::SindyModel model = id::fit_sindy(train, sindy);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  files.stage("sindy_model.txt", [&](std::ostream& out) {
    out << model.equations(6) << "\n# coefficients (rows: features, columns: states)\nfeature";
    for (const std::string& s : model.state_names) {
      out << "," << s;
    }
    out << "\n" << std::setprecision(17);
    for (Eigen::Index j = 0; j < model.coefficients.rows(); ++j) {
      out << model.feature_names[static_cast<std::size_t>(j)];
      for (Eigen::Index i = 0; i < model.coefficients.cols(); ++i) {
        out << "," << model.coefficients(j, i);
      }
      out << "\n";
    }
  });
  report << "## Model: SINDy" << (options.inputs.empty() ? "" : " with control") << "\n\n";
  report << "Threshold " << model.threshold << (options.cv_folds >= 2 ? " (cross-validated)" : "")
         << ", fit " << fixed(seconds, 3) << " s; derivatives "
         << (options.weak                          ? "none (weak form)"
             : !options.derivative_columns.empty() ? "given (--derivative-columns)"
             : options.derivative == "savitzky_golay"
                 ? "Savitzky-Golay, order " + std::to_string(options.sg_order) + " over " +
                       std::to_string(options.sg_window) + " samples"
                 : "second-order finite differences")
         << (options.no_constant ? "; no constant term" : "")
         << (options.ridge > 0.0 ? "; ridge " + fixed(options.ridge, 6) : "") << ".\n\n```\n"
         << model.equations() << "```\n\n";
  write_threshold_path(report, model);
  if (model.inclusion_probability.size() != 0) {
    report << "| term | ";
    for (const std::string& s : model.state_names) {
      report << s << "' inclusion | ";
    }
    report << "\n|---|";
    for (std::size_t i = 0; i < model.state_names.size(); ++i) {
      report << "---|";
    }
    report << "\n";
    for (Eigen::Index j = 0; j < model.inclusion_probability.rows(); ++j) {
      report << "| " << model.feature_names[static_cast<std::size_t>(j)] << " | ";
      for (Eigen::Index i = 0; i < model.inclusion_probability.cols(); ++i) {
        report << fixed(model.inclusion_probability(j, i), 3) << " | ";
      }
      report << "\n";
    }
    report << "\n";
  }
  double training_peak = 0.0;
  for (const id::SindyHistory& h : train) {
    training_peak = std::max(training_peak, h.inputs.size() ? h.inputs.cwiseAbs().maxCoeff()
                                                            : h.states.cwiseAbs().maxCoeff());
  }
  std::vector<std::string> failures;
  auto score_all = [&](const id::Dataset& d, const std::string& role) {
    const id::SindyHistory h = to_history(d);
    Eigen::MatrixXd simulated;
    try {
      simulated = model.simulate(h.states.row(0).transpose(), h.time, h.inputs);
    } catch (const std::runtime_error& e) {
      // A model that diverges is unusable for that history, but its coefficients are kept.
      report << "**Simulation failed** (" << role << " history `" << d.source << "`): " << e.what()
             << "; the model file keeps the fitted coefficients.\n\n";
      failures.push_back("the SINDy model's simulation of " + d.source + " failed: " + e.what());
      return;
    }
    for (std::size_t i = 0; i < options.states.size(); ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      Scored s = make_scored(d.source, role, options.states[i], d.unit(options.states[i]), h.time,
                             h.states.col(c), simulated.col(c), options.min_frequency);
      if (role == "held-out") {
        s.regime = regime(h.inputs.size() ? h.inputs.cwiseAbs().maxCoeff()
                                          : h.states.cwiseAbs().maxCoeff(),
                          training_peak);
      }
      scored.push_back(s);
    }
  };
  for (const id::Dataset& d : histories.train) {
    score_all(d, "fit");
  }
  for (const id::Dataset& d : histories.test) {
    score_all(d, "held-out");
  }
  report << "Every history is simulated (RK4) from its first state with its measured inputs.\n\n";
  return failures;
}

// Returns the fit's failure (dmd_failure), empty when the model file was staged.
std::vector<std::string> run_dmd(const IdentifyOptions& options, const Histories& histories,
                                 OutputFiles& files, std::ostream& report,
                                 std::vector<Scored>& scored) {
  const bool control = options.model == "dmdc";
  const std::vector<std::string>& columns = control ? options.states : options.channels;
  if (columns.empty()) {
    throw InputError(control ? "--model dmdc needs --states and --inputs"
                             : "--model dmd needs --channels (the columns to decompose)");
  }
  if (control && options.inputs.empty()) {
    throw InputError("--model dmdc needs --inputs");
  }
  if (histories.train.size() != 1) {
    throw InputError("--model " + options.model + " fits one training history; got " +
                     std::to_string(histories.train.size()) + " (pass the others as --test)");
  }
  const id::Dataset& training = histories.train.front();
  const Eigen::VectorXd time = training.column(options.time);
  const double dt = step_of(time);
  const Eigen::MatrixXd data = id::select_columns(training, columns).values;
  std::ostringstream model_text;
  Eigen::VectorXd frequencies;
  Eigen::VectorXd damping;
  Eigen::VectorXcd eigenvalues;
  Eigen::VectorXcd continuous;
  std::function<Eigen::MatrixXd(const id::Dataset&)> predict;
  std::string failure;
  const auto start = std::chrono::steady_clock::now();
  if (control) {
    const Eigen::MatrixXd u = id::select_columns(training, options.inputs).values;
    const id::DmdcModel model = id::fit_dmdc(data, u, dt, options.rank);
    failure = model.failure();
    frequencies = model.frequencies_hz();
    damping = model.damping_ratios();
    eigenvalues = model.eigenvalues;
    continuous = model.continuous_eigenvalues();
    model_text << std::setprecision(17) << "# DMDc, dt = " << dt << " s: x_k+1 = A x_k + B u_k\n"
               << "# A\n"
               << model.state_matrix << "\n# B\n"
               << model.input_matrix << "\n";
    predict = [model, &options, columns](const id::Dataset& d) {
      const Eigen::MatrixXd x = id::select_columns(d, columns).values;
      return model.simulate(x.row(0).transpose(), id::select_columns(d, options.inputs).values);
    };
  } else {
    id::DmdOptions dmd;
    dmd.delays = options.delays;
    dmd.rank = options.rank;
    dmd.variant = options.dmd_variant == "forward_backward" ? id::DmdVariant::forward_backward
                  : options.dmd_variant == "total_least_squares"
                      ? id::DmdVariant::total_least_squares
                      : id::DmdVariant::exact;
    const id::DmdModel model = id::fit_dmd(data, dt, dmd);
    failure = model.failure();
    frequencies = model.frequencies_hz();
    damping = model.damping_ratios();
    eigenvalues = model.eigenvalues;
    continuous = model.continuous_eigenvalues();
    model_text << std::setprecision(17) << "# DMD (" << options.dmd_variant << "), dt = " << dt
               << " s, rank " << model.rank << ", delays " << model.delays
               << ", reconstruction error " << model.reconstruction_error
               << "\n# discrete eigenvalue (re, im), amplitude |b|\n";
    for (Eigen::Index i = 0; i < model.eigenvalues.size(); ++i) {
      model_text << model.eigenvalues(i).real() << "," << model.eigenvalues(i).imag() << ","
                 << std::abs(model.amplitudes(i)) << "\n";
    }
    report << "DMD rank " << model.rank
           << (options.rank == 0 ? " (Gavish-Donoho optimal hard threshold)" : "")
           << ", reconstruction error " << fixed(model.reconstruction_error, 4) << ".\n\n";
    predict = [model, columns](const id::Dataset& d) {
      const Eigen::MatrixXd x = id::select_columns(d, columns).values;
      return model.predict(x.topRows(model.delays), x.rows());
    };
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failure.empty()) {
    files.stage("dmd_model.txt", [&](std::ostream& out) { out << model_text.str(); });
  }
  report << "## Model: " << (control ? "DMDc" : "DMD") << " (fit " << fixed(seconds, 3)
         << " s)\n\n";
  if (!failure.empty()) {
    report << "**Failed:** " << failure << "; no model file is written.\n\n";
  }
  // Continuous s = log(lambda) / dt beside the discrete lambda: what a physical mode is.
  report << "Continuous eigenvalue s = log(lambda) / dt, frequency = abs(Im s) / (2 pi), damping "
            "ratio = -Re s / abs(s).\n\n| discrete eigenvalue | continuous eigenvalue [1/s] | "
            "frequency [Hz] | damping ratio |\n|---|---|---|---|\n";
  const auto complex_text = [](std::complex<double> z) {
    return fixed(z.real(), 8) + (z.imag() < 0 ? " - " : " + ") + fixed(std::abs(z.imag()), 8) + "i";
  };
  for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
    report << "| " << complex_text(eigenvalues(i)) << " | " << complex_text(continuous(i)) << " | "
           << fixed(frequencies(i), 6) << " | " << fixed(damping(i), 5) << " |\n";
  }
  report << "\n";
  const double training_peak = data.cwiseAbs().maxCoeff();
  auto score_all = [&](const id::Dataset& d, const std::string& role) {
    const Eigen::MatrixXd measured = id::select_columns(d, columns).values;
    const Eigen::MatrixXd predicted = predict(d);
    const Eigen::VectorXd t = d.column(options.time);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const auto c = static_cast<Eigen::Index>(i);
      Scored s = make_scored(d.source, role, columns[i], d.unit(columns[i]), t, measured.col(c),
                             predicted.col(c), options.min_frequency);
      if (role == "held-out") {
        s.regime = regime(measured.cwiseAbs().maxCoeff(), training_peak);
      }
      scored.push_back(s);
    }
  };
  score_all(training, "fit");
  for (const id::Dataset& d : histories.test) {
    score_all(d, "held-out");
  }
  if (failure.empty()) {
    return {};
  }
  return {"the " + options.model + " fit failed: " + failure};
}

void run_identify(const IdentifyOptions& options) {
  if (options.output.empty()) {
    throw InputError("--output DIR is required");
  }
  const Histories histories = load_histories(options);
  OutputFiles files(options.output);
  std::ostringstream report;
  report << "# slosh identify report\n\nTraining histories:";
  for (const id::Dataset& d : histories.train) {
    report << " `" << d.source << "` (" << d.samples() << " samples)";
  }
  report << "\n\nTest histories:";
  for (const id::Dataset& d : histories.test) {
    report << " `" << d.source << "` (" << d.samples() << " samples)";
  }
  report << (histories.test.empty() ? " none" : "") << "\n\n";
  for (const std::string& note : histories.notes) {
    report << "Note: " << note << ".\n\n";
  }
  std::vector<Scored> scored;
  std::vector<std::string> failures;
  if (options.model == "four_coefficient" || options.model == "spring_mass") {
    failures = run_emm(options, histories, files, report, scored);
  } else if (options.model == "sindy") {
    failures = run_sindy(options, histories, files, report, scored);
  } else {
    failures = run_dmd(options, histories, files, report, scored);
  }
  report << "## Scores\n\nNRMSE = RMS(model - measured) / RMS(measured); peak error = (max|model| "
            "- max|measured|) / max|measured|; frequency = dominant periodogram peak.\n\n";
  write_score_table(report, scored);
  files.stage("report.md", [&](std::ostream& out) { out << report.str(); });
  files.stage("plot.svg",
              [&](std::ostream& out) { out << report::svg_stacked_plots(plot_panels(scored)); });
  files.commit();
  std::cout << report.str();
  for (const auto& path : files.paths()) {
    std::cout << "wrote " << path.string() << "\n";
  }
  // A solver failure (exit status 3) once the report that shows it is written.
  if (!failures.empty()) {
    std::string message;
    for (const std::string& failure : failures) {
      message += (message.empty() ? "" : "; ") + failure;
    }
    // SINDy writes its model file whatever its simulations did; the others only a usable fit.
    throw std::runtime_error(
        message +
        (options.model == "sindy" ? "; the model file is written" : "; no model file written") +
        " (see " + (fs::path(options.output) / "report.md").string() + ")");
  }
}

} // namespace

void add_identify_command(CLI::App& app) {
  auto options = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "identify", "Fit an EMM (Ipopt), SINDy or DMD model to history CSVs and score it on "
                  "held-out histories");
  cmd->add_option("--model", options->model, "Model kind")
      ->check(CLI::IsMember({"four_coefficient", "spring_mass", "sindy", "dmd", "dmdc"}))
      ->capture_default_str();
  cmd->add_option("--train", options->train, "Training history CSVs")->required()->expected(1, -1);
  cmd->add_option("--test", options->test, "Held-out history CSVs")->expected(0, -1);
  CLI::Option* split_time =
      cmd->add_option("--split-time", options->split_time,
                      "Also split every training history: fit t < T, test t >= T [s]");
  cmd->add_option("--output,-o", options->output, "Output directory")->required();
  cmd->add_option("--time", options->time, "Time column name")->capture_default_str();
  cmd->add_option("--dt", options->dt, "Resample every history uniformly at this step [s]")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-frequency", options->min_frequency,
                  "Scores: lowest frequency searched for the dominant one [Hz] (default 10 / "
                  "record length)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--rate", options->rate,
                  "EMM: body rate column Omega [rad/s] (default omega_<axis>)");
  cmd->add_option(
      "--rate-derivative", options->rate_derivative,
      "EMM: Omega' column (default omega_dot_<axis> if present, else the Savitzky-Golay "
      "derivative of --rate)");
  cmd->add_option("--torque", options->torque,
                  "EMM: slosh torque column Gamma_s [N m] (default gamma_s_<axis>)");
  cmd->add_option("--axis", options->axes,
                  "EMM: axes to fit (x, y, z; comma-separated), one table each in the model file")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--lever-arm", options->lever_arm,
                  "spring_mass: attachment point distance from the axis [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-iterations", options->max_iterations,
                  "EMM: Ipopt iteration limit; a fit that does not converge within it is a "
                  "solver failure (exit status 3, report written, no model file)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--emm-start", options->emm_start,
                  "EMM: Ipopt's starting coefficients, comma-separated in the model's order "
                  "(four_coefficient: A_s,B_s,C_s,K_s; spring_mass: K,C,M); default: the "
                  "equation-error estimate")
      ->delimiter(',');
  cmd->add_option("--initial-state", options->initial_state,
                  "EMM: the slosh state at each training history's first sample: free (fitted) or "
                  "rest (held at zero)")
      ->check(CLI::IsMember({"free", "rest"}))
      ->capture_default_str();
  cmd->add_option("--states", options->states, "SINDy/DMDc: state columns")->delimiter(',');
  cmd->add_option("--inputs", options->inputs, "SINDy/DMDc: input columns")->delimiter(',');
  cmd->add_option("--channels", options->channels, "DMD: columns to decompose")->delimiter(',');
  cmd->add_option("--degree", options->degree, "SINDy: polynomial degree")
      ->check(CLI::Range(0, 6))
      ->capture_default_str();
  cmd->add_option("--fourier", options->fourier, "SINDy: Fourier harmonics")
      ->check(CLI::Range(0, 10));
  cmd->add_option("--terms", options->terms,
                  "SINDy: extra library terms, e.g. \"abs(v)*v,sin(x)\" (factors v, v^n, sin, cos, "
                  "abs, sign joined by *)")
      ->delimiter(',');
  cmd->add_option("--threshold", options->threshold, "SINDy: threshold (normalised)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--optimizer", options->optimizer, "SINDy: stlsq or sr3")
      ->check(CLI::IsMember({"stlsq", "sr3"}));
  cmd->add_option("--derivative", options->derivative,
                  "SINDy: derivative method, finite_difference or savitzky_golay")
      ->check(CLI::Validator(
          [](const std::string& value) -> std::string {
            if (value == "total_variation") {
              return "total_variation is not offered: its regulariser assumes a piecewise-"
                     "constant derivative and its weight has no data-independent default; for "
                     "noisy data use savitzky_golay (--sg-window, --sg-order) or --weak";
            }
            return value == "finite_difference" || value == "savitzky_golay"
                       ? std::string()
                       : value + " is not a derivative method; allowed: finite_difference, "
                                 "savitzky_golay";
          },
          "finite_difference|savitzky_golay"))
      ->capture_default_str();
  cmd->add_option("--derivative-columns", options->derivative_columns,
                  "SINDy: columns holding the states' known derivatives, one per --states entry")
      ->delimiter(',');
  CLI::Option* sg_window = cmd->add_option("--sg-window", options->sg_window,
                                           "SINDy savitzky_golay: window, an odd number of samples")
                               ->capture_default_str();
  CLI::Option* sg_order = cmd->add_option("--sg-order", options->sg_order,
                                          "SINDy savitzky_golay: polynomial order (< window)")
                              ->capture_default_str();
  cmd->add_option("--ridge", options->ridge,
                  "SINDy stlsq: ridge weight on the normalised coefficients (0: plain least "
                  "squares)")
      ->capture_default_str();
  cmd->add_flag("--no-constant", options->no_constant, "SINDy: leave the constant term out");
  CLI::Option* from = cmd->add_option(
      "--from", options->from, "Keep only the samples at t >= this time of every history [s]");
  CLI::Option* to = cmd->add_option("--to", options->to,
                                    "Keep only the samples at t <= this time of every history [s]");
  cmd->add_flag("--weak", options->weak, "SINDy: weak (integral) form");
  cmd->add_option("--weak-window", options->weak_window, "SINDy: samples per weak-form window");
  cmd->add_option("--cv-folds", options->cv_folds, "SINDy: choose the threshold by K-fold CV")
      ->check(CLI::Range(0, 20));
  cmd->add_option("--ensemble", options->ensemble, "SINDy: bagging ensemble size")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--delays", options->delays, "DMD: Hankel embedding depth")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--rank", options->rank, "DMD: rank (0: Gavish-Donoho)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--dmd-variant", options->dmd_variant,
                  "DMD: exact, forward_backward, "
                  "total_least_squares")
      ->check(CLI::IsMember({"exact", "forward_backward", "total_least_squares"}));
  cmd->callback([options, split_time, sg_window, sg_order, from, to] {
    options->split_time_given = split_time->count() > 0;
    options->sg_given = sg_window->count() + sg_order->count() > 0;
    options->window_given = from->count() + to->count() > 0;
    for (const auto& [option, value] : {std::pair{from, options->from}, {to, options->to}}) {
      if (option->count() > 0 && !std::isfinite(value)) {
        throw InputError(option->get_name() + " " + fixed(value, 6) +
                         ": the time window's ends must be finite numbers of seconds");
      }
    }
    run_identify(*options);
  });
}

} // namespace sloshkit::cli
