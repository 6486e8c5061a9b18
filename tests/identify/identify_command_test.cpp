// End to end: `slosh identify` on synthetic history CSVs in the coupling's column names (two
// training manoeuvres, one held-out manoeuvre, a shortened last step) must write a model file whose
// coefficients are the true ones, a report with the score table and an SVG plot; bad input must
// throw with the column named; an iteration limit that stops Ipopt early must exit with status 3.
#include "commands.hpp"
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"
#include "synthetic_emm.hpp"

#include "sloshkit/identify/dataset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace sloshkit::identify {
namespace {

namespace fs = std::filesystem;

void write_history(const fs::path& path, const EmmHistory& h, bool shortened_last_step) {
  Dataset d;
  d.source = path.string();
  d.names = {"time", "omega_x", "omega_dot_x", "gamma_s_x"};
  d.units = {"s", "rad/s", "rad/s^2", "N m"};
  const Eigen::Index n = h.time.size();
  d.values.resize(n + (shortened_last_step ? 1 : 0), 4);
  d.values.topRows(n) << h.time, h.rate, h.rate_derivative, h.torque;
  if (shortened_last_step) {
    d.values.row(n) = d.values.row(n - 1);
    d.values(n, 0) += 0.25 * (h.time(1) - h.time(0));
  }
  std::ofstream out(path);
  write_history_csv(out, d);
}

void run(const std::vector<std::string>& arguments) {
  CLI::App app;
  cli::add_identify_command(app);
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  app.parse(reversed);
}

double value_of(const std::string& toml, const std::string& key) {
  const auto at = toml.find("\n" + key + " = ");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(toml.substr(at + key.size() + 4));
}

TEST(IdentifyCommand, FitsWritesModelReportAndPlot) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const test::EmmTruth truth;
  write_history(dir / "a.csv",
                test::make_emm_history("a", {0.004, 10.0, 30.0}, truth, 70.0, 0.02, 0.0, 1), true);
  write_history(dir / "b.csv",
                test::make_emm_history("b", {0.003, 6.0, 25.0}, truth, 60.0, 0.02, 0.0, 2), false);
  write_history(dir / "c.csv",
                test::make_emm_history("c", {0.006, 8.0, 35.0}, truth, 70.0, 0.02, 0.0, 3), false);
  std::ostringstream captured;
  std::streambuf* previous = std::cout.rdbuf(captured.rdbuf());
  run({"identify", "--train", (dir / "a.csv").string(), (dir / "b.csv").string(), "--test",
       (dir / "c.csv").string(), "--axis", "x", "-o", (dir / "out").string()});
  std::cout.rdbuf(previous);
  const std::string model = test_support::read_file(dir / "out" / "emm_model.toml");
  const double k = value_of(model, "K_s");
  const double c = value_of(model, "C_s");
  const double error = std::max(std::abs(k / truth.k - 1.0), std::abs(c / truth.c - 1.0));
  std::cout << "slosh identify (noise-free CSVs): max relative error of C_s, K_s: measured "
            << error << ", tolerance 1e-6\n";
  EXPECT_LT(error, 1e-6);
  const std::string report = test_support::read_file(dir / "out" / "report.md");
  EXPECT_NE(report.find("resampled at its median step"), std::string::npos);
  EXPECT_NE(report.find("| held-out | extrapolation |"), std::string::npos);
  EXPECT_NE(report.find("Solve_Succeeded"), std::string::npos);
  EXPECT_EQ(test_support::read_file(dir / "out" / "plot.svg").rfind("<svg", 0), 0U);
  try {
    run({"identify", "--train", (dir / "a.csv").string(), "--axis", "y", "-o",
         (dir / "bad").string()});
    FAIL() << "a missing column was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'omega_y'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "bad" / "report.md"));
}

// An iteration limit too small to converge: `slosh identify` exits with status 3 and names the
// Ipopt status, still writes the report (marked not converged) and writes no model file.
TEST(IdentifyCommand, IterationLimitIsSolverFailure) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const test::EmmTruth truth;
  write_history(dir / "a.csv",
                test::make_emm_history("a", {0.004, 10.0, 30.0}, truth, 70.0, 0.02, 0.05, 1),
                false);
  const fs::path out = dir / "out";
  const test_support::CommandResult result =
      test_support::run_slosh({"identify", "--train", (dir / "a.csv").string(), "--axis", "x",
                               "--max-iterations", "1", "-o", out.string()});
  std::cout << "slosh identify --max-iterations 1: exit status " << result.exit_code
            << ", stderr: " << result.err;
  EXPECT_EQ(result.exit_code, 3) << result.output();
  EXPECT_NE(result.err.find("did not converge: Ipopt returned Maximum_Iterations_Exceeded"),
            std::string::npos)
      << result.err;
  const std::string report = test_support::read_file(out / "report.md");
  EXPECT_NE(report.find("Maximum_Iterations_Exceeded"), std::string::npos) << report;
  EXPECT_NE(report.find("**Not converged**"), std::string::npos) << report;
  EXPECT_FALSE(fs::exists(out / "emm_model.toml"));
}

// One bang-stop-bang manoeuvre from rest, noise-free, 70 s at 0.02 s, in a scratch directory.
class IdentifyEmmCommand : public ::testing::Test {
 protected:
  IdentifyEmmCommand() {
    write_history(history,
                  test::make_emm_history("a", {0.004, 10.0, 30.0}, truth, 70.0, 0.02, 0.0, 1),
                  false);
  }
  const test_support::ScratchDirectory scratch;
  const test::EmmTruth truth;
  const fs::path history = scratch.path() / "a.csv";
  const fs::path out = scratch.path() / "out";
};

// --emm-start: with no Ipopt iteration allowed the reported coefficients are the given start
// exactly (so it is what Ipopt starts from); with the default limit the fit from that start still
// recovers the truth; a start of the wrong length or outside the bounds exits with 2.
TEST_F(IdentifyEmmCommand, EmmStartIsWhereIpoptStarts) {
  auto identify = [&](const std::string& start, const std::string& iterations) {
    return test_support::run_slosh({"identify", "--train", history.string(), "--axis", "x",
                                    "--emm-start", start, "--max-iterations", iterations, "-o",
                                    out.string()});
  };
  test_support::CommandResult result = identify("0.01,0.03,0.3,5", "0");
  EXPECT_EQ(result.exit_code, 3) << result.output();
  std::string report = test_support::read_file(out / "report.md");
  for (const char* row : {"| A_s | 0.01 |", "| B_s | 0.03 |", "| C_s | 0.3 |", "| K_s | 5 |"}) {
    EXPECT_NE(report.find(row), std::string::npos) << row << "\n" << report;
  }
  EXPECT_NE(report.find("from the --emm-start values"), std::string::npos);
  result = identify("0.01,0.03,0.3,5", "300");
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const std::string model = test_support::read_file(out / "emm_model.toml");
  const double error = std::max(std::abs(value_of(model, "K_s") / truth.k - 1.0),
                                std::abs(value_of(model, "C_s") / truth.c - 1.0));
  std::cout << "EMM fit from --emm-start 0.01,0.03,0.3,5 (truth A 0.02, B 0.05, C " << truth.c
            << ", K " << truth.k << "): max relative error of C_s, K_s measured " << error
            << ", tolerance 1e-6 (as from the equation-error start)\n";
  EXPECT_LT(error, 1e-6);
  for (const char* bad : {"0.01,0.03,0.3", "0.01,0.03,0.3,0", "0.01,0.03,-0.1,5"}) {
    result = identify(bad, "300");
    EXPECT_EQ(result.exit_code, 2) << result.output();
    EXPECT_TRUE(result.err.find("EMM fit: the start needs 4 values (A_s, B_s, C_s, K_s)") !=
                    std::string::npos ||
                result.err.find("is outside its bound") != std::string::npos)
        << result.err;
    std::cout << "refused --emm-start " << bad << ": " << result.err;
  }
}

// --initial-state rest holds the slosh state at the first sample at zero. A noise-free history
// that starts at rest is fitted exactly that way; cut at t = 20 s (--from 20), mid-manoeuvre, it
// starts in motion: a free initial state still recovers the truth, one held at rest cannot.
TEST_F(IdentifyEmmCommand, InitialStateAtRestIsHeldAtZero) {
  auto error_of = [&](const std::string& initial_state, const std::string& from) {
    const test_support::CommandResult result = test_support::run_slosh(
        {"identify", "--train", history.string(), "--axis", "x", "--initial-state", initial_state,
         "--from", from, "-o", out.string()});
    EXPECT_EQ(result.exit_code, 0) << result.output();
    const std::string model = test_support::read_file(out / "emm_model.toml");
    return std::max(std::abs(value_of(model, "K_s") / truth.k - 1.0),
                    std::abs(value_of(model, "C_s") / truth.c - 1.0));
  };
  const double rest_from_rest = error_of("rest", "0");
  const double free_in_motion = error_of("free", "20");
  const double rest_in_motion = error_of("rest", "20");
  std::cout << "max relative error of C_s, K_s: held at rest on a record from rest "
            << rest_from_rest << " (tolerance 1e-6), free from t = 20 s " << free_in_motion
            << " (tolerance 1e-6), held at rest from t = 20 s " << rest_in_motion
            << " (must exceed 1e-2)\n";
  EXPECT_LT(rest_from_rest, 1e-6);
  EXPECT_LT(free_in_motion, 1e-6);
  EXPECT_GT(rest_in_motion, 1e-2);
  EXPECT_NE(test_support::read_file(out / "report.md").find("held at rest"), std::string::npos);
}

// Forward-backward DMD at a rank beyond the data's (two damped waves on 16 points have rank 4):
// the fit is not finite, so `slosh identify` reports it, writes no model file and exits with 3.
TEST(IdentifyCommand, NonFiniteDmdIsSolverFailure) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  Dataset d;
  d.names = {"time"};
  d.units = {"s"};
  const int points = 16;
  const int samples = 500;
  std::string channels;
  for (int j = 0; j < points; ++j) {
    d.names.push_back("u" + std::to_string(j));
    d.units.push_back("-");
    channels += (j == 0 ? "" : ",") + d.names.back();
  }
  d.values.resize(samples, points + 1);
  for (int k = 0; k < samples; ++k) {
    const double t = 0.02 * k;
    d.values(k, 0) = t;
    for (int j = 0; j < points; ++j) {
      const double x = static_cast<double>(j) / points;
      d.values(k, j + 1) = std::sin(2.0 * M_PI * x) * std::cos(M_PI * t) * std::exp(-0.1 * t) +
                           0.7 * std::cos(4.0 * M_PI * x - 2.4 * M_PI * t) * std::exp(-0.25 * t);
    }
  }
  {
    std::ofstream out(dir / "waves.csv");
    write_history_csv(out, d);
  }
  const fs::path out = dir / "out";
  const test_support::CommandResult result = test_support::run_slosh(
      {"identify", "--model", "dmd", "--train", (dir / "waves.csv").string(), "--channels",
       channels, "--delays", "2", "--rank", "6", "--dmd-variant", "forward_backward", "-o",
       out.string()});
  std::cout << "slosh identify --model dmd forward_backward rank 6: exit status "
            << result.exit_code << ", stderr: " << result.err;
  EXPECT_EQ(result.exit_code, 3) << result.output();
  EXPECT_NE(result.err.find("the dmd fit failed: the fit is"), std::string::npos) << result.err;
  EXPECT_NE(test_support::read_file(out / "report.md").find("**Failed:**"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "dmd_model.txt"));
}

} // namespace
} // namespace sloshkit::identify
