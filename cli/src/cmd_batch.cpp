// `slosh batch <dir or cases...>` and `slosh sweep sweep.toml`: wiring of batch/ to the command
// line.
//   slosh batch cases/ -j 2 --threads 1          run, skipping complete cases, then the summary
//   slosh batch cases/ --emit-slurm run.slurm    write a Slurm job-array script instead of running
//   slosh batch --summary-only cases/            only the summary of what has finished
//   slosh sweep plan.toml                        generate case directories from a sweep file
#include "commands.hpp"

#include "batch/case_inputs.hpp"
#include "batch/file_text.hpp"
#include "batch/run_arguments.hpp"
#include "batch/runner.hpp"
#include "batch/slurm.hpp"
#include "batch/summary.hpp"
#include "batch/sweep.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace sloshkit::cli {
namespace fs = std::filesystem;

namespace {

struct BatchArguments {
  std::vector<std::string> cases;
  batch::RunArguments run;
  std::string out;
  bool no_summary = false;
  bool summary_only = false;
  std::string emit_slurm;
  std::string slurm_time;
  std::string slurm_partition;
  int slurm_max_parallel = 0;
};

fs::path summary_directory(const BatchArguments& arguments) {
  if (!arguments.out.empty()) {
    return fs::absolute(arguments.out);
  }
  if (arguments.cases.size() == 1 &&
      !fs::is_regular_file(fs::path(arguments.cases[0]) / "case.toml")) {
    return fs::absolute(arguments.cases[0]);
  }
  return fs::current_path();
}

void run_batch_command(const BatchArguments& arguments) {
  std::vector<fs::path> cases;
  try {
    cases = batch::discover_cases(arguments.cases);
  } catch (const std::invalid_argument& error) {
    throw CLI::RuntimeError(std::string("slosh batch: ") + error.what(), 2);
  }
  const fs::path summary_dir = summary_directory(arguments);
  const batch::BatchOptions options = batch::batch_options(arguments.run);

  if (!arguments.emit_slurm.empty()) {
    batch::SlurmOptions slurm;
    slurm.slosh_executable = fs::read_symlink("/proc/self/exe");
    slurm.summary_directory = summary_dir;
    slurm.cpus_per_task = options.threads_per_case;
    slurm.max_concurrent_tasks = arguments.slurm_max_parallel;
    slurm.time_limit = arguments.slurm_time;
    slurm.partition = arguments.slurm_partition;
    slurm.command_template = options.command_template;
    const fs::path script = fs::absolute(arguments.emit_slurm);
    batch::write_text_atomically(script, batch::slurm_script(cases, slurm));
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    std::cout << "wrote " << script.string() << " (" << cases.size()
              << " array tasks); submit with: bash " << script.string() << " submit\n";
    return;
  }

  int failed = 0;
  if (!arguments.summary_only) {
    std::cerr << "slosh batch: " << cases.size() << " cases, " << options.jobs << " at a time, "
              << options.threads_per_case << " OpenMP thread(s) each\n";
    const batch::BatchResult result = batch::run_batch(cases, options);
    if (result.interrupted) {
      throw CLI::RuntimeError("slosh batch: interrupted; run the same command again to resume",
                              130);
    }
    failed = result.failed();
  }
  if (!arguments.no_summary) {
    const auto rows = batch::collect_summary(cases);
    batch::write_summary_files(summary_dir, rows);
    std::cout << "summary: " << (summary_dir / "batch-summary.md").string() << " and "
              << (summary_dir / "batch-summary.csv").string() << "\n";
    if (arguments.summary_only) {
      failed = static_cast<int>(std::count_if(rows.begin(), rows.end(),
                                              [](const auto& row) { return row.state != "ok"; }));
    }
  }
  if (failed > 0) {
    throw CLI::RuntimeError("slosh batch: " + std::to_string(failed) + " of " +
                                std::to_string(cases.size()) +
                                " cases failed or did not run (see batch-summary.md)",
                            3);
  }
}

} // namespace

void add_batch_command(CLI::App& app) {
  auto arguments = std::make_shared<BatchArguments>();
  CLI::App* command = app.add_subcommand(
      "batch", "Run many cases, N at a time, resumable; summary as CSV and Markdown");
  command
      ->add_option("cases", arguments->cases,
                   "case directories, or directories holding case directories")
      ->required();
  batch::add_run_options(*command, arguments->run);
  command->add_option("--out", arguments->out,
                      "directory for batch-summary.{csv,md} (default: the batch directory)");
  command->add_flag("--no-summary", arguments->no_summary, "do not write the summary");
  command->add_flag("--summary-only", arguments->summary_only,
                    "run nothing, only summarise the recorded results");
  command->add_option("--emit-slurm", arguments->emit_slurm,
                      "write a Slurm job-array script to this file instead of running");
  command->add_option("--slurm-time", arguments->slurm_time, "Slurm --time of each array task");
  command->add_option("--slurm-partition", arguments->slurm_partition, "Slurm --partition");
  command->add_option("--slurm-max-parallel", arguments->slurm_max_parallel,
                      "at most this many array tasks at once (the %N of --array)");
  command->callback([arguments] { run_batch_command(*arguments); });
}

void add_sweep_command(CLI::App& app) {
  auto sweep_file = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "sweep", "Generate case directories from a base case and lists or ranges of parameters");
  command->add_option("sweep_file", *sweep_file, "the sweep TOML file")->required();
  command->callback([sweep_file] {
    std::vector<batch::GeneratedCase> cases;
    try {
      cases = batch::generate_sweep(fs::absolute(*sweep_file));
    } catch (const std::invalid_argument& error) {
      throw CLI::RuntimeError(std::string("slosh sweep: ") + error.what(), 2);
    }
    const auto written = std::count_if(cases.begin(), cases.end(),
                                       [](const batch::GeneratedCase& c) { return c.written; });
    std::cout << cases.size() << " cases (" << written << " new or changed, "
              << cases.size() - static_cast<std::size_t>(written) << " unchanged) in "
              << (cases.empty() ? std::string("-") : cases.front().directory.parent_path().string())
              << "\n";
  });
}

} // namespace sloshkit::cli
