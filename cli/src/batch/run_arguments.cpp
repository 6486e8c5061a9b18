// The shared batch-run options (run_arguments.hpp).
#include "batch/run_arguments.hpp"

#include "sloshkit/version.hpp"

#include <algorithm>
#include <iostream>
#include <thread>
#include <unistd.h>

namespace sloshkit::cli::batch {

void add_run_options(CLI::App& command, RunArguments& arguments) {
  command.add_option("-j,--jobs", arguments.jobs, "cases run at the same time")
      ->check(CLI::Range(1, 1024));
  command
      .add_option("--threads", arguments.threads,
                  "OpenMP threads per case (OMP_NUM_THREADS); default cores / jobs")
      ->check(CLI::Range(1, 1024));
  command.add_option("--case-command", arguments.case_command,
                     "per-case shell command instead of `slosh run {case}` ({case} = directory)");
  command.add_flag("--force", arguments.force, "run complete cases again");
}

BatchOptions batch_options(const RunArguments& arguments) {
  const int hardware = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  BatchOptions options;
  options.jobs = std::max(1, arguments.jobs);
  options.threads_per_case =
      arguments.threads > 0 ? arguments.threads : std::max(1, hardware / options.jobs);
  options.command_template = arguments.case_command;
  options.program_version = std::string(kVersion) + " " + kGitVersion;
  options.force = arguments.force;
  options.progress = &std::cerr;
  options.progress_redraw = ::isatty(STDERR_FILENO) != 0;
  return options;
}

} // namespace sloshkit::cli::batch
