// `slosh sizing` and `slosh report` end to end on a synthetic case whose slosh torque is a known
// sinusoid: the gyro margin printed must be the closed-form 2 G / (I w sigma_Omega).
#include "ops_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;
using namespace ops_test;
using namespace sloshkit::test_support;

namespace {

constexpr double kPi = 3.14159265358979323846;

void write_synthetic_case(const fs::path& case_dir, double torque, bool with_pads) {
  write_file(case_dir / "case.toml", "[excitation]\naxes = \"x\"\n");
  write_file(case_dir / "reference.toml", "peak_force = 4.75e-2\npeak_torque = 5.77e-3\n"
                                          "peak_pad_pressure_psi = 0.276\n");
  std::ostringstream history;
  history.precision(17);
  history << "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s],gamma_rw_x [N m],"
             "force_s_x [N],force_s_y [N],force_s_z [N],gamma_s_x [N m],gamma_s_y [N m],gamma_s_z "
             "[N m]\n";
  std::ostringstream overlay;
  overlay.precision(17);
  overlay << "time [s],gamma_s_x [N m],gamma_s_y [N m],gamma_s_z [N m]\n";
  std::ostringstream pads;
  pads << "time [s]";
  for (int p = 0; p < 16; ++p) {
    pads << ",pad_" << p << " [Pa]";
  }
  pads << "\n";
  for (int i = 0; i <= 4000; ++i) {
    const double t = 0.005 * i;
    const double s = std::sin(1.885 * t);
    history << t << "," << 0.01 * s << ",0,0," << (t < 6 ? 0.006 : 0.0) << "," << 0.0475 * s
            << ",0,0," << torque * s << ",0,0\n";
    overlay << t << "," << 0.9 * torque * s << ",0,0\n";
    if (i % 20 == 0) {
      pads << t;
      for (int p = 0; p < 16; ++p) {
        pads << "," << 1900.0 * s * std::cos(0.2 * p);
      }
      pads << "\n";
    }
  }
  write_file(case_dir / "out" / "history.csv", history.str());
  write_file(case_dir / "out" / "emm_history.csv", overlay.str());
  if (with_pads) {
    write_file(case_dir / "out" / "pads.csv", pads.str());
  }
}

} // namespace

TEST(ReportSizingCommand, GyroMarginOfSinusoidalTorque) {
  const ScratchDirectory scratch;
  const fs::path case_dir = scratch.path() / "spicesat-x";
  write_synthetic_case(case_dir, 5.77e-3, true);
  const CommandResult result = run_slosh({"sizing", case_dir.string() + "/"}); // trailing slash
  ASSERT_EQ(result.exit_code, 0) << result.output();
  EXPECT_NE(result.output().find("# Sensor sizing: spicesat-x\n"), std::string::npos);
  // peak Omega_s = 2 G / (I w); sigma_Omega = 0.015 deg/s.
  const double expected_ratio = 2.0 * 5.77e-3 / (0.058 * 1.885) / (0.015 * kPi / 180.0);
  const std::string csv = read_file(case_dir / "out" / "sizing.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line); // header
  std::getline(lines, line); // gyro x
  std::vector<std::string> fields;
  std::istringstream row(line);
  for (std::string f; std::getline(row, f, ',');) {
    fields.push_back(f);
  }
  ASSERT_GE(fields.size(), 11u) << line;
  EXPECT_EQ(fields[1], "gyro");
  const double ratio = std::stod(fields[7]);
  std::cout << "gyro x margin ratio: measured " << ratio << ", expected " << expected_ratio
            << ", tolerance " << 1e-3 * expected_ratio << "\n";
  EXPECT_NEAR(ratio, expected_ratio, 1e-3 * expected_ratio);
  EXPECT_NE(result.output().find("sigma_Omega = sqrt(sigma_v^2/dt + sigma_u^2 dt/3)"),
            std::string::npos);
  EXPECT_NE(result.output().find("| pressure pads | all |"), std::string::npos) << result.output();
  EXPECT_NE(result.output().find("liquid suite per experiment | 1.285 MB | 12.85 MB | 10"),
            std::string::npos)
      << result.output();

  // The case's own I_sat replaces the default: twice the inertia, half the rate disturbance.
  write_file(case_dir / "case.toml", "[excitation]\naxes = \"x\"\n[spacecraft]\n"
                                     "inertia = [[0.116, 0, 0], [0, 0.116, 0], [0, 0, 0.116]]\n");
  const CommandResult heavier = run_slosh({"sizing", case_dir.string()});
  ASSERT_EQ(heavier.exit_code, 0) << heavier.output();
  EXPECT_NE(heavier.output().find("I_sat from case.toml"), std::string::npos) << heavier.output();
  const std::string heavier_csv = read_file(case_dir / "out" / "sizing.csv");
  const auto second_line = heavier_csv.find('\n') + 1;
  std::vector<std::string> heavier_fields;
  std::istringstream heavier_row(
      heavier_csv.substr(second_line, heavier_csv.find('\n', second_line) - second_line));
  for (std::string f; std::getline(heavier_row, f, ',');) {
    heavier_fields.push_back(f);
  }
  ASSERT_GE(heavier_fields.size(), 11u);
  EXPECT_NEAR(std::stod(heavier_fields[7]), expected_ratio / 2.0, 1e-3 * expected_ratio);

  write_file(scratch.path() / "sensors.toml", "[gyro]\nsample_rate = 100\n");
  const CommandResult bad = run_slosh(
      {"sizing", case_dir.string(), "--sensors", (scratch.path() / "sensors.toml").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output().find("gyro.sample_rate"), std::string::npos) << bad.output();
  EXPECT_EQ(run_slosh({"sizing", (scratch.path() / "nothing").string()}).exit_code, 2);
}

TEST(ReportHtml, CaseAndBatchPagesAreSelfContained) {
  const ScratchDirectory scratch;
  write_synthetic_case(scratch.path() / "batch" / "spicesat-x", 5.77e-3, true);
  write_synthetic_case(scratch.path() / "batch" / "spicesat-y", 1.44e-3, false);
  // No pads.csv here: the pad peak comes from out/summary.json.
  write_file(scratch.path() / "batch" / "spicesat-y" / "out" / "summary.json",
             "{\"peak_pad_pressure_psi\": 0.054, \"peak_slosh_torque_Nm\": {\"x\": 1.44e-3}}\n");
  const CommandResult sized =
      run_slosh({"sizing", (scratch.path() / "batch" / "spicesat-y").string()});
  ASSERT_EQ(sized.exit_code, 0) << sized.output();
  EXPECT_NE(sized.output().find(
                "| pressure pads | all | peak pad \\|p - p_tare\\| | 0.054 psi | 0.02 psi | 2.7 |"),
            std::string::npos)
      << sized.output();
  const CommandResult result = run_slosh({"report", (scratch.path() / "batch").string()});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const std::string page =
      read_file(scratch.path() / "batch" / "spicesat-x" / "out" / "report.html");
  EXPECT_NE(page.find("<svg"), std::string::npos);
  EXPECT_NE(page.find("Wheel torque"), std::string::npos);
  EXPECT_NE(page.find("Body rates"), std::string::npos);
  EXPECT_NE(page.find("Slosh force F_s"), std::string::npos);
  EXPECT_NE(page.find("CFD (solid) vs out/emm_history.csv (dashed)"), std::string::npos);
  EXPECT_NE(page.find("Pad pressure relative to tare"), std::string::npos);
  EXPECT_NE(page.find("Sensor sizing"), std::string::npos);
  EXPECT_NE(page.find("<i>reference</i>"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos); // nothing external
  const std::string other =
      read_file(scratch.path() / "batch" / "spicesat-y" / "out" / "report.html");
  EXPECT_EQ(other.find("Pad pressure relative to tare"), std::string::npos); // no pads.csv
  const std::string batch = read_file(scratch.path() / "batch" / "batch-report.html");
  EXPECT_NE(batch.find("href=\"spicesat-x/out/report.html\""), std::string::npos);
  EXPECT_NE(batch.find("Sensor sizing over the batch"), std::string::npos);
  std::cout << "measured: case page " << page.size() << " bytes, batch page " << batch.size()
            << " bytes\n";
}
