// `slosh identify` settings for SINDy and DMD, end to end through the binary, each against an
// analytic answer: given derivatives, no constant term, ridge weight, Savitzky-Golay window and
// order, the time window, the threshold path, DMD's continuous eigenvalues; bad values exit with 2;
// a model whose simulation diverges keeps its model file and exits with 3.
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include "sloshkit/identify/dataset.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace sloshkit::identify {
namespace {

namespace fs = std::filesystem;
using test_support::CommandResult;
using test_support::run_slosh;

// A history CSV of `samples` rows at step dt from t0, one column per (name, function of t).
void write_csv(const fs::path& path, int samples, double dt,
               const std::vector<std::pair<std::string, std::function<double(double)>>>& columns,
               double t0 = 0.0) {
  Dataset d;
  d.source = path.string();
  d.names = {"time"};
  d.units = {"s"};
  for (const auto& column : columns) {
    d.names.push_back(column.first);
    d.units.push_back("-");
  }
  d.values.resize(samples, static_cast<Eigen::Index>(columns.size() + 1));
  for (int k = 0; k < samples; ++k) {
    const double t = t0 + dt * k;
    d.values(k, 0) = t;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      d.values(k, static_cast<Eigen::Index>(c + 1)) = columns[c].second(t);
    }
  }
  std::ofstream out(path);
  write_history_csv(out, d);
}

// The coefficient of `feature` in the equation of state column `state` (0-based) of
// sindy_model.txt; NaN when the feature is not in the library.
double coefficient(const fs::path& model_file, const std::string& feature, int state) {
  std::istringstream in(test_support::read_file(model_file));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(feature + ",", 0) == 0) {
      std::istringstream fields(line.substr(feature.size() + 1));
      std::string value;
      for (int i = 0; i <= state; ++i) {
        std::getline(fields, value, ',');
      }
      return std::stod(value);
    }
  }
  return std::nan("");
}

// `first` then `then`: common arguments and one case's.
std::vector<std::string> joined(std::vector<std::string> first,
                                const std::vector<std::string>& then) {
  first.insert(first.end(), then.begin(), then.end());
  return first;
}

// A library of the variables alone (no constant, no products) fitted by plain least squares.
const std::vector<std::string> kLinearExactLibrary{"--degree", "1", "--no-constant", "--threshold",
                                                   "0"};

CommandResult identify(const fs::path& dir, const std::vector<std::string>& extra) {
  std::vector<std::string> arguments{"identify", "--model", "sindy", "-o", (dir / "out").string()};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return run_slosh(arguments);
}

// x' = -a x with its exact derivative given. On unit-RMS columns the one-column ridge problem is
// (1 + alpha) xi_n = -1: the ridge shrinks the normalised coefficient to 1 / (1 + alpha) before the
// threshold, so with alpha = 0.25 (0.8) a threshold of 0.79 keeps the term and 0.81 drops it; a
// kept term is refitted without the ridge (unbiased), so its coefficient is -a exactly.
TEST(IdentifyOptions, RidgeShrinksBeforeTheThresholdAndGivenDerivativesAreExact) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const double a = 2.0;
  write_csv(dir / "decay.csv", 400, 0.01,
            {{"x", [&](double t) { return std::exp(-a * t); }},
             {"x_dot", [&](double t) { return -a * std::exp(-a * t); }}});
  struct Case {
    const char* ridge;
    const char* threshold;
    double expected;
  };
  for (const Case& c :
       {Case{"0", "0.81", -a}, Case{"0.25", "0.79", -a}, Case{"0.25", "0.81", 0.0}}) {
    const CommandResult result =
        identify(dir, {"--train", (dir / "decay.csv").string(), "--states", "x",
                       "--derivative-columns", "x_dot", "--degree", "1", "--no-constant",
                       "--threshold", c.threshold, "--ridge", c.ridge});
    ASSERT_EQ(result.exit_code, 0) << result.output();
    const fs::path model = dir / "out" / "sindy_model.txt";
    const double fitted = coefficient(model, "x", 0);
    std::cout << "ridge " << c.ridge << ", threshold " << c.threshold
              << ": coefficient of x measured " << fitted << ", analytic " << c.expected
              << ", tolerance 1e-9 relative (round-off of a one-column solve)\n";
    EXPECT_NEAR(fitted, c.expected, 1e-9 * a);
    // --no-constant: the library has no constant term at all.
    EXPECT_TRUE(std::isnan(coefficient(model, "1", 0))) << test_support::read_file(model);
  }
  for (const char* bad : {"-1", "inf", "nan"}) {
    const CommandResult result =
        identify(dir, {"--train", (dir / "decay.csv").string(), "--states", "x", "--ridge", bad});
    EXPECT_EQ(result.exit_code, 2) << result.output();
    EXPECT_NE(result.err.find("--ridge"), std::string::npos) << result.err;
  }
  const CommandResult result = identify(dir, {"--train", (dir / "decay.csv").string(), "--states",
                                              "x", "--derivative-columns", "x_dot,x"});
  EXPECT_EQ(result.exit_code, 2) << result.output();
  EXPECT_NE(result.err.find("one derivative column per state"), std::string::npos) << result.err;
}

// x = t^2 and input u = 2 t = x'. A Savitzky-Golay fit of order 2 is exact for a quadratic, so
// x' = 1 u exactly. A fit of order 1 (a line) over a symmetric window of 2m+1 samples gives the
// slope 2 t exactly too, but on the m samples at each end the window is shifted inward and the
// line's slope is that at the window's centre, 2 t_m and 2 t_(n-1-m): the regression on (x, u) of
// those estimates is computed here in closed form and depends on the window.
TEST(IdentifyOptions, SavitzkyGolayWindowAndOrderMatchTheClosedForm) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const int n = 200;
  const double dt = 0.01;
  write_csv(dir / "square.csv", n, dt,
            {{"x", [](double t) { return t * t; }}, {"u", [](double t) { return 2.0 * t; }}});
  const std::vector<std::string> common =
      joined({"--train", (dir / "square.csv").string(), "--states", "x", "--inputs", "u",
              "--derivative", "savitzky_golay"},
             kLinearExactLibrary);
  CommandResult result = identify(dir, joined(common, {"--sg-window", "7", "--sg-order", "2"}));
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const fs::path model = dir / "out" / "sindy_model.txt";
  std::cout << "Savitzky-Golay order 2 on t^2: coefficients of u / x measured "
            << coefficient(model, "u", 0) << " / " << coefficient(model, "x", 0)
            << ", analytic 1 / 0, tolerance 1e-9 (round-off)\n";
  EXPECT_NEAR(coefficient(model, "u", 0), 1.0, 1e-9);
  EXPECT_NEAR(coefficient(model, "x", 0), 0.0, 1e-9);

  const int m = 7; // --sg-window 15 (not the default 21)
  Eigen::MatrixXd theta(n, 2);
  Eigen::VectorXd estimate(n);
  for (int k = 0; k < n; ++k) {
    const double t = dt * k;
    theta(k, 0) = t * t;
    theta(k, 1) = 2.0 * t;
    const int centre = std::clamp(k, m, n - 1 - m);
    estimate(k) = 2.0 * dt * centre;
  }
  const Eigen::Vector2d expected = theta.colPivHouseholderQr().solve(estimate);
  result = identify(dir, joined(common, {"--sg-window", "15", "--sg-order", "1"}));
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const double x_term = coefficient(model, "x", 0);
  const double u_term = coefficient(model, "u", 0);
  std::cout << "Savitzky-Golay order 1 over 15 samples on t^2: coefficients of x / u measured "
            << x_term << " / " << u_term << ", closed form " << expected(0) << " / " << expected(1)
            << ", tolerance 1e-9 (round-off)\n";
  EXPECT_NEAR(x_term, expected(0), 1e-9);
  EXPECT_NEAR(u_term, expected(1), 1e-9);
  EXPECT_GT(std::abs(x_term), 1e-3); // the ends matter: this is not the order-2 answer

  for (const auto& bad :
       std::vector<std::vector<std::string>>{{"--sg-window", "8"},
                                             {"--sg-window", "1"},
                                             {"--sg-window", "7", "--sg-order", "7"},
                                             {"--sg-order", "0"}}) {
    result = identify(dir, joined(common, bad));
    EXPECT_EQ(result.exit_code, 2) << result.output();
    EXPECT_NE(result.err.find("Savitzky-Golay"), std::string::npos) << result.err;
  }
  result = identify(
      dir, {"--train", (dir / "square.csv").string(), "--states", "x", "--sg-window", "7"});
  EXPECT_EQ(result.exit_code, 2) << result.output();
  EXPECT_NE(result.err.find("apply to --derivative savitzky_golay"), std::string::npos)
      << result.err;
}

// x' = -2 x up to t = 1, then x' = -5 x (continuous x): with --from 1.195 only the second law is in
// the data, so the fit is exactly -5; the full record gives neither.
TEST(IdentifyOptions, TimeWindowKeepsOnlyItsSamples) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  auto x = [](double t) {
    return t <= 1.0 ? std::exp(-2.0 * t) : std::exp(-2.0 - 5.0 * (t - 1.0));
  };
  auto x_dot = [&](double t) { return (t <= 1.0 ? -2.0 : -5.0) * x(t); };
  write_csv(dir / "two_laws.csv", 301, 0.01, {{"x", x}, {"x_dot", x_dot}});
  const std::vector<std::string> common = joined({"--train", (dir / "two_laws.csv").string(),
                                                  "--states", "x", "--derivative-columns", "x_dot"},
                                                 kLinearExactLibrary);
  CommandResult result = identify(dir, joined(common, {"--from", "1.195", "--to", "2.805"}));
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const double windowed = coefficient(dir / "out" / "sindy_model.txt", "x", 0);
  EXPECT_NE(test_support::read_file(dir / "out" / "report.md").find("(161 samples)"),
            std::string::npos); // 1.20, 1.21, ..., 2.80 s
  result = identify(dir, common);
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const double whole = coefficient(dir / "out" / "sindy_model.txt", "x", 0);
  std::cout << "time window [1.195, 2.805] s: coefficient of x measured " << windowed
            << ", analytic -5, tolerance 1e-9 (round-off); whole record " << whole << "\n";
  EXPECT_NEAR(windowed, -5.0, 1e-9);
  EXPECT_GT(std::abs(whole + 5.0), 0.1);

  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"--from", "2", "--to", "1"}, {"--from", "nan"}, {"--to", "inf"}, {"--from", "2.995"}}) {
    result = identify(dir, joined(common, bad));
    EXPECT_EQ(result.exit_code, 2) << result.output();
    EXPECT_NE(result.err.find("--"), std::string::npos) << result.err;
    std::cout << "refused: " << result.err;
  }
}

// A lightly damped oscillator x' = v, v' = -K x - C v: the damping term's normalised coefficient
// C rms(v) / rms(v') (about 2 zeta = 0.026) lies below the default threshold 0.05, so the default
// drops it; the report's threshold path must show it kept below that value and dropped at the
// first grid threshold above it.
TEST(IdentifyOptions, ThresholdPathShowsTheDroppedDampingTerm) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const double w = 2.0 * M_PI * 0.5;
  const double zeta = 0.013;
  const double sigma = zeta * w;
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  auto x = [&](double t) { return std::exp(-sigma * t) * std::cos(wd * t); };
  auto v = [&](double t) {
    return std::exp(-sigma * t) * (-sigma * std::cos(wd * t) - wd * std::sin(wd * t));
  };
  auto v_dot = [&](double t) { return -w * w * x(t) - 2.0 * zeta * w * v(t); };
  const int n = 2000;
  const double dt = 0.01;
  write_csv(dir / "oscillator.csv", n, dt, {{"x", x}, {"v", v}, {"v_dot", v_dot}});
  const CommandResult result =
      identify(dir, {"--train", (dir / "oscillator.csv").string(), "--states", "x,v",
                     "--derivative-columns", "v,v_dot", "--degree", "1", "--no-constant"});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  double sum_v = 0.0;
  double sum_v_dot = 0.0;
  for (int k = 0; k < n; ++k) {
    sum_v += v(dt * k) * v(dt * k);
    sum_v_dot += v_dot(dt * k) * v_dot(dt * k);
  }
  const double normalised = 2.0 * zeta * w * std::sqrt(sum_v / sum_v_dot);
  // The grid 10^(-4 + 4 i / 24); the first value above the normalised damping coefficient.
  int first_above = 0;
  while (std::pow(10.0, -4.0 + 4.0 * first_above / 24.0) <= normalised) {
    ++first_above;
  }
  const double drop_at = std::pow(10.0, -4.0 + 4.0 * first_above / 24.0);
  const double keep_at = std::pow(10.0, -4.0 + 4.0 * (first_above - 1) / 24.0);
  const std::string report = test_support::read_file(dir / "out" / "report.md");
  std::ostringstream dropped_row;
  dropped_row << "| " << std::setprecision(4) << drop_at << " | 1 | 1 | v': v |";
  std::ostringstream kept_row;
  kept_row << "| " << std::setprecision(4) << keep_at << " | 1 | 2 | - |";
  std::cout << "damping term's normalised coefficient " << normalised << "; expected rows '"
            << kept_row.str() << "' and '" << dropped_row.str() << "'\n";
  EXPECT_NE(report.find(kept_row.str()), std::string::npos) << report;
  EXPECT_NE(report.find(dropped_row.str()), std::string::npos) << report;
  EXPECT_NE(report.find("| 0.05 (used) | 1 | 1 | - |"), std::string::npos) << report;
}

// x = 1 / (1 - t) solves x' = x^2 and blows up at t = 1: fitted on t < 0.8, the model's
// simulation of a held-out history through t = 1 diverges. The model file (x' = 1 x^2) is still
// written, the report records the failure, and the exit status is 3.
TEST(IdentifyOptions, DivergingSimulationKeepsTheModel) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  auto x = [](double t) { return 1.0 / (1.0 - t); };
  write_csv(dir / "train.csv", 801, 0.001, {{"x", x}});
  write_csv(dir / "test.csv", 500, 0.003, {{"x", x}});
  const CommandResult result =
      identify(dir, {"--train", (dir / "train.csv").string(), "--test", (dir / "test.csv").string(),
                     "--states", "x", "--degree", "2"});
  std::cout << "diverging SINDy simulation: exit status " << result.exit_code << ", stderr "
            << result.err;
  EXPECT_EQ(result.exit_code, 3) << result.output();
  EXPECT_NE(result.err.find("diverged"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("the model file is written"), std::string::npos) << result.err;
  const double x2 = coefficient(dir / "out" / "sindy_model.txt", "x^2", 0);
  // Second-order differences: relative error dt^2 x''' / (6 x') = dt^2 / (1 - t)^2 <= 2.5e-5.
  std::cout << "coefficient of x^2 measured " << x2 << ", analytic 1, tolerance 1e-3\n";
  EXPECT_NEAR(x2, 1.0, 1e-3);
  EXPECT_NE(test_support::read_file(dir / "out" / "report.md").find("**Simulation failed**"),
            std::string::npos);
}

TEST(IdentifyOptions, TotalVariationIsRefusedWithTheAlternatives) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  write_csv(dir / "h.csv", 50, 0.01, {{"x", [](double t) { return t; }}});
  const CommandResult result = identify(dir, {"--train", (dir / "h.csv").string(), "--states", "x",
                                              "--derivative", "total_variation"});
  EXPECT_EQ(result.exit_code, 2) << result.output();
  EXPECT_NE(result.err.find("total_variation is not offered"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("savitzky_golay"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// x = exp(-s t) cos(w t), delay-embedded twice: exact DMD has the two eigenvalues
// exp((-s +- i w) dt), so the report's continuous eigenvalues are -s +- i w, the frequency
// w / 2 pi and the damping ratio s / sqrt(s^2 + w^2).
TEST(IdentifyOptions, DmdReportsContinuousEigenvalues) {
  const test_support::ScratchDirectory scratch;
  const fs::path& dir = scratch.path();
  const double s = 0.3;
  const double w = 2.0 * M_PI * 0.7;
  write_csv(dir / "mode.csv", 500, 0.02,
            {{"y", [&](double t) { return std::exp(-s * t) * std::cos(w * t); }}});
  const CommandResult result =
      run_slosh({"identify", "--model", "dmd", "--train", (dir / "mode.csv").string(), "--channels",
                 "y", "--delays", "2", "--rank", "2", "-o", (dir / "out").string()});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const std::string report = test_support::read_file(dir / "out" / "report.md");
  const auto row = report.find("i | -");
  ASSERT_NE(row, std::string::npos) << report;
  std::istringstream fields(report.substr(row + 4));
  double real = 0.0;
  char sign = ' ';
  double imaginary = 0.0;
  std::string separator;
  double frequency = 0.0;
  double damping = 0.0;
  // "-0.3 + 4.39822972i | 0.7 | 0.0680 |"
  fields >> real >> sign >> imaginary >> separator >> separator >> frequency >> separator >>
      damping;
  std::cout << "DMD continuous eigenvalue measured " << real << " " << sign << " " << imaginary
            << "i, frequency " << frequency << " Hz, damping ratio " << damping << "; analytic "
            << -s << " +- " << w << "i, " << w / (2.0 * M_PI) << " Hz, " << s / std::hypot(s, w)
            << "; tolerance 1e-6 (the report prints s to 8 digits, the frequency to 6, the damping "
               "ratio to 5)\n";
  EXPECT_NEAR(real, -s, 1e-6 * std::hypot(s, w));
  EXPECT_NEAR(imaginary, w, 1e-6 * w);
  EXPECT_NEAR(frequency, w / (2.0 * M_PI), 1e-6);
  EXPECT_NEAR(damping, s / std::hypot(s, w), 1e-6);
}

} // namespace
} // namespace sloshkit::identify
