#pragma once
// The command-line options of a batch run that `slosh batch` and `slosh campaign` share: cases at a
// time, OpenMP threads per case, the per-case command and --force.

#include "batch/runner.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace sloshkit::cli::batch {

struct RunArguments {
  int jobs = 1;
  int threads = 0; ///< 0: cores / jobs
  std::string case_command;
  bool force = false;
};

/// Adds -j/--jobs, --threads, --case-command and --force to `command`.
void add_run_options(CLI::App& command, RunArguments& arguments);

/// The batch options for these arguments on this machine and this program's version, with
/// progress on stderr (redrawn in place on a terminal).
BatchOptions batch_options(const RunArguments& arguments);

} // namespace sloshkit::cli::batch
