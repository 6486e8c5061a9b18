// The sizing numbers from the SPICEsat inputs: gyro noise 0.015 deg/s at 100 Hz, motion data
// 2.9 MB per experiment, the liquid-suite discrepancy with the paper, the campaign total, and the
// slosh signals against the closed-form integral of a sinusoidal slosh torque.
#include "sloshkit/sizing/data_budget.hpp"
#include "sloshkit/sizing/gyro_noise.hpp"
#include "sloshkit/sizing/sizing_checks.hpp"
#include "sloshkit/sizing/slosh_signals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <sstream>

using namespace sloshkit::sizing;

namespace {
constexpr double kDegPerRad = 180.0 / kPi;

void report(const char* what, double measured, double expected, double tolerance) {
  std::cout << what << ": measured " << measured << ", expected " << expected << ", tolerance "
            << tolerance << "\n";
}
} // namespace

TEST(SizingValidation, GyroNoiseOfEpsonAt100HzIs0015DegPerSecond) {
  const SensorSuite suite = spicesat_sensor_suite();
  const double sigma_deg = gyro_rate_noise(suite.gyro) * kDegPerRad;
  report("gyro sigma_Omega [deg/s]", sigma_deg, 0.015, 1e-6);
  EXPECT_NEAR(sigma_deg, 0.015, 1e-6);
  // The bias-instability term is 2.4e-12 (deg/s)^2 at 10 ms: only the random walk matters here.
  // At 1000 s averaging the second term dominates: sqrt(2.25e-9/1000... ) checks its units too.
  const double long_interval = 1000.0;
  const double sigma_long =
      gyro_rate_noise(suite.gyro.angular_random_walk, suite.gyro.rate_random_walk, long_interval) *
      kDegPerRad;
  const double expected_long =
      std::sqrt(0.0015 * 0.0015 / long_interval + 2.7e-5 * 2.7e-5 * long_interval / 3.0);
  report("gyro sigma_Omega at 1000 s [deg/s]", sigma_long, expected_long, 1e-9 * expected_long);
  EXPECT_NEAR(sigma_long, expected_long, 1e-9 * expected_long);
}

TEST(SizingValidation, MotionSuiteIs29MBPerExperiment) {
  const DataBudget budget = data_budget(DataBudgetSpec{});
  report("motion frame [B]", budget.motion_frame_bytes, 58.0, 0.0);
  EXPECT_DOUBLE_EQ(budget.motion_frame_bytes, 58.0);
  report("motion per experiment [MB]", budget.motion_bytes_per_experiment / 1e6, 2.9, 1e-12);
  EXPECT_NEAR(budget.motion_bytes_per_experiment / 1e6, 2.9, 1e-12);
}

TEST(SizingValidation, LiquidSuiteAndCampaignAgainstThePaper) {
  const DataBudgetSpec spec;
  const DataBudget budget = data_budget(spec);
  // 8 x 16 x 2 + 1 = 257 B per frame at 10 Hz for 500 s.
  report("liquid per experiment [MB]", budget.liquid_bytes_per_experiment / 1e6, 1.285, 1e-12);
  EXPECT_NEAR(budget.liquid_bytes_per_experiment / 1e6, 1.285, 1e-12);
  // 229 x (2.9 + 1.285 + 7) + 76 x 104 MB.
  const double expected_campaign = 229.0 * (2.9 + 1.285 + 7.0) + 76.0 * 104.0;
  report("campaign [MB]", budget.campaign_bytes / 1e6, expected_campaign, 1e-9);
  EXPECT_NEAR(budget.campaign_bytes / 1e6, expected_campaign, 1e-9);

  const auto rows = compare_with_paper(spec, PaperDataBudget{});
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_NEAR(rows[0].ratio, 1.0, 1e-12); // motion agrees
  report("paper / computed, liquid", rows[1].ratio, 10.0, 1e-12);
  EXPECT_NEAR(rows[1].ratio, 10.0, 1e-12); // the paper's 12.85 MB is 10x
  EXPECT_NE(rows[1].note.find("100 Hz"), std::string::npos) << rows[1].note;
  // The paper's total is its own per-experiment items summed: 13,113.75 MB -> 13,114 MB.
  EXPECT_NE(rows[4].note.find("13113.8 MB"), std::string::npos) << rows[4].note;
  const DataBudgetSpec at_link{};
  EXPECT_NEAR(budget.downlink_seconds, 8.0 * budget.campaign_bytes / at_link.link_rate, 1e-9);
}

// The same sinusoidal slosh history written in ms, mN m and mN: the signals equal those of the SI
// history to 1e-14 relative (each value passes through 17-digit text twice and one division, a
// few ulp).
TEST(SizingValidation, AHistoryInMilliUnitsGivesTheSiSignals) {
  std::ostringstream si;
  std::ostringstream milli;
  si.precision(17);
  milli.precision(17);
  si << "time [s],gamma_s_x [N m],gamma_s_y [N m],gamma_s_z [N m],force_s_x [N],force_s_y [N],"
        "force_s_z [N]\n";
  milli << "time [ms],gamma_s_x [mN m],gamma_s_y [uN m],gamma_s_z [N m],force_s_x [mN],"
           "force_s_y [N],force_s_z [N]\n";
  for (int i = 0; i <= 4000; ++i) {
    const double t = 1e-3 * i;
    const double torque = 5.77e-3 * std::sin(1.885 * t);
    const double force = 0.0475 * std::sin(1.885 * t);
    si << t << "," << torque << "," << 0.5 * torque << ",0," << force << ",0,0\n";
    milli << 1e3 * t << "," << 1e3 * torque << "," << 0.5e6 * torque << ",0," << 1e3 * force
          << ",0,0\n";
  }
  std::istringstream si_in(si.str());
  std::istringstream milli_in(milli.str());
  const SensorSuite suite = spicesat_sensor_suite();
  const SloshSignals a = slosh_signals(sloshkit::table::read_numeric_csv(si_in, "si.csv"), suite);
  const SloshSignals b =
      slosh_signals(sloshkit::table::read_numeric_csv(milli_in, "milli.csv"), suite);
  EXPECT_NE(b.columns.find("time [ms] -> s (x 0.001), gamma_s_x [mN m] -> N m (x 0.001), "
                           "force_s_x [mN] -> N (x 0.001), gamma_s_y [uN m] -> N m (x 1e-06)"),
            std::string::npos)
      << b.columns;
  ASSERT_EQ(a.time.size(), b.time.size());
  const Eigen::Vector3d peak_a = peak_per_axis(a.rate_disturbance);
  const Eigen::Vector3d peak_b = peak_per_axis(b.rate_disturbance);
  report("peak Omega_s,x milli / SI", peak_b.x() / peak_a.x(), 1.0, 1e-14);
  EXPECT_TRUE(peak_b.isApprox(peak_a, 1e-14)) << peak_b.transpose() << " vs " << peak_a.transpose();
  EXPECT_TRUE(b.peak_torque.isApprox(a.peak_torque, 1e-14));
  EXPECT_TRUE(b.peak_force.isApprox(a.peak_force, 1e-14));
  EXPECT_NEAR(b.time.back(), a.time.back(), 1e-14 * a.time.back());
}

TEST(SizingValidation, RateDisturbanceOfSinusoidalSloshTorque) {
  // Gamma_s,x = G sin(w t): Omega_s,x = G/(I w) (1 - cos w t), peak 2 G/(I w); Omega_s' peak G/I.
  const double torque = 5.77e-3;
  const double frequency = 1.885;
  const double inertia = 0.058;
  std::ostringstream csv;
  csv.precision(17);
  csv << "time [s],gamma_s_x [N m],gamma_s_y [N m],gamma_s_z [N m],f_s_x [N],f_s_y [N],f_s_z [N]\n";
  const double dt = 1e-3;
  const double period = 2.0 * kPi / frequency;
  for (int i = 0; i * dt <= 3.0 * period; ++i) {
    const double t = i * dt;
    csv << t << "," << torque * std::sin(frequency * t) << ",0,0,"
        << 0.0475 * std::sin(frequency * t) << ",0,0\n";
  }
  std::istringstream in(csv.str());
  const sloshkit::table::NumericTable history = sloshkit::table::read_numeric_csv(in, "synthetic");
  SensorSuite suite = spicesat_sensor_suite();
  const SloshSignals signals = slosh_signals(history, suite);
  const Eigen::Vector3d peak_rate = peak_per_axis(signals.rate_disturbance);
  const double expected = 2.0 * torque / (inertia * frequency);
  report("peak Omega_s,x [rad/s]", peak_rate.x(), expected, 1e-5 * expected);
  EXPECT_NEAR(peak_rate.x(), expected, 1e-5 * expected);
  EXPECT_EQ(peak_rate.y(), 0.0);
  // Accelerometer at (0, -0.05, 0): Omega_s' x r_a = (w_x, 0, 0) x (0, -0.05, 0) = (0, 0, -0.05
  // w_x).
  const Eigen::Vector3d peak_tangential = peak_per_axis(signals.tangential_acceleration);
  const double expected_tangential = 0.05 * torque / inertia;
  report("peak tangential z [m/s^2]", peak_tangential.z(), expected_tangential,
         1e-6 * expected_tangential);
  EXPECT_NEAR(peak_tangential.z(), expected_tangential, 1e-6 * expected_tangential);
  const Eigen::Vector3d peak_accel = peak_per_axis(signals.accelerometer_signal);
  EXPECT_NEAR(peak_accel.x(), 0.0475 / suite.spacecraft.mass, 1e-6 * 0.0475 / 7.5);

  const SizingReport sized = size_sensors("synthetic", signals, suite, 0.276 * kPascalPerPsi);
  ASSERT_EQ(sized.checks.size(), 13u);
  const SensorCheck& gyro_x = sized.checks[0];
  EXPECT_EQ(gyro_x.sensor, "gyro");
  EXPECT_NEAR(gyro_x.margin.ratio, expected / gyro_rate_noise(suite.gyro),
              1e-4 * gyro_x.margin.ratio);
  EXPECT_TRUE(gyro_x.margin.pass);
  EXPECT_FALSE(sized.checks[1].margin.pass); // no slosh on y: a zero signal cannot pass ...
  EXPECT_FALSE(sized.checks[1].excited);     // ... and is reported as not applicable
  EXPECT_TRUE(sized.checks[0].excited);
  // The derivative check at T = 0.1 s: sqrt(2) sqrt(sigma_v^2/T + sigma_u^2 T/3) / T.
  const double sigma_v_deg = 0.0015;
  const double window = 0.1;
  const double expected_dot_noise =
      std::sqrt(2.0) *
      std::sqrt(sigma_v_deg * sigma_v_deg / window + 2.7e-5 * 2.7e-5 * window / 3.0) / window;
  const SensorCheck& gyro_dot_x = sized.checks[3];
  EXPECT_EQ(gyro_dot_x.sensor, "gyro (rate derivative)");
  report("gyro derivative noise at T = 0.1 s [deg/s^2]", gyro_dot_x.margin.reference * kDegPerRad,
         expected_dot_noise, 1e-9 * expected_dot_noise);
  EXPECT_NEAR(gyro_dot_x.margin.reference * kDegPerRad, expected_dot_noise,
              1e-9 * expected_dot_noise);
  EXPECT_NEAR(gyro_dot_x.margin.signal, torque / inertia, 1e-6 * torque / inertia);
  const SensorCheck& pads = sized.checks.back();
  EXPECT_NEAR(pads.margin.ratio, 0.276 / 0.02, 1e-12);
  EXPECT_TRUE(pads.margin.pass);
}
