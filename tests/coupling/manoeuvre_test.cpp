// Unit tests: bang-stop-bang profile, axis sets, torque tables (interpolation, validation, CSV).
#include "sloshkit/coupling/manoeuvre.hpp"
#include "sloshkit/coupling/prescribed_motion.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace sloshkit::coupling;

TEST(Manoeuvre, AxisSets) {
  EXPECT_EQ(parse_axis_set("x"), (AxisSet{true, false, false}));
  EXPECT_EQ(parse_axis_set("yz"), (AxisSet{false, true, true}));
  EXPECT_EQ(parse_axis_set("xyz"), (AxisSet{true, true, true}));
  EXPECT_THROW(parse_axis_set("zy"), std::invalid_argument);
  EXPECT_THROW(parse_axis_set(""), std::invalid_argument);
}

TEST(Manoeuvre, SpicesatBangStopBang) {
  // The SPICEsat reference command: +0.006 N m from 30 s to 36 s, 0 until 46 s, -0.006 N m
  // until 52 s, then 0.
  const BangStopBang b{0.006, 6.0, 10.0, 30.0, parse_axis_set("xz")};
  b.validate();
  EXPECT_EQ(b.at(29.999), Eigen::Vector3d::Zero());
  EXPECT_EQ(b.at(30.0), Eigen::Vector3d(0.006, 0.0, 0.006));
  EXPECT_EQ(b.at(35.999), Eigen::Vector3d(0.006, 0.0, 0.006));
  EXPECT_EQ(b.at(36.0), Eigen::Vector3d::Zero());
  EXPECT_EQ(b.at(46.0), Eigen::Vector3d(-0.006, 0.0, -0.006));
  EXPECT_EQ(b.at(52.0), Eigen::Vector3d::Zero());
  EXPECT_THROW((BangStopBang{0.006, 0.0, 10.0, 30.0, parse_axis_set("x")}.validate()),
               std::invalid_argument);
  EXPECT_THROW((BangStopBang{0.006, 6.0, -1.0, 30.0, parse_axis_set("x")}.validate()),
               std::invalid_argument);
}

TEST(Manoeuvre, BangStopBangRateIsExact) {
  const BangStopBang b{0.006, 6.0, 10.0, 30.0, parse_axis_set("y")};
  const PrescribedRate rate = rate_from_bang_stop_bang(b, Eigen::Vector3d(1.0, 0.058, 1.0), 100.0);
  EXPECT_NEAR(rate.angular_velocity(33.0).y(), 0.006 * 3.0 / 0.058, 1e-15);
  EXPECT_NEAR(rate.angular_velocity(40.0).y(), 0.006 * 6.0 / 0.058, 1e-15);
  EXPECT_NEAR(rate.angular_velocity(60.0).y(), 0.0, 1e-15);
  EXPECT_NEAR(rate.angular_acceleration(30.0, true).y(), 0.006 / 0.058, 1e-14);
  EXPECT_NEAR(rate.angular_acceleration(30.0, false).y(), 0.0, 1e-14);
  EXPECT_NEAR(rate.angular_acceleration(36.0, false).y(), 0.006 / 0.058, 1e-14);
}

TEST(Manoeuvre, TorqueTable) {
  const TorqueTable t({0.0, 1.0, 3.0}, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.002, 0, -0.004),
                                        Eigen::Vector3d(0.004, 0, 0)});
  EXPECT_TRUE(t.at(0.5).isApprox(Eigen::Vector3d(0.001, 0, -0.002)));
  EXPECT_TRUE(t.at(2.0).isApprox(Eigen::Vector3d(0.003, 0, -0.002)));
  EXPECT_EQ(t.at(3.0), Eigen::Vector3d(0.004, 0, 0));
  EXPECT_EQ(t.at(3.5), Eigen::Vector3d::Zero());
  EXPECT_EQ(t.at(-1.0), Eigen::Vector3d::Zero());
  EXPECT_THROW(TorqueTable({0.0, 0.0}, {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
  EXPECT_THROW(TorqueTable({0.0, 1.0}, {Eigen::Vector3d::Zero()}), std::invalid_argument);
}

TEST(Manoeuvre, TorqueTableCsv) {
  const std::string header = "time [s],torque_x [N m],torque_y [N m],torque_z [N m]\n";
  std::istringstream good(header + "# a comment\n0,0,0,0\n2,0.004,-0.002,0\n");
  const TorqueTable t = read_torque_table_csv(good, "t.csv");
  EXPECT_TRUE(t.at(1.0).isApprox(Eigen::Vector3d(0.002, -0.001, 0)));
  std::istringstream decreasing(header + "0,0,0,0\n2,0,0,0\n1,0,0,0\n");
  try {
    read_torque_table_csv(decreasing, "t.csv");
    FAIL() << "decreasing time accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:4: column 'time' must increase"), std::string::npos)
        << e.what();
  }
  std::istringstream garbage(header + "0,0,0,0\n1,0,zero,0\n");
  EXPECT_THROW(read_torque_table_csv(garbage, "t.csv"), std::invalid_argument);
}

// A rate table in deg/s and ms is read in rad/s and s; the same columns given as a torque table
// are refused by name.
TEST(Manoeuvre, VectorTableConvertsUnitsAndChecksTheKind) {
  const std::string text = "time [ms],omega_x [deg/s],omega_y [rad/s],omega_z [deg/s]\n"
                           "0,0,0,0\n500,180,1,-90\n";
  std::istringstream rate(text);
  const VectorTable rows = read_vector_table_csv(rate, "rate.csv", kRateTable);
  ASSERT_EQ(rows.times.size(), 2u);
  EXPECT_EQ(rows.times[1], 0.5);
  // x pi / 180: two roundings of half an ulp each, within 1e-15 relative.
  EXPECT_TRUE(rows.values[1].isApprox(Eigen::Vector3d(M_PI, 1.0, -M_PI / 2.0), 1e-15));
  EXPECT_EQ(rows.columns, "time [ms] -> s (x 0.001), omega_x [deg/s] -> rad/s (x 0.0174533), "
                          "omega_y [rad/s], omega_z [deg/s] -> rad/s (x 0.0174533)");
  std::istringstream as_torque(text);
  EXPECT_THROW(read_vector_table_csv(as_torque, "rate.csv", kTorqueTable), std::invalid_argument);
}
