// Unit tests of the sensors: gyro noise level (docs/equations.md: Epson M-G364, 0.09 deg/sqrt(h) at
// 100 Hz -> 0.015 deg/s), bias random walk growth, quantisation, determinism, sample timing, and
// the accelerometer's specific force at its mounting point.
#include "sloshkit/coupling/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

using namespace sloshkit::coupling;

namespace {
const double kDeg = 3.14159265358979323846 / 180.0;
}

TEST(Sensors, GyroWhiteNoiseLevel) {
  GyroParams p;
  p.rate = 100.0;
  p.angle_random_walk = 0.09 * kDeg / 60.0; // 0.09 deg/sqrt(h) in rad/sqrt(s)
  Gyro gyro(p);
  const int n = 20000;
  double sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    sum2 += gyro.sample(k * 0.01, Eigen::Vector3d::Zero()).value.squaredNorm();
  }
  const double sigma = std::sqrt(sum2 / (3.0 * n)) / kDeg;
  std::printf("gyro noise at 100 Hz: measured %.5f deg/s, expected 0.015 deg/s, tolerance 2 %%\n",
              sigma);
  EXPECT_NEAR(sigma, 0.015, 0.02 * 0.015);
}

TEST(Sensors, GyroBiasRandomWalk) {
  // With only bias instability the mean error after T grows with variance sigma_u^2 T.
  GyroParams p;
  p.rate = 10.0;
  p.bias_instability = 1e-4;
  double sum2 = 0.0;
  const int runs = 400;
  for (int r = 0; r < runs; ++r) {
    p.seed = 1000 + static_cast<std::uint64_t>(r);
    Gyro gyro(p);
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    for (int k = 0; k <= 1000; ++k) {
      last = gyro.sample(0.1 * k, Eigen::Vector3d::Zero()).value;
    }
    sum2 += last.squaredNorm();
  }
  const double measured = std::sqrt(sum2 / (3.0 * runs));
  const double expected = 1e-4 * std::sqrt(100.0);
  EXPECT_NEAR(measured, expected, 0.1 * expected);
}

TEST(Sensors, DeterministicQuantisedAndTimed) {
  GyroParams p;
  p.rate = 50.0;
  p.angle_random_walk = 1e-4;
  p.quantisation = 1e-4;
  p.seed = 42;
  Gyro a(p);
  Gyro b(p);
  int taken = 0;
  for (int k = 0; k < 100; ++k) { // loop at 100 Hz, sensor at 50 Hz
    const double t = k * 0.01;
    if (a.due(t)) {
      const double va = a.sample(t, Eigen::Vector3d(0.1, 0, 0)).value.x();
      const double vb = b.sample(t, Eigen::Vector3d(0.1, 0, 0)).value.x();
      EXPECT_EQ(va, vb);
      EXPECT_NEAR(std::remainder(va, 1e-4), 0.0, 1e-15);
      ++taken;
    }
  }
  EXPECT_EQ(taken, 50);
  EXPECT_NEAR(a.samples()[1].time, 0.02, 1e-15);
  std::ostringstream csv;
  write_sensor_csv(csv, a.samples(), "omega", "rad/s");
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
            "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]");
}

TEST(Sensors, PadConverterThresholdAndRate) {
  // 12 bit over [0, 1 psi], activation 0.01 psi, 10 Hz: readings are whole codes of
  // LSB = 6894.757 / 4095 Pa, 0 below the threshold or for suction, the top code above full scale.
  PadSensorParams p;
  PadSensor pads(p);
  const double lsb = 6894.757293168 / 4095.0;
  EXPECT_DOUBLE_EQ(pads.lsb(), lsb);
  const std::vector<double> tared = {-50.0, 60.0, 70.0, 1000.0 + 0.4 * lsb, 1e4};
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k; // a 100 Hz loop over 1 s
    if (pads.due(t)) {
      pads.sample(t, tared);
    }
  }
  ASSERT_EQ(pads.samples().size(), 11U); // 0, 0.1, ..., 1.0 s
  EXPECT_NEAR(pads.samples()[3].time, 0.3, 1e-12);
  const std::vector<double>& v = pads.samples().front().values;
  EXPECT_EQ(v[0], 0.0);
  EXPECT_EQ(v[1], 0.0);
  EXPECT_DOUBLE_EQ(v[2], std::round(70.0 / lsb) * lsb);
  EXPECT_DOUBLE_EQ(v[3], std::round((1000.0 + 0.4 * lsb) / lsb) * lsb);
  EXPECT_DOUBLE_EQ(v[4], 4095.0 * lsb);
  EXPECT_THROW(PadSensor(PadSensorParams{"bad", 10.0, 1.0, 0, 0.0, 0.0, 3}), std::invalid_argument);
}

TEST(Sensors, AccelerometerSpecificForce) {
  AccelerometerParams p;
  p.mounting_point = Eigen::Vector3d(0.1, 0.0, 0.0);
  Accelerometer acc(p);
  sloshkit::vof::FrameMotion m;
  m.angular_velocity = Eigen::Vector3d(0.0, 0.0, 2.0);
  m.angular_acceleration = Eigen::Vector3d(0.0, 0.0, 0.5);
  m.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  const Eigen::Vector3d f = acc.sample(0.0, m).value;
  // centripetal -w^2 r along x, tangential w' r along y, and the bench reaction +g along z.
  EXPECT_TRUE(f.isApprox(Eigen::Vector3d(-0.4, 0.05, 9.81), 1e-14));
  EXPECT_THROW(Accelerometer(AccelerometerParams{"bad", 0.0}), std::invalid_argument);
}
