#pragma once
// Running a campaign plan end to end: generate one case per manoeuvre from the base case (the
// sweep's case writer), run them as a resumable batch (the batch runner: complete cases are
// skipped), fit every model on the training histories, score it on the held-out ones and write
// the report (report.hpp). With a Slurm script requested, the cases are generated and the script
// written instead of running them; the same command run again after the array has finished fits
// and reports.

#include "batch/runner.hpp"
#include "campaign/plan.hpp"

#include <filesystem>
#include <ostream>
#include <string>

namespace sloshkit::cli::campaign {

struct CampaignOptions {
  batch::BatchOptions batch; ///< how the cases run (jobs, threads, command, force)
  bool dry_run = false;      ///< generate and check the cases elsewhere, list them
  /// Run no case: every case must hold a complete run of its inputs, by any program version (a
  /// refit after a change to the models, not to the runs).
  bool fit_only = false;
  std::filesystem::path emit_slurm;       ///< non-empty: write this Slurm script, run nothing
  std::filesystem::path slosh_executable; ///< for the Slurm script
};

enum class CampaignStatus { reported, listed, slurm_written, interrupted };

/// Throws InputError for a generated case the case loader rejects (names the generated file) and
/// std::runtime_error (exit status 3) when a case fails, a history cannot be read, or no model
/// qualifies for the recommendation (every one failed); a model that fails while others do not is
/// reported (report.md and a "failed: ..." line on `out`), not thrown.
CampaignStatus run_campaign(const Plan& plan, const CampaignOptions& options, std::ostream& out);

} // namespace sloshkit::cli::campaign
