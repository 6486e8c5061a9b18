// `slosh run` with plant.kind = "pendulum" reads the spring-mass model file that
// `slosh identify --model spring_mass` writes (identify's own writer makes it here): the run
// equals, row by row, the run with the plant's native file for the same mass at the tank centre
// moving normal to the fitted axis; a lever arm that is not the tank centre's distance from the
// axis, and a spring-mass file given to the EMM plant, are exit status 2 with the reason.
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include "sloshkit/identify/emm_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace sloshkit::test_support;

// The x-axis spring-mass fit as identify writes it: m = 0.2 kg, 0.30 Hz, zeta 0.05, L = `lever`.
std::string identified_model_file(double lever_arm) {
  sloshkit::identify::EmmFitResult fit;
  fit.kind = sloshkit::identify::EmmKind::spring_mass;
  fit.slosh_mass = 0.2;
  fit.natural_frequency = 1.885;
  fit.damping_ratio = 0.05;
  fit.lever_arm = lever_arm;
  fit.ipopt_status = "Solve_Succeeded";
  std::ostringstream out;
  sloshkit::identify::write_emm_model_file(out, {{"x", fit}});
  return out.str();
}

// The SPICEsat EMM case (tank centre (0, 0.15, 0) m) as a 60 s pendulum-plant run of `model`.
fs::path write_case(const fs::path& directory, const std::string& kind, const std::string& model) {
  std::string toml = read_file(source_path("cases/spicesat-emm-x/case.toml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"kind = \"emm\"", "kind = \"" + kind + "\""},
           {"duration = 100.0", "duration = 60.0"}}) {
    const std::size_t at = toml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    toml.replace(at, from.size(), to);
  }
  write_file(directory / "case.toml", toml);
  write_file(directory / "emm.toml", model);
  return directory;
}

double peak_slosh_torque_x(const std::string& history) {
  std::istringstream in(history);
  std::string row;
  std::getline(in, row);
  const std::vector<std::string> header = split_csv_row(row);
  const auto column = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), "gamma_s_x [N m]") - header.begin());
  EXPECT_LT(column, header.size());
  double peak = 0.0;
  while (std::getline(in, row) && column < header.size()) {
    peak = std::max(peak, std::abs(std::stod(split_csv_row(row)[column])));
  }
  return peak;
}

TEST(CliPendulumModelFile, IdentifiedSpringMassFileRunsLikeTheNativeOne) {
  const ScratchDirectory scratch;
  const fs::path identified =
      write_case(scratch.path() / "identified", "pendulum", identified_model_file(0.15));
  const fs::path native =
      write_case(scratch.path() / "native", "pendulum",
                 "model = \"spring_mass\"\nmass = 0.2\nnatural_frequency = 1.885\n"
                 "damping_ratio = 0.05\nattachment_point = [0.0, 0.15, 0.0]\n"
                 "normal_axis = [1.0, 0.0, 0.0]\n");
  for (const fs::path& run : {identified, native}) {
    const CommandResult result = run_slosh({"run", run.string(), "--quiet"});
    ASSERT_EQ(result.exit_code, 0) << run << ": " << result.output();
  }
  const std::string history = read_file(identified / "out" / "history.csv");
  const double peak = peak_slosh_torque_x(history);
  std::printf("pendulum plant from the identify spring-mass file: measured peak |Gamma_s,x| %.6e N "
              "m (must be > 1e-5), history.csv identical to the native file's run: %s\n",
              peak, history == read_file(native / "out" / "history.csv") ? "yes" : "no");
  EXPECT_GT(peak, 1e-5);
  EXPECT_EQ(history, read_file(native / "out" / "history.csv"));
}

TEST(CliPendulumModelFile, MismatchedLeverArmAndWrongPlantAreStatus2) {
  const ScratchDirectory scratch;
  const fs::path lever =
      write_case(scratch.path() / "lever", "pendulum", identified_model_file(0.1));
  const CommandResult wrong_lever = run_slosh({"run", lever.string(), "--quiet"});
  EXPECT_EQ(wrong_lever.exit_code, 2);
  EXPECT_NE(wrong_lever.err.find("x.lever_arm = 0.1 m, but the tank centre"), std::string::npos)
      << wrong_lever.err;
  const fs::path emm = write_case(scratch.path() / "emm", "emm", identified_model_file(0.15));
  const CommandResult wrong_plant = run_slosh({"run", emm.string(), "--quiet"});
  EXPECT_EQ(wrong_plant.exit_code, 2);
  EXPECT_NE(wrong_plant.err.find("is for plant.kind = \"pendulum\""), std::string::npos)
      << wrong_plant.err;
}

} // namespace
