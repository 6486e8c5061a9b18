// `slosh run` with plant.kind = "nonlinear_emm" reads the model file `slosh campaign` writes
// (identify's own writer makes it here), and its slosh torque is that of identify's simulation of
// the same model driven by the run's recorded body rate and its derivative (a different
// formulation: identify eliminates a_O = F_s / M, the loop takes a_O from the spacecraft); a file
// with a missing key or a negative damping ratio is exit status 2 with the reason.
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/nonlinear_emm.hpp"
#include "sloshkit/identify/scoring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace sloshkit::test_support;
namespace id = sloshkit::identify;

// The SPICEsat spacecraft of cases/spicesat-emm-x: 6.84 kg dry and 0.658039 kg of water (the
// case's exact liquid; the loop's, summed on the 3 mm grid, differs by 4e-5 relative, which moves
// the model's 1 - m_s / M by 2e-6).
constexpr double kTotalMass = 6.84 + 0.658039;

id::NonlinearEmmParameters parameters() {
  id::NonlinearEmmParameters p;
  p.slosh_mass = 0.3;
  p.natural_frequency = {1.9, 1.5, 1.2};
  p.damping_ratio = {0.04, 0.05, 0.03};
  p.rest_position = {0.0, 0.15, 0.0};
  p.non_rotating_inertia = {2e-4, 1e-4, 1e-4};
  return p;
}

std::string model_file(const id::NonlinearEmmParameters& p) {
  id::NonlinearEmmFit fit;
  fit.parameters = p;
  fit.standard_errors = Eigen::VectorXd::Zero(id::NonlinearEmmParameters::count);
  fit.ipopt_status = "Solve_Succeeded";
  std::ostringstream out;
  id::write_nonlinear_emm_model_file(out, fit, kTotalMass);
  return out.str();
}

// The SPICEsat EMM case (the x slew through the wheel filter) as a 60 s run of the nonlinear EMM.
fs::path write_case(const fs::path& directory, const std::string& model) {
  std::string toml = read_file(source_path("cases/spicesat-emm-x/case.toml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"kind = \"emm\"", "kind = \"nonlinear_emm\""},
           {"duration = 100.0", "duration = 60.0"}}) {
    const std::size_t at = toml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    toml.replace(at, from.size(), to);
  }
  write_file(directory / "case.toml", toml);
  write_file(directory / "emm.toml", model);
  return directory;
}

TEST(CliNonlinearEmmModelFile, RunAgreesWithTheIdentificationModel) {
  const ScratchDirectory scratch;
  const fs::path run = write_case(scratch.path() / "run", model_file(parameters()));
  const CommandResult result = run_slosh({"run", run.string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  std::ifstream in(run / "out" / "history.csv");
  const id::Dataset data = id::uniform_history(id::read_history_csv(in, "history.csv"), "time");
  id::NonlinearEmmHistory h;
  h.name = "run";
  h.time = data.column("time");
  h.rate = id::select_columns(data, {"omega_x", "omega_y", "omega_z"}).values;
  h.rate_derivative =
      id::select_columns(data, {"omega_dot_x", "omega_dot_y", "omega_dot_z"}).values;
  const Eigen::MatrixXd measured =
      id::select_columns(data, {"gamma_s_x", "gamma_s_y", "gamma_s_z"}).values;
  const Eigen::MatrixXd model =
      id::simulate_nonlinear_emm(parameters(), kTotalMass, h).slosh_torque;
  // Both second order in the 0.01 s step: (w dt)^2 = 3.6e-4 at the fastest mode (1.9 rad/s). The
  // slew is about x, so Gamma_s,x carries the slosh; y and z only the coupling through the rates.
  const double bound = std::pow(1.9 * 0.01, 2);
  const double error = id::nrmse(model.col(0), measured.col(0));
  std::printf("slosh run, plant nonlinear_emm, against identify's simulation: Gamma_s,x NRMSE "
              "%.2e (bound %.1e), peak |Gamma_s,x| %.3e N m\n",
              error, bound, measured.col(0).cwiseAbs().maxCoeff());
  EXPECT_LT(error, bound);
  EXPECT_GT(measured.col(0).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(CliNonlinearEmmModelFile, BadModelFileIsStatus2WithTheReason) {
  const ScratchDirectory scratch;
  std::string text = model_file(parameters());
  const std::size_t at = text.find("slosh_mass");
  text.replace(at, std::string("slosh_mass").size(), "sloshmass");
  const CommandResult misspelt =
      run_slosh({"run", write_case(scratch.path() / "key", text).string(), "--quiet"});
  EXPECT_EQ(misspelt.exit_code, 2);
  EXPECT_NE(misspelt.err.find("unknown key 'sloshmass'"), std::string::npos) << misspelt.err;
  id::NonlinearEmmParameters negative = parameters();
  negative.damping_ratio(1) = -0.1;
  const CommandResult damping = run_slosh(
      {"run", write_case(scratch.path() / "damping", model_file(negative)).string(), "--quiet"});
  EXPECT_EQ(damping.exit_code, 2);
  EXPECT_NE(damping.err.find("damping_ratio must be >= 0"), std::string::npos) << damping.err;
}

} // namespace
