// `slosh run` end to end on cases/spicesat-emm-x: exit status, every output file, the summary, the
// single-axis equation I_sat Omega' = Gamma_rw + Gamma_s holding row by row in history.csv (which
// checks that the command took I_sat = 0.058 kg m^2 from the case, with the frozen liquid counted
// once), an exact restart from a checkpoint, and exit status 2 for a bad EMM model file.
#include "support/run_slosh.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using sloshkit::test_support::CommandResult;
using sloshkit::test_support::read_file;
using sloshkit::test_support::run_slosh;
using sloshkit::test_support::ScratchDirectory;
using sloshkit::test_support::source_path;
using sloshkit::test_support::split_csv_row;

fs::path copy_case(const fs::path& into) {
  const fs::path source = source_path("cases/spicesat-emm-x");
  fs::create_directories(into);
  for (const char* name : {"case.toml", "emm.toml"}) {
    fs::copy_file(source / name, into / name, fs::copy_options::overwrite_existing);
  }
  return into;
}

} // namespace

TEST(SloshRun, SpicesatEmmCaseEndToEnd) {
  const ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  const CommandResult run = run_slosh(
      {"run", source_path("cases/spicesat-emm-x").string(), "--quiet", "--output", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.output();
  for (const fs::path name : {"resolved.toml", "history.csv", "summary.json", "sensors/gyro.csv",
                              "sensors/accelerometer.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "summary.json"));
  const double peak = summary["peak_slosh_torque_Nm"]["x"];
  const double drift = summary["angular_momentum_drift_relative"];
  EXPECT_GT(peak, 1e-3);
  EXPECT_EQ(summary["peak_slosh_torque_Nm"]["y"], 0.0);
  EXPECT_LT(drift, 1e-12);

  // history.csv: I_sat omega_dot_x = gamma_rw_x + gamma_s_x in every row.
  std::ifstream history(out / "history.csv");
  std::string line;
  std::getline(history, line);
  const std::vector<std::string> header = split_csv_row(line);
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) {
        return i;
      }
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t rate = column("omega_dot_x [rad/s^2]");
  const std::size_t wheel = column("gamma_rw_x [N m]");
  const std::size_t slosh = column("gamma_s_x [N m]");
  double worst = 0.0;
  int rows = 0;
  while (std::getline(history, line)) {
    const std::vector<std::string> f = split_csv_row(line);
    const double residual = 0.058 * std::stod(f[rate]) - std::stod(f[wheel]) - std::stod(f[slosh]);
    worst = std::max(worst, std::abs(residual));
    ++rows;
  }
  std::printf("slosh run spicesat-emm-x: %d rows, peak |Gamma_s,x| %.6e N m, momentum drift %.2e; "
              "measured max |I_sat Omega' - Gamma_rw - Gamma_s| %.2e N m, tolerance 1e-15\n",
              rows, peak, drift, worst);
  EXPECT_EQ(rows, 10001); // 10000 step starts and the final state
  EXPECT_LT(worst, 1e-15);
}

TEST(SloshRun, RestartFromCheckpointIsExact) {
  const ScratchDirectory scratch;
  const fs::path case_dir = copy_case(scratch.path() / "case");
  std::string text = read_file(case_dir / "case.toml");
  text.replace(text.find("duration = 100.0"), 16, "duration = 100.0\ncheckpoint_interval = 40.0");
  std::ofstream(case_dir / "case.toml") << text;
  const CommandResult first = run_slosh({"run", case_dir.string(), "--quiet"});
  ASSERT_EQ(first.exit_code, 0) << first.output();
  const std::string whole = read_file(case_dir / "out" / "history.csv");
  ASSERT_TRUE(fs::is_regular_file(case_dir / "out" / "checkpoint.txt"));
  const CommandResult restarted = run_slosh({"run", case_dir.string(), "--quiet", "--restart"});
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output();
  EXPECT_EQ(read_file(case_dir / "out" / "history.csv"), whole);
}

TEST(SloshRun, BadModelFileIsExitStatus2) {
  const ScratchDirectory scratch;
  const fs::path case_dir = copy_case(scratch.path() / "case");
  std::ofstream(case_dir / "emm.toml") << "model = \"four_coefficient\"\n[x]\nA_s = 0.02\nB = 1\n";
  const CommandResult run = run_slosh({"run", case_dir.string(), "--quiet"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("x.B"), std::string::npos) << run.output();
}
