// `slosh spectrum HISTORY.csv [--cutoff HZ] [--columns ...] [--from T] [--to T] [-o SVG] [--json]`:
// the load quality of a history. Per load column (default: the slosh force and torque columns
// force_s_* and gamma_s_*) the RMS below and above the cut-off frequency, their ratio, and the
// dominant frequencies, from the Hann-windowed amplitude spectrum (identify/spectrum.hpp); the
// amplitude spectra are plotted on a logarithmic axis in an SVG (default HISTORY.spectrum.svg
// beside the history). --json prints the numbers as JSON instead of the table.
#include "commands.hpp"
#include "report/svg_plot.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/spectrum.hpp"
#include "sloshkit/table/units.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sloshkit::cli {
namespace {

namespace id = sloshkit::identify;
namespace fs = std::filesystem;

struct SpectrumArguments {
  std::string history;
  id::SpectrumOptions spectrum;
  std::vector<std::string> columns;
  double from = -std::numeric_limits<double>::infinity();
  double to = std::numeric_limits<double>::infinity();
  std::string output;
  bool json = false;
};

struct ColumnSpectrum {
  std::string name;
  std::string unit;
  id::AmplitudeSpectrum spectrum;
  bool round_off = false; // see mark_round_off
};

double total_rms(const id::AmplitudeSpectrum& s) {
  return std::hypot(s.rms_below, s.rms_above);
}

// A column whose RMS is below 1e-9 of the largest RMS among the columns of its unit holds only
// round-off (e.g. F_s,x of a slew about x, ~1e-16 N beside ~1e-4 N): its ratio says nothing.
void mark_round_off(std::vector<ColumnSpectrum>& spectra) {
  for (ColumnSpectrum& c : spectra) {
    double largest = 0.0;
    for (const ColumnSpectrum& other : spectra) {
      largest = other.unit == c.unit ? std::max(largest, total_rms(other.spectrum)) : largest;
    }
    const double total = total_rms(c.spectrum);
    c.round_off = total > 0.0 && total < 1e-9 * largest;
  }
}

std::string number(double value, int digits = 4) {
  if (std::isnan(value)) {
    return "-";
  }
  std::ostringstream s;
  s << std::setprecision(digits) << value;
  return s.str();
}

std::string peak_text(const id::SpectralPeak& peak) {
  return number(peak.frequency) + " Hz (" + number(peak.amplitude, 3) + ")";
}

nlohmann::json peak_json(const id::SpectralPeak& peak) {
  return {{"frequency_hz", peak.frequency}, {"amplitude", peak.amplitude}};
}

// JSON has no infinity or NaN: a ratio without a part below the cut-off is null.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// One panel per unit (forces together, torques together), amplitudes on a logarithmic axis with a
// display floor 1e-9 below each column's largest amplitude (a zero bin has no logarithm); the DC
// bin (zero after the mean removal) is left out. Columns without fluctuation or with only round-off
// are not drawn.
std::vector<report::LinePlot> spectrum_panels(const std::vector<ColumnSpectrum>& spectra,
                                              double cutoff_frequency) {
  static const char* const colours[] = {"#1f77b4", "#d62728", "#2ca02c",
                                        "#9467bd", "#ff7f0e", "#8c564b"};
  std::vector<report::LinePlot> panels;
  std::vector<std::string> panel_units;
  for (const ColumnSpectrum& c : spectra) {
    const double largest = c.spectrum.amplitude.maxCoeff();
    if (!(largest > 0.0) || c.round_off) {
      continue;
    }
    std::size_t p = 0;
    while (p < panel_units.size() && panel_units[p] != c.unit) {
      ++p;
    }
    if (p == panel_units.size()) {
      panel_units.push_back(c.unit);
      report::LinePlot panel;
      panel.options.title = "amplitude spectrum [" + c.unit + "], Hann window";
      panel.options.x_label = "frequency [Hz]";
      panel.options.y_label = "amplitude [" + c.unit + "]";
      panel.options.log_y = true;
      panels.push_back(panel);
    }
    const Eigen::Index bins = c.spectrum.frequency.size() - 1;
    panels[p].series.push_back(
        report::series_of(c.name, c.spectrum.frequency.tail(bins),
                          c.spectrum.amplitude.tail(bins).cwiseMax(1e-9 * largest),
                          colours[panels[p].series.size() % 6]));
  }
  for (report::LinePlot& panel : panels) {
    double low = std::numeric_limits<double>::infinity();
    double high = 0.0;
    for (const report::Series& s : panel.series) {
      low = std::min(low, *std::min_element(s.y.begin(), s.y.end()));
      high = std::max(high, *std::max_element(s.y.begin(), s.y.end()));
    }
    panel.series.push_back({"cut-off " + number(cutoff_frequency) + " Hz",
                            {cutoff_frequency, cutoff_frequency},
                            {low, high},
                            "#555555",
                            true});
  }
  return panels;
}

void run_spectrum(const SpectrumArguments& arguments) {
  std::ifstream in(arguments.history);
  if (!in) {
    throw InputError("cannot open history file '" + arguments.history + "'");
  }
  // The frequencies need time in s: its unit is checked and converted (time [ms] -> s).
  table::NumericTable rows = table::read_numeric_csv(in, arguments.history);
  const table::ColumnReading time_reading =
      table::convert_column(rows, "time", table::Quantity::time);
  const id::Dataset history = id::dataset_of(rows);
  if (!(arguments.from < arguments.to)) {
    throw InputError("--from " + number(arguments.from) + " s must be before --to " +
                     number(arguments.to) + " s");
  }
  const id::Dataset window = id::time_window(history, "time", arguments.from, arguments.to);
  const Eigen::VectorXd time = window.column("time");
  const double time_step = id::uniform_time_step(time, arguments.history);
  std::vector<std::string> columns =
      arguments.columns.empty() ? id::slosh_load_columns(history) : arguments.columns;
  if (columns.empty()) {
    std::string available;
    for (const std::string& name : history.names) {
      available += (available.empty() ? "" : ", ") + name;
    }
    throw InputError(arguments.history +
                     ": no slosh load columns (force_s_*, gamma_s_*); choose columns with "
                     "--columns from: " +
                     available);
  }
  std::vector<ColumnSpectrum> spectra;
  for (const std::string& name : columns) {
    spectra.push_back({name, window.unit(name),
                       id::amplitude_spectrum(window.column(name), time_step, arguments.spectrum),
                       false});
  }

  mark_round_off(spectra);

  const fs::path svg = arguments.output.empty()
                           ? fs::path(arguments.history).replace_extension(".spectrum.svg")
                           : fs::path(arguments.output);
  write_file_atomically(svg, [&](std::ostream& out) {
    out << report::svg_stacked_plots(spectrum_panels(spectra, arguments.spectrum.cutoff_frequency));
  });

  const double resolution = spectra.front().spectrum.resolution;
  if (arguments.json) {
    nlohmann::json report = {{"history", arguments.history},
                             {"samples", time.size()},
                             {"start_time_s", time(0)},
                             {"end_time_s", time(time.size() - 1)},
                             {"time_step_s", time_step},
                             {"resolution_hz", resolution},
                             {"cutoff_hz", arguments.spectrum.cutoff_frequency},
                             {"svg", svg.string()},
                             {"columns", nlohmann::json::array()}};
    for (const ColumnSpectrum& c : spectra) {
      nlohmann::json peaks = nlohmann::json::array();
      for (const id::SpectralPeak& peak : c.spectrum.peaks) {
        peaks.push_back(peak_json(peak));
      }
      report["columns"].push_back(
          {{"name", c.name},
           {"unit", c.unit},
           {"rms_below", c.spectrum.rms_below},
           {"rms_above", c.spectrum.rms_above},
           {"ratio_above_below", finite_or_null(c.spectrum.noise_ratio())},
           {"round_off", c.round_off},
           {"peaks", peaks},
           {"peak_above_cutoff", c.spectrum.peak_above_cutoff.amplitude > 0.0
                                     ? peak_json(c.spectrum.peak_above_cutoff)
                                     : nlohmann::json(nullptr)}});
    }
    std::cout << report.dump(2) << "\n";
    return;
  }
  std::cout << "history   " << arguments.history << ": " << time.size()
            << " samples, t = " << number(time(0), 6) << " .. " << number(time(time.size() - 1), 6)
            << " s, dt = " << number(time_step, 6) << " s\n"
            << (time_reading.unit == time_reading.si_unit
                    ? std::string()
                    : "converted " + table::describe(time_reading) + "\n")
            << "spectrum  Hann window, mean removed, resolution " << number(resolution)
            << " Hz, cut-off " << number(arguments.spectrum.cutoff_frequency) << " Hz\n";
  std::cout << std::left << std::setw(14) << "column" << std::setw(6) << "unit" << std::setw(12)
            << "RMS below" << std::setw(12) << "RMS above" << std::setw(13) << "above/below"
            << "dominant frequencies (amplitude); strongest above the cut-off\n";
  for (const ColumnSpectrum& c : spectra) {
    std::string peaks;
    for (const id::SpectralPeak& peak : c.spectrum.peaks) {
      peaks += (peaks.empty() ? "" : ", ") + peak_text(peak);
    }
    std::cout << std::setw(14) << c.name << std::setw(6) << c.unit << std::setw(12)
              << number(c.spectrum.rms_below) << std::setw(12) << number(c.spectrum.rms_above)
              << std::setw(13) << (c.round_off ? "round-off" : number(c.spectrum.noise_ratio(), 3))
              << (peaks.empty() ? "-" : peaks) << "; "
              << (c.spectrum.peak_above_cutoff.amplitude > 0.0
                      ? peak_text(c.spectrum.peak_above_cutoff)
                      : "-")
              << "\n";
  }
  std::cout << std::right << "wrote     " << svg.string() << "\n";
}

} // namespace

void add_spectrum_command(CLI::App& app) {
  auto arguments = std::make_shared<SpectrumArguments>();
  CLI::App* command = app.add_subcommand(
      "spectrum", "Load quality of a history: RMS below and above a cut-off frequency, dominant "
                  "frequencies, amplitude spectrum SVG (Hann-windowed FFT)");
  command->add_option("history", arguments->history, "history CSV (e.g. CASE/out/history.csv)")
      ->required();
  command
      ->add_option("--cutoff", arguments->spectrum.cutoff_frequency,
                   "cut-off frequency [Hz] between the 'below' and 'above' parts")
      ->capture_default_str();
  command->add_option("--columns", arguments->columns,
                      "columns to analyse (default: force_s_*, gamma_s_*)");
  command->add_option("--from", arguments->from, "first time analysed [s] (default: the start)");
  command->add_option("--to", arguments->to, "last time analysed [s] (default: the end)");
  command
      ->add_option("--peaks", arguments->spectrum.peak_count,
                   "how many dominant frequencies to list per column")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", arguments->output,
                      "amplitude spectrum SVG (default: HISTORY.spectrum.svg beside the history)");
  command->add_flag("--json", arguments->json, "print the numbers as JSON instead of a table");
  command->callback([arguments] { run_spectrum(*arguments); });
}

} // namespace sloshkit::cli
