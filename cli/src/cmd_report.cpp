// `slosh report CASE|BATCH [--sensors sensors.toml]`: a self-contained HTML page per case
// (CASE/out/report.html) and, for a directory of cases, BATCH/batch-report.html linking them.
#include "commands.hpp"

#include "batch/case_inputs.hpp"
#include "batch/file_text.hpp"
#include "report/case_spacecraft.hpp"
#include "report/case_summary.hpp"
#include "report/html_report.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace sloshkit::cli {
namespace fs = std::filesystem;

namespace {

struct ReportArguments {
  std::string target;
  std::string sensors;
  std::string out;
};

void run_report(const ReportArguments& arguments) {
  sizing::SensorSuite suite = report::sensor_suite_of_option(arguments.sensors, "report");
  std::vector<fs::path> cases;
  try {
    cases = batch::discover_cases({arguments.target});
  } catch (const std::invalid_argument& error) {
    throw CLI::RuntimeError(std::string("slosh report: ") + error.what(), 2);
  }
  const fs::path target = batch::directory_path(arguments.target);
  const bool single_case = fs::is_regular_file(target / "case.toml");
  std::vector<report::CaseData> data;
  std::vector<std::string> links;
  const fs::path batch_dir = arguments.out.empty() ? target : fs::absolute(arguments.out);
  for (const fs::path& case_dir : cases) {
    sizing::SensorSuite case_suite = suite;
    const std::string inertia_note = report::apply_case_spacecraft(case_dir, case_suite);
    data.push_back(
        report::load_case_data(case_dir, case_suite, report::summary_pad_peak(case_dir)));
    if (!inertia_note.empty()) {
      data.back().notes.push_back(inertia_note);
    }
    fs::create_directories(case_dir / "out");
    const fs::path page = case_dir / "out" / "report.html";
    batch::write_text_atomically(page, report::case_report_html(data.back()));
    links.push_back(page.lexically_relative(batch_dir).generic_string());
    std::cout << "wrote " << page.string() << "\n";
  }
  if (!single_case) {
    fs::create_directories(batch_dir);
    const fs::path page = batch_dir / "batch-report.html";
    batch::write_text_atomically(
        page,
        report::batch_report_html("sloshkit batch " + target.filename().string(), data, links));
    std::cout << "wrote " << page.string() << "\n";
  }
}

} // namespace

void add_report_command(CLI::App& app) {
  auto arguments = std::make_shared<ReportArguments>();
  CLI::App* command = app.add_subcommand(
      "report", "HTML report (inline SVG) of a case, or of every case in a batch directory");
  command->add_option("target", arguments->target, "case directory or batch directory")->required();
  command->add_option("--sensors", arguments->sensors, "sensors.toml for the sizing table");
  command->add_option("--out", arguments->out, "directory for batch-report.html (default: BATCH)");
  command->callback([arguments] { run_report(*arguments); });
}

} // namespace sloshkit::cli
