// `slosh campaign plan.toml`: the identification campaign of a plan (campaign/plan.hpp) end to end:
// cases generated from the base case, run as a resumable batch, models fitted on the training
// manoeuvres and scored on the held-out ones, one report.
//   slosh campaign plan.toml -j 2                 run (complete cases skipped), fit, report
//   slosh campaign plan.toml --dry-run            list the cases, write nothing
//   slosh campaign plan.toml --emit-slurm r.slurm generate the cases, write a job-array script
//   slosh campaign plan.toml --fit-only           fit and report from the runs already there
#include "commands.hpp"

#include "batch/run_arguments.hpp"
#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace sloshkit::cli {
namespace fs = std::filesystem;

namespace {

struct CampaignArguments {
  std::string plan;
  batch::RunArguments run;
  bool dry_run = false;
  bool fit_only = false;
  std::string emit_slurm;
};

void run_campaign_command(const CampaignArguments& arguments) {
  const campaign::Plan plan = campaign::read_plan(fs::absolute(arguments.plan));
  campaign::CampaignOptions options;
  options.batch = batch::batch_options(arguments.run);
  options.dry_run = arguments.dry_run;
  options.fit_only = arguments.fit_only;
  if (!arguments.emit_slurm.empty()) {
    options.emit_slurm = fs::absolute(arguments.emit_slurm);
  }
  options.slosh_executable = fs::read_symlink("/proc/self/exe");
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
  batch::add_run_options(*command, arguments->run);
  command->add_flag("--dry-run", arguments->dry_run, "check the plan and list its cases");
  command->add_flag("--fit-only", arguments->fit_only,
                    "run no case: fit and report from the complete runs of the cases' inputs "
                    "already there, whatever program version made them");
  command->add_option("--emit-slurm", arguments->emit_slurm,
                      "generate the cases and write a Slurm job-array script instead of running");
  command->callback([arguments] { run_campaign_command(*arguments); });
}

} // namespace sloshkit::cli
