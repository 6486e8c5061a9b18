#pragma once
// The `slosh` subcommands. Each lives in its own cmd_<name>.cpp, exposes add_<name>_command, and
// is registered with one line in main.cpp. A subcommand's callback reads its case with load_case,
// does its work, and writes its outputs through OutputFiles (all or nothing). Errors propagate as
// exceptions; main turns them into the exit status:
//   0    success
//   2    bad input: sloshkit::cli::InputError; std::invalid_argument (a module rejecting the input
//        it was handed while a command reads and sets up its inputs); a path that is a loop of
//        symbolic links; a command-line error
//   3    failure of the computation or of writing the outputs: any other exception. The modules
//        throw their computation failures as std::runtime_error types (vof::SolverError, which
//        wraps a rejected VOF sweep such as an advective Courant number above 0.5 and a
//        vof::PoissonSolverError; the coupled loop's std::runtime_error on a non-finite state or
//        load); `run` also rethrows a std::invalid_argument thrown while it steps as
//        std::runtime_error
//   130  stopped by SIGINT or SIGTERM (`run` writes a checkpoint first; `batch`)

#include <CLI/CLI.hpp>

namespace sloshkit::cli {

void add_schema_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_mesh_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_identify_command(CLI::App& app);
void add_spectrum_command(CLI::App& app);
// Operations (cmd_batch.cpp, cmd_sizing.cpp, cmd_report.cpp). A command that must end with its own
// status throws CLI::RuntimeError(message, status): batch 3 when a case failed, 130 interrupted.
void add_batch_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_sizing_command(CLI::App& app);
void add_report_command(CLI::App& app);
// The identification campaign (cmd_campaign.cpp).
void add_campaign_command(CLI::App& app);

} // namespace sloshkit::cli
