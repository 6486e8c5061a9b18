// The campaign machinery on a tiny plan with the EMM plant: the data of every manoeuvre comes from
// the EMM plant of cases/spicesat-emm-x (the paper's four-coefficient model, A_s = 0.02,
// B_s = 0.05, C_s = 0.1885, K_s = 3.553), two x slews train, a third x slew of another torque and
// timing is held out. The four-coefficient fit is of the same model class as the data, so it must
// recover the coefficients and reproduce the held-out torque up to the difference between the two
// discretisations (see kHeldOutNrmseBound). Also: the report files, a resumed campaign that runs
// nothing again, and bad plans or base cases (exit 2, file:line:column and key).
#include "campaign/campaign.hpp"
#include "campaign/plan.hpp"
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"
#include "support/thrown_message.hpp"

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;
using namespace sloshkit::test_support;
namespace campaign = sloshkit::cli::campaign;

namespace {

// The known EMM of the plant (cases/spicesat-emm-x/emm.toml).
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kA = 0.02, kB = 0.05, kC = 0.1885, kK = 3.553;

// The plant propagates the EMM exactly with the body rate linear over each coupling step of
// dt = 0.01 s (first-order hold); the fit integrates the same equations by Hermite-Simpson
// collocation (fourth order) on the recorded Omega and Omega'. The data and the model are thus of
// one class, and what separates them is the plant's linear interpolation of Omega: its error
// dt^2/8 |Omega''| peaks where the wheel torque starts or stops, Omega'' = 1.2 T / I_sat (the wheel
// filter's high-frequency gain 1.2/s on the step T = 0.006 N m, I_sat = 0.058 kg m^2):
// 1.6e-6 rad/s, or 3e-6 of the 0.5 rad/s peak rate. The bound 5e-5 leaves a factor 15 for where
// that error accumulates; a coefficient wrong by 1e-4 already moves the response by about that.
constexpr double kHeldOutNrmseBound = 5e-5;
// Each coefficient then agrees with the plant's to the same relative order; 2e-4 is four times the
// NRMSE bound, for the correlation between A_s and B_s (both multiply the one input Omega).
constexpr double kCoefficientTolerance = 2e-4;
// The polynomial NARX (one input lag) answers the rate half a coupling step late: a phase error of
// w dt / 2 at the mode w = sqrt(K_s), which leaves an NRMSE of about that (0.0094); its bound is
// w dt, as in identify's narx_test.
const double kNarxNrmseBound = std::sqrt(kK) * 0.01;
// The neural NARX of the same lags holds that linear recursion (its linear skip term, with W2 = 0)
// and starts from it; its hidden units have no nonlinearity of the plant to fit, so the same
// half-step phase error bounds it: w dt.
const double kNeuralNarxNrmseBound = kNarxNrmseBound;
// SINDy on (Gamma_s, Gamma_s') takes Gamma_s' and the state derivatives from Savitzky-Golay cubics
// over M = 10 samples either side; their truncation error is of relative order (w M dt)^4
// = 1.3e-3 at the mode (w = 1.885 rad/s, dt = 0.01 s), with a coefficient below one, and it is all
// that separates the data from the model class: bound 1.3e-3.
const double kSindyNrmseBound = std::pow(std::sqrt(kK) * 10 * 0.01, 4);
// Hankel DMDc with two delays and the rate at three samples is the plant's own discretisation: for
// a rate linear over each step (first-order hold) the sampled equation of the EMM,
// Gamma_k+1 = a_1 Gamma_k + a_2 Gamma_k-1 + sum_i b_i Omega_k+1-i (Omega' being the step's slope
// of Omega), is exact (identify/hankel_dmdc.hpp). It carries no collocation error, so it must do
// better than the four-coefficient fit, whose held-out error is that error: below its NRMSE, and
// so within the same bound, 5e-5.
constexpr double kDmdcNrmseBound = kHeldOutNrmseBound;

void write_plan(const fs::path& file, const std::string& manoeuvres) {
  write_file(
      file,
      "base = \"base\"\nstart = 1.0\nsettle = 20.0\n"
      "models = [\"four_coefficient\", \"spring_mass\", \"narx\", \"neural_narx\", \"sindy\", "
      "\"dmdc\"]\n" +
          manoeuvres);
}

const char* kManoeuvres = R"(
[[manoeuvre]]
name = "train-a"
axis = "x"
torque = 0.006
t_dur = 5.0
t_dwell = 10.0
role = "training"

[[manoeuvre]]
name = "train-b"
axis = "x"
torque = 0.003
t_dur = 10.0
t_dwell = 5.0
role = "training"

[[manoeuvre]]
name = "held"
axis = "x"
torque = 0.0045
t_dur = 7.0
t_dwell = 8.0
role = "held_out"
)";

fs::path make_campaign(const ScratchDirectory& scratch) {
  const fs::path base = scratch.path() / "base";
  fs::create_directories(base);
  for (const char* name : {"case.toml", "emm.toml"}) {
    fs::copy_file(source_path("cases/spicesat-emm-x") / name, base / name);
  }
  const fs::path plan = scratch.path() / "plan.toml";
  write_plan(plan, kManoeuvres);
  return plan;
}

campaign::CampaignOptions test_options() {
  campaign::CampaignOptions options;
  options.batch.command_template = std::string(SLOSH_BINARY) + " run {case}";
  options.batch.program_version = "campaign-test";
  return options;
}

} // namespace

TEST(Campaign, SameClassEmmIsRecoveredPredictsTheHeldOutSlewAndResumes) {
  const ScratchDirectory scratch;
  const campaign::Plan plan = campaign::read_plan(make_campaign(scratch));
  ASSERT_EQ(plan.manoeuvres.size(), 3u);
  // The spring-mass model cannot represent the four-coefficient plant's response to the rate (its
  // torque answers Omega' through M s^2 / (s^2 + C s + K), the plant's Omega through
  // (B_s s + A_s) / (s^2 + C_s s + K_s)): its fit ends with M indistinguishable from zero, which is
  // flagged as degenerate; the campaign reports it as failed and goes on with the others.
  std::ostringstream log;
  ASSERT_EQ(campaign::run_campaign(plan, test_options(), log), campaign::CampaignStatus::reported)
      << log.str();
  EXPECT_NE(log.str().find("failed: spring_mass axis x is degenerate"), std::string::npos)
      << log.str();
  const fs::path report = scratch.path() / "report";
  EXPECT_FALSE(fs::exists(report / "spring_mass_model.toml"));
  // Hankel DMDc, the plant's discretisation (kDmdcNrmseBound), predicts the held-out torque more
  // closely than the four-coefficient fit, whose collocation differs from the plant's propagation.
  EXPECT_NE(read_file(report / "report.md").find("**Recommended model:** `dmdc`"),
            std::string::npos);
  // Held-out score of the four-coefficient model, from scores.csv.
  std::istringstream csv(read_file(report / "scores.csv"));
  std::string line;
  std::getline(csv, line);
  double held_out_nrmse = kNaN;
  double held_out_peak_error = kNaN;
  double narx_nrmse = kNaN;
  double neural_narx_nrmse = kNaN;
  double sindy_nrmse = kNaN;
  double dmdc_nrmse = kNaN;
  std::string coupled_bounded;
  double coupled_rate_nrmse = kNaN;
  while (std::getline(csv, line)) {
    const auto fields = split_csv_row(line);
    if (fields[0] == "four_coefficient" && fields[2] == "held_out") {
      held_out_nrmse = std::stod(fields[4]);
      held_out_peak_error = std::stod(fields[5]);
      coupled_bounded = fields[9];
      coupled_rate_nrmse = std::stod(fields[11]);
    }
    if (fields[0] == "narx" && fields[2] == "held_out") {
      narx_nrmse = std::stod(fields[4]);
    }
    if (fields[0] == "neural_narx" && fields[2] == "held_out") {
      neural_narx_nrmse = std::stod(fields[4]);
    }
    if (fields[0] == "sindy" && fields[2] == "held_out") {
      sindy_nrmse = std::stod(fields[4]);
    }
    if (fields[0] == "dmdc" && fields[2] == "held_out") {
      dmdc_nrmse = std::stod(fields[4]);
    }
  }
  std::cout << "measured: SINDy held-out NRMSE " << sindy_nrmse << " (bound " << kSindyNrmseBound
            << ")\n";
  EXPECT_LT(sindy_nrmse, kSindyNrmseBound);
  std::cout << "measured: Hankel DMDc held-out free-run NRMSE " << dmdc_nrmse << " (bound "
            << kDmdcNrmseBound << ")\n";
  EXPECT_LT(dmdc_nrmse, kDmdcNrmseBound);
  EXPECT_LT(dmdc_nrmse, held_out_nrmse) << "the four-coefficient fit's collocation error";
  EXPECT_TRUE(fs::exists(report / "dmdc_model.txt"));
  std::cout << "measured: NARX held-out free-run NRMSE " << narx_nrmse << " (bound "
            << kNarxNrmseBound << ")\n";
  EXPECT_LT(narx_nrmse, kNarxNrmseBound);
  std::cout << "measured: neural NARX held-out free-run NRMSE " << neural_narx_nrmse << " (bound "
            << kNeuralNarxNrmseBound << ")\n";
  EXPECT_LT(neural_narx_nrmse, kNeuralNarxNrmseBound);
  EXPECT_TRUE(fs::exists(report / "neural_narx_model.txt"));
  std::cout << "measured: four-coefficient held-out NRMSE " << held_out_nrmse << ", peak error "
            << held_out_peak_error << " (bound " << kHeldOutNrmseBound << ")\n";
  EXPECT_LT(held_out_nrmse, kHeldOutNrmseBound);
  EXPECT_LT(std::abs(held_out_peak_error), kHeldOutNrmseBound);
  // In place of the plant, coupled to the rigid spacecraft on the history's wheel torque, the
  // fitted model reproduces the plant's rate: what separates them is the torque error above, a
  // small part of the rate, and the two rate integrations' second-order errors (trapezoidal here,
  // RK4 in the loop).
  std::cout << "measured: four-coefficient coupled-run rate NRMSE " << coupled_rate_nrmse
            << " (bound " << kHeldOutNrmseBound << ")\n";
  EXPECT_EQ(coupled_bounded, "true");
  EXPECT_LT(coupled_rate_nrmse, kHeldOutNrmseBound);

  const toml::table model = toml::parse_file((report / "four_coefficient_model.toml").string());
  const double fitted[] = {model["x"]["A_s"].value_or(kNaN), model["x"]["B_s"].value_or(kNaN),
                           model["x"]["C_s"].value_or(kNaN), model["x"]["K_s"].value_or(kNaN)};
  const double known[] = {kA, kB, kC, kK};
  for (int i = 0; i < 4; ++i) {
    std::cout << "measured: coefficient " << i << " fitted " << fitted[i] << ", plant " << known[i]
              << ", relative " << (fitted[i] - known[i]) / known[i] << "\n";
    EXPECT_NEAR(fitted[i], known[i], kCoefficientTolerance * known[i]) << i;
  }
  EXPECT_FALSE(model.contains("y")); // no manoeuvre excites y or z

  // Run again: every case is complete, so none runs again (the histories stay as they were).
  const fs::path history = scratch.path() / "cases" / "held" / "out" / "history.csv";
  const auto first = fs::last_write_time(history);
  ASSERT_EQ(campaign::run_campaign(plan, test_options(), log), campaign::CampaignStatus::reported)
      << log.str();
  EXPECT_EQ(fs::last_write_time(history), first);

  // The same cases with the spring-mass model alone: no model qualifies, so the campaign fails
  // (exit status 3) after writing the report that shows why.
  write_file(plan.file,
             "base = \"base\"\nstart = 1.0\nsettle = 20.0\nmodels = [\"spring_mass\"]\n" +
                 std::string(kManoeuvres));
  const std::string failure = thrown_message<std::runtime_error>(
      [&] { campaign::run_campaign(campaign::read_plan(plan.file), test_options(), log); });
  EXPECT_NE(failure.find("no model fitted and predicted the held-out manoeuvres: spring_mass axis "
                         "x is degenerate"),
            std::string::npos)
      << failure;
  EXPECT_NE(read_file(report / "report.md").find("**Recommended model:** none"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(history), first);
}

TEST(Campaign, DryRunListsTheCasesAndWritesNothing) {
  const ScratchDirectory scratch;
  const fs::path plan = make_campaign(scratch);
  const CommandResult result = run_slosh({"campaign", plan.string(), "--dry-run"});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  for (const char* name : {"train-a", "train-b", "held", " 41 ", " 46 ", " 43 "}) {
    EXPECT_NE(result.out.find(name), std::string::npos) << name << "\n" << result.out;
  }
  EXPECT_FALSE(fs::exists(scratch.path() / "cases"));

  // --emit-slurm: the cases are generated and the batch's job-array script written, one task each.
  const fs::path script = scratch.path() / "run.slurm";
  const CommandResult slurm =
      run_slosh({"campaign", plan.string(), "--emit-slurm", script.string()});
  ASSERT_EQ(slurm.exit_code, 0) << slurm.output();
  EXPECT_NE(slurm.out.find("3 array tasks"), std::string::npos) << slurm.out;
  const std::string text = read_file(script);
  for (const char* name : {"/cases/train-a", "/cases/train-b", "/cases/held"}) {
    EXPECT_NE(text.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(run_command({"bash", "-n", script.string()}).exit_code, 0);
  EXPECT_FALSE(fs::exists(scratch.path() / "cases" / "held" / "out"));

  // The shipped SPICEsat campaign: seven CFD cases (4 training, 3 held out) at 6 and 3 mm, each
  // generated case accepted by the case loader.
  for (const auto& [plan_name, grid] :
       {std::pair<std::string, std::string>{"plan.toml", "grid 6 mm"},
        {"plan-3mm.toml", "grid 3 mm"}}) {
    const CommandResult shipped = run_slosh(
        {"campaign", source_path("cases/spicesat-campaign/" + plan_name).string(), "--dry-run"});
    ASSERT_EQ(shipped.exit_code, 0) << shipped.output();
    EXPECT_NE(shipped.out.find("7 cases"), std::string::npos) << shipped.out;
    EXPECT_NE(shipped.out.find(grid), std::string::npos) << shipped.out;
    EXPECT_NE(shipped.out.find("every case checked"), std::string::npos) << shipped.out;
  }
}

TEST(Campaign, BadPlanExitsWithStatus2NamingFileAndKey) {
  const ScratchDirectory scratch;
  const fs::path plan = make_campaign(scratch);
  struct Bad {
    std::string text;
    std::string expected;
  };
  const std::string one_training = "[[manoeuvre]]\naxis = \"x\"\ntorque = 0.004\nt_dur = 5.0\n"
                                   "t_dwell = 10.0\nrole = \"training\"\n";
  const Bad bad[] = {
      {"[[manoeuvre]]\naxis = \"w\"\ntorque = 0.004\nt_dur = 5.0\nt_dwell = 10.0\nrole = "
       "\"training\"\n",
       "plan.toml:6:8: manoeuvre[0].axis: 'w' is not allowed; allowed: x, y, z, xyz"},
      {one_training, "manoeuvre: a campaign needs at least one training and one held_out"},
      {one_training + "[[manoeuvre]]\naxis = \"y\"\ntorque = 0.004\nt_dur = 5.0\nt_dwell = "
                      "10.0\nrole = \"held_out\"\n",
       "manoeuvre[1].axis: held-out axis y is excited by no training manoeuvre"},
      {one_training + "torgue = 1\n", "manoeuvre[0].torgue: unknown key"},
      {"[[manoeuvre]]\naxis = \"x\"\ntorque = -0.004\nt_dur = 5.0\nt_dwell = 10.0\nrole = "
       "\"training\"\n",
       "plan.toml:7:10: manoeuvre[0].torque: -0.004 N m is out of range"},
  };
  for (const Bad& b : bad) {
    write_plan(plan, b.text);
    const CommandResult result = run_slosh({"campaign", plan.string(), "--dry-run"});
    EXPECT_EQ(result.exit_code, 2) << result.output();
    EXPECT_NE(result.err.find(b.expected), std::string::npos) << result.err;
  }
  write_file(plan, "base = \"base\"\nmodels = [\"four_coefficient\", \"narx9\"]\n" +
                       std::string(kManoeuvres));
  const CommandResult model = run_slosh({"campaign", plan.string(), "--dry-run"});
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_NE(model.err.find("plan.toml:2:31: models: 'narx9' is not a model"), std::string::npos)
      << model.err;

  // A base case whose total centre of mass is not at O: the coupled check of the models turns the
  // body about O, so the campaign refuses it before running anything.
  write_plan(plan, kManoeuvres);
  const fs::path base_case = scratch.path() / "base" / "case.toml";
  std::string text = read_file(base_case);
  const std::string section = "[spacecraft]\n";
  text.insert(text.find(section) + section.size(), "dry_com_offset = [0.0, -0.0141, 0.0]\n");
  write_file(base_case, text);
  const CommandResult offset = run_slosh({"campaign", plan.string(), "--dry-run"});
  EXPECT_EQ(offset.exit_code, 2) << offset.output();
  EXPECT_NE(offset.err.find("case.toml:38:18: spacecraft.dry_com_offset = [0, -0.0141, 0] m"),
            std::string::npos)
      << offset.err;
}
