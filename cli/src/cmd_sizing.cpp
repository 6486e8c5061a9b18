// `slosh sizing CASE [--sensors sensors.toml]`: the sensor sizing table of a case from its
// histories (out/history.csv; out/pads.csv when the case has pads) and the campaign data budget.
// Prints the Markdown and writes out/sizing.md and out/sizing.csv atomically.
#include "commands.hpp"

#include "batch/case_inputs.hpp"
#include "batch/file_text.hpp"
#include "report/case_spacecraft.hpp"
#include "report/case_summary.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/sizing/data_budget.hpp"
#include "sloshkit/sizing/sizing_checks.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace sloshkit::cli {
namespace fs = std::filesystem;

namespace {

struct SizingArguments {
  std::string case_dir;
  std::string sensors;
  std::string history;
  double link_rate = sizing::DataBudgetSpec{}.link_rate;
  bool print_sensors = false;
};

table::NumericTable read_history_file(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw CLI::RuntimeError(
        "slosh sizing: cannot read " + path.string() + " (run the case first: slosh run CASE)", 2);
  }
  try {
    return table::read_numeric_csv(in, path.string());
  } catch (const std::invalid_argument& error) {
    throw CLI::RuntimeError(std::string("slosh sizing: ") + error.what(), 2);
  }
}

/// Peak pad pressure (Pa): from out/pads.csv, else a pad peak in out/summary.json (a key with
/// "pad" ending in _pa, or with "pad" and "psi").
std::optional<double> peak_pad_pressure(const fs::path& case_dir) {
  const fs::path pads = case_dir / "out" / "pads.csv";
  if (fs::is_regular_file(pads)) {
    return sizing::peak_pad_pressure(read_history_file(pads));
  }
  return report::summary_pad_peak(case_dir);
}

void run_sizing(const SizingArguments& arguments) {
  sizing::SensorSuite suite = report::sensor_suite_of_option(arguments.sensors, "sizing");
  if (arguments.print_sensors) {
    std::cout << sizing::sensor_suite_toml(suite);
    return;
  }
  if (arguments.case_dir.empty()) {
    throw CLI::RuntimeError("slosh sizing: give a case directory (or --print-sensors)", 2);
  }
  const fs::path case_dir = batch::directory_path(arguments.case_dir);
  const std::string inertia_note = report::apply_case_spacecraft(case_dir, suite);
  const fs::path history_path =
      arguments.history.empty() ? case_dir / "out" / "history.csv" : fs::path(arguments.history);
  const table::NumericTable history = read_history_file(history_path);
  sizing::SloshSignals signals;
  try {
    signals = sizing::slosh_signals(history, suite);
  } catch (const std::invalid_argument& error) {
    throw CLI::RuntimeError(std::string("slosh sizing: ") + error.what(), 2);
  }
  const sizing::SizingReport report = sizing::size_sensors(case_dir.filename().string(), signals,
                                                           suite, peak_pad_pressure(case_dir));

  sizing::DataBudgetSpec budget;
  budget.link_rate = arguments.link_rate;
  std::ostringstream markdown;
  markdown << "# Sensor sizing: " << report.case_name << "\n\nHistory: " << history_path.string()
           << " (" << history.row_count() << " samples; columns " << signals.columns << ")"
           << (inertia_note.empty() ? std::string() : "; " + inertia_note) << "\n\n";
  sizing::write_sizing_markdown(markdown, report);
  markdown << "\n## Data budget (per experiment and per campaign)\n\n";
  sizing::write_data_budget_markdown(markdown, budget, sizing::PaperDataBudget{});
  std::ostringstream csv;
  sizing::write_sizing_csv(csv, {report});
  OutputFiles files(case_dir / "out"); // both files or neither
  files.stage("sizing.md", [&markdown](std::ostream& out) { out << markdown.str(); });
  files.stage("sizing.csv", [&csv](std::ostream& out) { out << csv.str(); });
  files.commit();
  std::cout << markdown.str();
}

} // namespace

void add_sizing_command(CLI::App& app) {
  auto arguments = std::make_shared<SizingArguments>();
  CLI::App* command = app.add_subcommand(
      "sizing", "Sensor sizing checks (gyro, accelerometer, pads) and the data budget of a case");
  command->add_option("case", arguments->case_dir, "case directory (reads out/history.csv)");
  command->add_option("--sensors", arguments->sensors,
                      "sensors.toml (default: the SPICEsat parts; see --print-sensors)");
  command->add_option("--history", arguments->history, "history CSV instead of out/history.csv");
  command->add_option("--link-rate", arguments->link_rate, "downlink rate for the budget, bit/s")
      ->check(CLI::PositiveNumber);
  command->add_flag("--print-sensors", arguments->print_sensors,
                    "print the sensors.toml in use (defaults if none) and stop");
  command->callback([arguments] { run_sizing(*arguments); });
}

} // namespace sloshkit::cli
