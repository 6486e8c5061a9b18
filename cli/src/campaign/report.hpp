#pragma once
// The campaign report, written into the plan's report directory, all or nothing:
//   report.md         the cases, the held-out score table, each model's coefficients with standard
//                     errors, its fit on the training histories and the recommended model
//   scores.csv        one row per model, manoeuvre (training and held out) and signal
//   held_out-<manoeuvre>.svg  per held-out manoeuvre: measured Gamma_s and every model's, per axis
//   model_file_name(model)    every model that fitted (the four-coefficient file is the one the
//                             EMM plant of `slosh run` reads); that of a failed fit is removed

#include "campaign/model_scores.hpp"
#include "campaign/plan.hpp"

#include <filesystem>
#include <iosfwd>
#include <vector>

namespace sloshkit::cli::campaign {

struct CaseRun {
  Manoeuvre manoeuvre;
  std::filesystem::path directory;
  double wall_seconds = 0.0; ///< of its run (0: not recorded)
};

struct CampaignResults {
  std::vector<CaseRun> cases;
  std::vector<ModelResult> models;
  double batch_wall_seconds = 0.0; ///< of this invocation's batch (skipped cases take ~0)
  double fit_wall_seconds = 0.0;
};

/// The model whose worst held-out NRMSE is smallest among the models without failures; empty when
/// none qualifies.
std::string recommended_model(const std::vector<ModelResult>& models);

void write_scores_csv(std::ostream& out, const std::vector<ModelResult>& models);

/// Writes every report file; returns their paths.
std::vector<std::filesystem::path> write_report(const Plan& plan, const CampaignResults& results);

} // namespace sloshkit::cli::campaign
