// `slosh campaign plan.toml`: the identification campaign of a plan (campaign/plan.hpp) end to end:
// cases generated from the base case, run as a resumable batch, models fitted on the training
// manoeuvres and scored on the held-out ones, one report.
//   slosh campaign plan.toml -j 2                 run (complete cases skipped), fit, report
//   slosh campaign plan.toml --dry-run            list the cases, write nothing
//   slosh campaign plan.toml --emit-slurm r.slurm generate the cases, write a job-array script
#include "commands.hpp"

#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"
#include "sloshkit/version.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

namespace sloshkit::cli {
namespace fs = std::filesystem;

namespace {

struct CampaignArguments {
  std::string plan;
  int jobs = 1;
  int threads = 0;
  std::string case_command;
  bool force = false;
  bool dry_run = false;
  std::string emit_slurm;
};

void run_campaign_command(const CampaignArguments& arguments) {
  const campaign::Plan plan = campaign::read_plan(fs::absolute(arguments.plan));
  const int hardware = std::max(1u, std::thread::hardware_concurrency());
  campaign::CampaignOptions options;
  options.jobs = std::max(1, arguments.jobs);
  options.threads_per_case =
      arguments.threads > 0 ? arguments.threads : std::max(1, hardware / options.jobs);
  options.command_template = arguments.case_command;
  options.program_version = std::string(kVersion) + " " + kGitVersion;
  options.force = arguments.force;
  options.dry_run = arguments.dry_run;
  if (!arguments.emit_slurm.empty()) {
    options.emit_slurm = fs::absolute(arguments.emit_slurm);
  }
  options.slosh_executable = fs::read_symlink("/proc/self/exe");
  options.progress = &std::cerr;
  options.progress_redraw = ::isatty(STDERR_FILENO) != 0;
  if (campaign::run_campaign(plan, options, std::cout) == campaign::CampaignStatus::interrupted) {
    throw CLI::RuntimeError("slosh campaign: interrupted; run the same command again to resume",
                            130);
  }
}

} // namespace

void add_campaign_command(CLI::App& app) {
  auto arguments = std::make_shared<CampaignArguments>();
  CLI::App* command = app.add_subcommand(
      "campaign", "Run an identification campaign: manoeuvres from a base case, models fitted "
                  "on the training ones and scored on the held-out ones, one report");
  command->add_option("plan", arguments->plan, "the campaign plan (TOML)")->required();
  command->add_option("-j,--jobs", arguments->jobs, "cases run at the same time")
      ->check(CLI::Range(1, 1024));
  command
      ->add_option("--threads", arguments->threads,
                   "OpenMP threads per case (OMP_NUM_THREADS); default cores / jobs")
      ->check(CLI::Range(1, 1024));
  command->add_option("--case-command", arguments->case_command,
                      "per-case shell command instead of `slosh run {case}` ({case} = directory)");
  command->add_flag("--force", arguments->force, "run complete cases again");
  command->add_flag("--dry-run", arguments->dry_run, "check the plan and list its cases");
  command->add_option("--emit-slurm", arguments->emit_slurm,
                      "generate the cases and write a Slurm job-array script instead of running");
  command->callback([arguments] { run_campaign_command(*arguments); });
}

} // namespace sloshkit::cli
