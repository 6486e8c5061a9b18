// Margin and pass/fail logic, the sensors.toml reader (defaults, units, bad input).
#include "sloshkit/sizing/margin.hpp"
#include "sloshkit/sizing/sensor_suite.hpp"
#include "sloshkit/sizing/sizing_checks.hpp"

#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

using namespace sloshkit::sizing;

namespace {
SensorSuite parse(const std::string& text) {
  std::istringstream in(text);
  return read_sensor_suite(in, "sensors.toml");
}

std::string error_of(const std::string& text) {
  return sloshkit::test_support::thrown_message<std::invalid_argument>([&] { parse(text); });
}
} // namespace

TEST(SizingMargin, RatioDecibelsAndPass) {
  const Margin m = make_margin(10.0, 1.0, 3.0);
  EXPECT_DOUBLE_EQ(m.ratio, 10.0);
  EXPECT_DOUBLE_EQ(m.decibels, 20.0);
  EXPECT_TRUE(m.pass);
  const Margin edge = make_margin(3.0, 1.0, 3.0);
  EXPECT_TRUE(edge.pass); // ratio == required passes
  const Margin below = make_margin(2.999, 1.0, 3.0);
  EXPECT_FALSE(below.pass);
  EXPECT_LT(below.decibels, 20.0 * std::log10(3.0));
  const Margin zero = make_margin(0.0, 1.0, 1.0);
  EXPECT_FALSE(zero.pass);
  EXPECT_TRUE(std::isinf(zero.decibels) && zero.decibels < 0.0);
  EXPECT_THROW(make_margin(1.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(make_margin(-1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(make_margin(1.0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(make_margin(NAN, 1.0, 1.0), std::invalid_argument);
}

TEST(SizingSensorSuite, EmptyFileGivesSpicesatDefaults) {
  const SensorSuite parsed = parse("");
  const SensorSuite defaults = spicesat_sensor_suite();
  EXPECT_DOUBLE_EQ(parsed.gyro.angular_random_walk, defaults.gyro.angular_random_walk);
  // 0.09 deg/sqrt(h) = 0.09 * (pi/180) / 60 rad/sqrt(s)
  EXPECT_NEAR(defaults.gyro.angular_random_walk, 0.09 * kPi / 180.0 / 60.0, 1e-18);
  EXPECT_NEAR(defaults.pads.activation_threshold_high, 137.895, 1e-3);
}

TEST(SizingSensorSuite, UnitsConvertAndRoundTrip) {
  const SensorSuite s = parse("[gyro]\nangular_random_walk_deg_per_sqrt_h = 0.18\n"
                              "sample_rate_hz = 200\n[pads]\nactivation_threshold_high_psi = 0.05\n"
                              "[spacecraft]\ninertia_kg_m2 = [0.05, 0.06, 0.07]\nmass_kg = 8\n");
  EXPECT_NEAR(s.gyro.angular_random_walk, 0.18 * kPi / 180.0 / 60.0, 1e-18);
  EXPECT_DOUBLE_EQ(s.gyro.sample_rate, 200.0);
  EXPECT_NEAR(s.pads.activation_threshold_high, 0.05 * kPascalPerPsi, 1e-12);
  EXPECT_DOUBLE_EQ(s.spacecraft.inertia(2, 2), 0.07);
  const SensorSuite again = parse(sensor_suite_toml(s));
  EXPECT_NEAR(again.gyro.angular_random_walk, s.gyro.angular_random_walk, 1e-18);
  EXPECT_NEAR(again.accelerometer.noise_density, s.accelerometer.noise_density, 1e-15);
  EXPECT_TRUE(again.spacecraft.inertia.isApprox(s.spacecraft.inertia));
}

TEST(SizingSensorSuite, BadInputNamesKeyValueAndAllowed) {
  std::string e = error_of("[gyro]\nangular_random_walk = 0.09\n");
  EXPECT_NE(e.find("gyro.angular_random_walk"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  e = error_of("[gyro]\nsample_rate_hz = -5\n");
  EXPECT_NE(e.find("-5"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed range"), std::string::npos) << e;
  e = error_of("[gyro]\nsample_rate_hz = \"fast\"\n");
  EXPECT_NE(e.find("must be a number"), std::string::npos) << e;
  e = error_of("[camera]\nfps = 24\n");
  EXPECT_NE(e.find("allowed sections"), std::string::npos) << e;
  e = error_of("[gyro\n");
  EXPECT_NE(e.find("malformed TOML"), std::string::npos) << e;
  e = error_of("[pads]\nactivation_threshold_low_psi = 0.03\n");
  EXPECT_NE(e.find("must not exceed"), std::string::npos) << e;
  e = error_of("[spacecraft]\ninertia_kg_m2 = [1, 0, 0, 0, -1, 0, 0, 0, 1]\n");
  EXPECT_NE(e.find("positive definite"), std::string::npos) << e;
}

TEST(SizingReport, AllPassIgnoresAxesWithoutSignalButNotWeakOnes) {
  SloshSignals signals;
  signals.time = {0.0, 1.0};
  // Slosh on x only, 1e-3 rad/s^2 -> Omega_s = 1e-3 rad/s after 1 s (trapezoid of a constant).
  signals.angular_acceleration = {Eigen::Vector3d(1e-3, 0, 0), Eigen::Vector3d(1e-3, 0, 0)};
  signals.rate_disturbance = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 0, 0)};
  signals.tangential_acceleration = {Eigen::Vector3d(0, 0, 1e-2), Eigen::Vector3d(0, 0, 1e-2)};
  signals.accelerometer_signal = signals.tangential_acceleration;
  SensorSuite suite = spicesat_sensor_suite();
  suite.accelerometer.noise_density = 1e-6; // a perfect accelerometer
  suite.gyro.derivative_window = 1.0;
  SizingReport report = size_sensors("c", signals, suite, std::nullopt);
  // gyro: 1e-3 rad/s vs 2.6e-4 rad/s = 3.8 >= 3 passes; y, z have no signal.
  EXPECT_TRUE(report.checks[0].margin.pass);
  EXPECT_FALSE(report.checks[1].excited);
  EXPECT_TRUE(report.all_pass());
  for (const SensorCheck& check : report.checks) {
    EXPECT_NE(check.sensor, "pressure pads"); // no pads -> no pad check
  }
  suite.gyro.required_snr = 4.0; // now the excited x axis fails
  report = size_sensors("c", signals, suite, std::nullopt);
  EXPECT_FALSE(report.checks[0].margin.pass);
  EXPECT_FALSE(report.all_pass());
  std::ostringstream markdown;
  write_sizing_markdown(markdown, report);
  EXPECT_NE(markdown.str().find("| gyro | x | peak \\|Omega_s\\| |"), std::string::npos)
      << markdown.str();
  EXPECT_NE(markdown.str().find("n/a (no signal)"), std::string::npos);
  std::ostringstream csv;
  write_sizing_csv(csv, {report});
  EXPECT_NE(csv.str().find(",gyro,x,"), std::string::npos) << csv.str();
  EXPECT_NE(csv.str().find(",fail\n"), std::string::npos) << csv.str();
  EXPECT_NE(csv.str().find(",n/a\n"), std::string::npos) << csv.str();
}
