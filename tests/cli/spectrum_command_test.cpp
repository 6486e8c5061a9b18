// `slosh spectrum` end to end on a history CSV in the coupling's column names: the JSON numbers are
// the library's (identify/spectrum.hpp, validated in identify_spectrum_test) for the chosen columns
// and window, the SVG holds one polyline per load column plus the cut-off marker, and bad input
// (non-uniform steps, too few samples, an unknown column) exits with status 2 and a message.
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/spectrum.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace sloshkit {
namespace {

namespace fs = std::filesystem;
using test_support::run_slosh;

constexpr double kPi = 3.14159265358979323846;

// 1001 samples at 0.01 s: force_s_y a 0.3 Hz slosh oscillation with 20 Hz noise, gamma_s_x the
// same at another phase, gamma_s_y round-off (1e-19 N m), force_x (not a slosh load) a ramp.
identify::Dataset synthetic_history(Eigen::Index samples) {
  identify::Dataset h;
  h.names = {"time", "force_x", "force_s_y", "gamma_s_x", "gamma_s_y"};
  h.units = {"s", "N", "N", "N m", "N m"};
  h.values.resize(samples, 5);
  for (Eigen::Index n = 0; n < samples; ++n) {
    const double t = 0.01 * static_cast<double>(n);
    h.values.row(n) << t, 0.1 * t,
        1e-3 * std::sin(2 * kPi * 0.3 * t) + 2e-5 * std::sin(2 * kPi * 20 * t),
        1e-4 * std::cos(2 * kPi * 0.3 * t) + 3e-6 * std::sin(2 * kPi * 20 * t),
        1e-19 * std::sin(2 * kPi * 3 * t);
  }
  return h;
}

void write_history(const fs::path& path, const identify::Dataset& h) {
  std::ofstream out(path);
  identify::write_history_csv(out, h);
}

TEST(SpectrumCommand, PrintsTheLibrarysNumbersAndWritesTheSvg) {
  const test_support::ScratchDirectory scratch;
  const fs::path csv = scratch.path() / "history.csv";
  const identify::Dataset h = synthetic_history(1001);
  write_history(csv, h);

  const auto table = run_slosh({"spectrum", csv.string()});
  ASSERT_EQ(table.exit_code, 0) << table.output();
  EXPECT_NE(table.out.find("force_s_y"), std::string::npos) << table.out;
  EXPECT_EQ(table.out.find("force_x "), std::string::npos) << table.out; // not a slosh load
  // gamma_s_y is 1e-15 of gamma_s_x: no ratio, and not drawn.
  EXPECT_NE(table.out.find("round-off"), std::string::npos) << table.out;
  const std::string svg = test_support::read_file(scratch.path() / "history.spectrum.svg");
  std::size_t polylines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1)) {
    ++polylines;
  }
  EXPECT_EQ(polylines, 4U); // force_s_y + cut-off (N panel), gamma_s_x + cut-off (N m panel)
  EXPECT_EQ(svg.find(">gamma_s_y<"), std::string::npos);
  EXPECT_NE(svg.find(">1e-"), std::string::npos); // decade labels of the logarithmic axis

  const auto json =
      run_slosh({"spectrum", csv.string(), "--json", "--cutoff", "4", "--from", "1", "--to", "9",
                 "--columns", "gamma_s_x", "-o", (scratch.path() / "g.svg").string()});
  ASSERT_EQ(json.exit_code, 0) << json.output();
  const nlohmann::json report = nlohmann::json::parse(json.out);
  ASSERT_EQ(report["columns"].size(), 1U);
  EXPECT_EQ(report["samples"], 801);
  identify::SpectrumOptions options;
  options.cutoff_frequency = 4.0;
  const identify::AmplitudeSpectrum expected =
      identify::amplitude_spectrum(h.values.col(3).segment(100, 801), 0.01, options);
  const nlohmann::json& g = report["columns"][0];
  EXPECT_EQ(g["name"], "gamma_s_x");
  EXPECT_EQ(g["unit"], "N m");
  // Same computation on the same numbers (17 significant digits in the CSV): round-off only.
  EXPECT_NEAR(g["rms_below"].get<double>(), expected.rms_below, 1e-12 * expected.rms_below);
  EXPECT_NEAR(g["rms_above"].get<double>(), expected.rms_above, 1e-9 * expected.rms_above);
  EXPECT_NEAR(g["peaks"][0]["frequency_hz"].get<double>(), expected.peaks[0].frequency, 1e-9);
  EXPECT_TRUE(fs::exists(scratch.path() / "g.svg"));
}

TEST(SpectrumCommand, BadInputExitsWithStatus2) {
  const test_support::ScratchDirectory scratch;
  identify::Dataset h = synthetic_history(101);
  h.values(100, 0) -= 0.004; // a shortened last step
  write_history(scratch.path() / "uneven.csv", h);
  const auto uneven = run_slosh({"spectrum", (scratch.path() / "uneven.csv").string()});
  EXPECT_EQ(uneven.exit_code, 2) << uneven.output();
  EXPECT_NE(uneven.err.find("the time steps are not uniform"), std::string::npos) << uneven.err;
  EXPECT_FALSE(fs::exists(scratch.path() / "uneven.spectrum.svg"));

  write_history(scratch.path() / "short.csv", synthetic_history(12));
  const auto few = run_slosh({"spectrum", (scratch.path() / "short.csv").string()});
  EXPECT_EQ(few.exit_code, 2) << few.output();
  EXPECT_NE(few.err.find("12 samples; at least 16"), std::string::npos) << few.err;

  const auto unknown =
      run_slosh({"spectrum", (scratch.path() / "short.csv").string(), "--columns", "gamma_s_q"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output();
  EXPECT_NE(unknown.err.find("no column 'gamma_s_q'"), std::string::npos) << unknown.err;
}

} // namespace
} // namespace sloshkit
