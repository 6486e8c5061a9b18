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
  /// The rigid spacecraft alone (Gamma_s = 0) on each held-out manoeuvre: the coupled runs'
  /// reference.
  std::vector<CoupledRun> rigid_body;
  double batch_wall_seconds = 0.0; ///< of this invocation's batch (skipped cases take ~0)
  double fit_wall_seconds = 0.0;
};

/// A worst-case held-out NRMSE at or above this is no better than predicting zero torque (which
/// scores exactly 1): no skill.
constexpr double kNoSkillNrmse = 1.0;

struct Recommendation {
  std::string model;        ///< empty: none recommended
  std::string least_bad;    ///< the best candidate when it has no skill (empty otherwise)
  double worst_nrmse = 0.0; ///< that candidate's worst-case held-out NRMSE
};

/// Among the models without failures whose coupled runs all stay bounded (coupled_run.hpp), the
/// one whose worst held-out NRMSE is smallest; recommended only when that NRMSE is below
/// kNoSkillNrmse, else named as the least bad.
Recommendation recommend(const std::vector<ModelResult>& models);

/// recommend(models).model: empty when no model qualifies.
std::string recommended_model(const std::vector<ModelResult>& models);

void write_scores_csv(std::ostream& out, const std::vector<ModelResult>& models);

/// Writes every report file; returns their paths.
std::vector<std::filesystem::path> write_report(const Plan& plan, const CampaignResults& results);

} // namespace sloshkit::cli::campaign
