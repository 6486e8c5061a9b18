// `slosh run` end to end with the CFD plant on a copy of cases/spicesat-x-coarse (SPICEsat tank,
// 6 mm cells, the start of the +x torque pulse): exit status, history.csv with finite values in
// every column, the liquid volume error below 1e-12 in every row, and a slosh torque about x that
// the pulse has produced.
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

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
using sloshkit::test_support::read_file;
using sloshkit::test_support::run_slosh;
using sloshkit::test_support::ScratchDirectory;
using sloshkit::test_support::source_path;
using sloshkit::test_support::split_csv_row;

} // namespace

TEST(SloshRunCfd, SpicesatCoarseCaseEndToEnd) {
  const ScratchDirectory scratch;
  const fs::path case_dir = scratch.path() / "case";
  fs::create_directories(case_dir);
  fs::copy_file(source_path("cases/spicesat-x-coarse/case.toml"), case_dir / "case.toml");
  {
    // VTK during the run: outputs at 0, 1, 2, 3 s.
    std::ofstream extra(case_dir / "case.toml", std::ios::app);
    extra << "vtk_interval = 1.0\n"; // appended to [output], the file's last table
  }
  const auto result = run_slosh({"run", case_dir.string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const fs::path out = case_dir / "out";
  ASSERT_TRUE(fs::is_regular_file(out / "history.csv"));
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_EQ(summary["plant"], "cfd");
  // The flow steps: 3 s of 10 ms coupling steps, each in one or more sub-steps, one plant pass per
  // step (coupling_iterations = 0); the step lengths add up to the run, each step has one binding
  // limit.
  const nlohmann::json& flow = summary["flow_solver"];
  const long flow_steps = flow["steps"].get<long>();
  EXPECT_GE(flow_steps, 300);
  EXPECT_EQ(flow["computed_steps"].get<long>(), flow_steps);
  EXPECT_NEAR(flow["mean_dt_s"].get<double>() * static_cast<double>(flow_steps), 3.0, 1e-9);
  EXPECT_LE(flow["min_dt_s"].get<double>(), flow["mean_dt_s"].get<double>());
  long bound = 0;
  for (const auto& [limit, count] : flow["steps_bound_by"].items()) {
    bound += count.get<long>();
  }
  EXPECT_EQ(bound, flow_steps);
  EXPECT_GT(flow["seconds_per_computed_step"].get<double>(), 0.0);

  std::ifstream history(out / "history.csv");
  std::string line;
  std::getline(history, line);
  const std::vector<std::string> header = split_csv_row(line);
  std::size_t volume = header.size();
  std::size_t slosh = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "volume_error [-]") {
      volume = i;
    }
    if (header[i] == "gamma_s_x [N m]") {
      slosh = i;
    }
  }
  ASSERT_LT(volume, header.size()) << "no volume_error column";
  ASSERT_LT(slosh, header.size()) << "no gamma_s_x column";
  int rows = 0;
  int non_finite = 0;
  double worst_volume = 0.0;
  double peak_slosh = 0.0;
  while (std::getline(history, line)) {
    const std::vector<std::string> f = split_csv_row(line);
    ASSERT_EQ(f.size(), header.size()) << line;
    for (const std::string& value : f) {
      non_finite += std::isfinite(std::stod(value)) ? 0 : 1;
    }
    worst_volume = std::max(worst_volume, std::abs(std::stod(f[volume])));
    peak_slosh = std::max(peak_slosh, std::abs(std::stod(f[slosh])));
    ++rows;
  }
  std::printf("slosh run spicesat-x-coarse (CFD plant): %d rows, %d non-finite values, peak "
              "|Gamma_s,x| %.4e N m; measured max |volume error| %.3e, tolerance 1e-12\n",
              rows, non_finite, peak_slosh, worst_volume);
  EXPECT_EQ(rows, 301); // 300 step starts at 0.01 s and the final state
  EXPECT_EQ(non_finite, 0);
  EXPECT_LT(worst_volume, 1e-12);
  EXPECT_GT(peak_slosh, 0.0);

  // The wall-integral loads beside the history's momentum balance: the history's load columns at
  // the history's instants, finite. Their values are CfdPlant.IndependentLoadsAreTheWallIntegral
  // Estimate's; how far the two estimates differ is measured, not bounded, here (docs/coupling.md,
  // "The two load estimates in a run").
  std::ifstream wall(out / "wall_loads.csv");
  ASSERT_TRUE(wall) << "no wall_loads.csv";
  std::getline(wall, line);
  const std::vector<std::string> wall_header = split_csv_row(line);
  const std::vector<std::string> expected_header = {
      "time [s]",        "force_x [N]",     "force_y [N]",    "force_z [N]",   "moment_x [N m]",
      "moment_y [N m]",  "moment_z [N m]",  "force_s_x [N]",  "force_s_y [N]", "force_s_z [N]",
      "gamma_s_x [N m]", "gamma_s_y [N m]", "gamma_s_z [N m]"};
  EXPECT_EQ(wall_header, expected_header);
  std::size_t force = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "force_x [N]") {
      force = i;
    }
  }
  ASSERT_LT(force, header.size()) << "no force_x column";
  std::ifstream history_again(out / "history.csv");
  std::getline(history_again, line);
  int wall_rows = 0;
  int wall_non_finite = 0;
  double force_difference = 0.0; // sums of squares over the rows
  double force_squared = 0.0;
  while (std::getline(wall, line)) {
    const std::vector<std::string> w = split_csv_row(line);
    ASSERT_EQ(w.size(), wall_header.size()) << line;
    ASSERT_TRUE(std::getline(history_again, line));
    const std::vector<std::string> h = split_csv_row(line);
    EXPECT_EQ(w[0], h[0]) << "the same instants";
    for (const std::string& value : w) {
      wall_non_finite += std::isfinite(std::stod(value)) ? 0 : 1;
    }
    for (std::size_t a = 0; a < 3; ++a) {
      const double balance = std::stod(h[force + a]);
      force_difference += std::pow(std::stod(w[1 + a]) - balance, 2);
      force_squared += balance * balance;
    }
    ++wall_rows;
  }
  const double force_closure = std::sqrt(force_difference / force_squared);
  std::printf("wall_loads.csv: %d rows, %d non-finite values; measured RMS |F_wall - F_balance| / "
              "RMS |F_balance| %.3e\n",
              wall_rows, wall_non_finite, force_closure);
  EXPECT_EQ(wall_rows, 301);
  EXPECT_EQ(wall_non_finite, 0);

  // Pads: out/pads.csv has time + 128 pad columns per history row; its largest |value| is the
  // summary's peak; the 12-bit sensor readings are whole codes, 0 below the activation threshold.
  std::ifstream pads(out / "pads.csv");
  ASSERT_TRUE(pads) << "no pads.csv";
  std::getline(pads, line);
  const std::vector<std::string> pad_header = split_csv_row(line);
  ASSERT_EQ(pad_header.size(), 129U);
  EXPECT_EQ(pad_header[1], "pad_0_0 [Pa]");
  EXPECT_EQ(pad_header[128], "pad_7_15 [Pa]");
  int pad_rows = 0;
  double pad_peak = 0.0;
  while (std::getline(pads, line)) {
    const std::vector<std::string> f = split_csv_row(line);
    ASSERT_EQ(f.size(), pad_header.size());
    for (std::size_t i = 1; i < f.size(); ++i) {
      pad_peak = std::max(pad_peak, std::abs(std::stod(f[i])));
    }
    ++pad_rows;
  }
  EXPECT_EQ(pad_rows, 301);
  const double summary_peak = summary["pad_pressure"]["peak_Pa"].get<double>();
  std::printf("pads: peak |p - tare| %.4e Pa in pads.csv, %.4e Pa (%.4e psi) in summary.json; "
              "measured relative difference %.3e, tolerance 1e-12\n",
              pad_peak, summary_peak, summary["pad_pressure"]["peak_psi"].get<double>(),
              std::abs(pad_peak - summary_peak) / summary_peak);
  EXPECT_GT(summary_peak, 0.0);
  EXPECT_LE(std::abs(pad_peak - summary_peak), 1e-12 * summary_peak);
  std::ifstream readings(out / "sensors" / "pads.csv");
  ASSERT_TRUE(readings) << "no sensors/pads.csv";
  std::getline(readings, line);
  const double lsb = 6894.757293168 / 4095.0; // 1 psi full scale, 12 bit (the case defaults)
  const double threshold = 68.94757293168;
  double worst_code = 0.0;
  int below_threshold = 0;
  int sensor_rows = 0;
  while (std::getline(readings, line)) {
    const std::vector<std::string> f = split_csv_row(line);
    for (std::size_t i = 1; i < f.size(); ++i) {
      const double v = std::stod(f[i]);
      worst_code = std::max(worst_code, std::abs(v / lsb - std::round(v / lsb)));
      below_threshold += (v > 0.0 && v < threshold) ? 1 : 0;
    }
    ++sensor_rows;
  }
  EXPECT_EQ(sensor_rows, 31); // 10 Hz over 3 s plus the final sample
  EXPECT_LT(worst_code, 1e-9);
  EXPECT_EQ(below_threshold, 0);

  for (int n = 0; n < 4; ++n) {
    EXPECT_TRUE(fs::is_regular_file(out / "vtk" / ("fields_" + std::to_string(n) + ".vti"))) << n;
    EXPECT_TRUE(fs::is_regular_file(out / "vtk" / ("interface_" + std::to_string(n) + ".vtp")))
        << n;
  }
  EXPECT_FALSE(fs::exists(out / "vtk" / "fields_4.vti"));
  EXPECT_NE(read_file(out / "vtk" / "fields.pvd").find("fields_3.vti"), std::string::npos);
}
