// Unit tests: history datasets from CSV, resampling, windows, alignment;
// derivatives (Savitzky-Golay exact on polynomials); scores.
#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/differentiation.hpp"
#include "sloshkit/identify/scoring.hpp"

#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace sloshkit::identify {
namespace {

Dataset parse(const std::string& text) {
  std::istringstream in(text);
  return read_history_csv(in, "test.csv");
}

std::string error_of(const std::string& text) {
  return test_support::thrown_message<std::invalid_argument>([&] { parse(text); });
}

TEST(IdentifyDataset, ReadsNamesUnitsAndValues) {
  const Dataset d = parse("time [s],omega_x [rad/s],gamma_s_x [N m]\n0,1,2\n0.5,3,4\n");
  ASSERT_EQ(d.samples(), 2);
  EXPECT_EQ(d.names[2], "gamma_s_x");
  EXPECT_EQ(d.unit("gamma_s_x"), "N m");
  EXPECT_EQ(d.column("omega_x")(1), 3.0);
  std::ostringstream out;
  write_history_csv(out, d);
  EXPECT_EQ(parse(out.str()).values, d.values);
}

// The reader's own refusals are tested with it (tests/table); here that they reach the caller.
TEST(IdentifyDataset, ErrorsNameTheProblem) {
  EXPECT_EQ(error_of("t [s],x\n0,1\n1\n"), "test.csv:3: 1 fields, the header has 2");
  const Dataset d = parse("t [s],x\n0,1\n");
  try {
    d.column("y");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no column 'y'; available columns: t, x"),
              std::string::npos);
  }
}

TEST(IdentifyDataset, ResampleWindowSplitAlign) {
  const Dataset d = parse("t [s],x [m]\n0,0\n1,10\n2,20\n3,30\n");
  const Dataset fine = resample_uniform(d, "t", 0.5);
  ASSERT_EQ(fine.samples(), 7);
  EXPECT_DOUBLE_EQ(fine.column("x")(3), 15.0);
  const auto [train, test] = split_at_time(d, "t", 2.0);
  EXPECT_EQ(train.samples(), 2);
  EXPECT_EQ(test.samples(), 2);
  EXPECT_EQ(time_window(d, "t", 0.5, 2.5).samples(), 2);
  const Dataset other = parse("t [s],y [N]\n0.5,5\n2.5,25\n");
  const Dataset merged = align({d, other}, "t", 0.5);
  EXPECT_EQ(merged.names.size(), 3U);
  EXPECT_DOUBLE_EQ(merged.column("t")(0), 0.5);
  EXPECT_DOUBLE_EQ(merged.column("y")(2), 15.0);
  EXPECT_THROW(resample(d, "t", Eigen::VectorXd::Constant(1, 5.0)), std::invalid_argument);
}

// A run whose last step was shortened to land on its end time: resampled at the median step, which
// keeps every earlier sample exactly; a uniform history comes back unchanged.
TEST(IdentifyDataset, UniformHistoryResamplesOnlyANonUniformRecord) {
  const Dataset shortened = parse("t [s],x [m]\n0,0\n0.5,5\n1,10\n1.5,15\n1.6,16\n");
  EXPECT_DOUBLE_EQ(median_step(shortened, "t"), 0.5);
  bool resampled = false;
  const Dataset uniform = uniform_history(shortened, "t", &resampled);
  EXPECT_TRUE(resampled);
  ASSERT_EQ(uniform.samples(), 4);
  for (Eigen::Index k = 0; k < 4; ++k) {
    EXPECT_EQ(uniform.column("x")(k), shortened.column("x")(k)) << k;
  }
  const Dataset kept = uniform_history(uniform, "t", &resampled);
  EXPECT_FALSE(resampled);
  EXPECT_EQ(kept.values, uniform.values);
}

TEST(IdentifyDerivatives, SavitzkyGolayIsExactOnCubics) {
  const double dt = 0.1;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(50, 0.0, 4.9);
  const Eigen::VectorXd f = (t.array().cube() - 2.0 * t.array()).matrix();
  const Eigen::VectorXd d = savitzky_golay(f, dt, 4, 3, 1);
  const Eigen::VectorXd exact = (3.0 * t.array().square() - 2.0).matrix();
  const double error = (d - exact).cwiseAbs().maxCoeff();
  std::cout << "Savitzky-Golay derivative of a cubic (ends included): measured " << error
            << ", tolerance 1e-9\n";
  EXPECT_LT(error, 1e-9);
  const Eigen::VectorXd d2 = savitzky_golay(f, dt, 4, 3, 2);
  EXPECT_LT((d2 - 6.0 * t).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(IdentifyScoring, DominantFrequencyAndNrmse) {
  const double dt = 0.01;
  Eigen::VectorXd signal(2000);
  for (Eigen::Index k = 0; k < signal.size(); ++k) {
    signal(k) = std::exp(-0.02 * dt * k) * std::sin(2.0 * M_PI * 0.7312 * dt * k);
  }
  const double f = dominant_frequency(signal, dt);
  std::cout << "dominant frequency of a 0.7312 Hz damped sine: measured " << f
            << " Hz, tolerance 1e-4 Hz\n";
  EXPECT_NEAR(f, 0.7312, 1e-4);
  const PredictionScore s = score_prediction(1.1 * signal, signal, dt);
  EXPECT_NEAR(s.nrmse, 0.1, 1e-12);
  EXPECT_NEAR(s.peak_error, 0.1, 1e-12);
  EXPECT_NEAR(s.frequency_error, 0.0, 1e-9);
}

} // namespace
} // namespace sloshkit::identify
