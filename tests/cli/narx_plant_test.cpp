// `slosh run` with plant.kind = "narx" reads the NARX model file `slosh campaign` writes
// (identify's writer makes it here) and puts the model in the loop sample by sample:
//  * with the body rate prescribed, its Gamma_s history is identify's free run of the same model
//    (NarxModel::simulate, which evaluates the recursion over the whole input matrix at once) on
//    the run's recorded Omega, Omega' sequence;
//  * a model file the plant cannot use is exit status 2 with the reason;
//  * a run continued from a checkpoint writes the same history as the uninterrupted one.
#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/narx.hpp"
#include "sloshkit/identify/narx_model_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace sloshkit::test_support;
namespace id = sloshkit::identify;

constexpr double kSampleStep = 0.01; // s, the SPICEsat cases' coupling step

// A two-output model on a subset of the plant's inputs, in an order of its own, with every
// regressor used: two output lags (a damped mode at 1.9 rad/s, damping ratio 0.05, per axis,
// spectral radius exp(-0.05 x 1.9 x 0.01) = 0.99905) and two input lags, so that both windows of
// the plant and the mapping of names to axes are exercised.
id::NarxModel model() {
  id::NarxModel m;
  m.output_names = {"gamma_s_z", "gamma_s_x"};
  m.input_names = {"omega_dot_x", "omega_z", "omega_x", "omega_dot_z"};
  m.output_lags = 2;
  m.input_lags = 2;
  m.input_degree = 2;
  m.regressor_names = id::narx_regressor_names(m.output_names, m.input_names, m.output_lags,
                                               m.input_lags, m.input_degree);
  const auto rows = static_cast<Eigen::Index>(m.regressor_names.size());
  m.coefficients = Eigen::MatrixXd::Zero(rows, 2);
  const double radius = std::exp(-0.05 * 1.9 * kSampleStep);
  const double a1 = 2.0 * radius * std::cos(1.9 * kSampleStep);
  const double a2 = -radius * radius;
  m.coefficients(0, 0) = a1; // gamma_s_z[k-1] -> gamma_s_z
  m.coefficients(1, 1) = a1; // gamma_s_x[k-1] -> gamma_s_x
  m.coefficients(2, 0) = a2;
  m.coefficients(3, 1) = a2;
  m.coefficients(0, 1) = 1e-3; // a weak cross-axis coupling
  for (Eigen::Index j = 4; j < rows; ++j) {
    // Input terms of order 1e-8 N m per unit (a static gain of 1 / (1 - a1 - a2) = 2760 times
    // that, a few 1e-5 N m of Gamma_s for the SPICEsat slew), signs and sizes varying.
    m.coefficients(j, 0) = 1e-8 * std::sin(1.0 + static_cast<double>(j));
    m.coefficients(j, 1) = 1e-8 * std::cos(2.0 * static_cast<double>(j));
  }
  m.spectral_radius = id::narx_spectral_radius(m.coefficients, m.output_lags);
  return m;
}

std::string model_file_text(const id::NarxModel& m, double sample_step = kSampleStep) {
  std::ostringstream out;
  id::write_narx_model_file(out, {m, sample_step});
  return out.str();
}

// The SPICEsat EMM case with the NARX plant: 20 s of its own bang-stop-bang, or of `rate_table`.
fs::path write_case(const fs::path& directory, const std::string& model_text,
                    const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  fs::create_directories(directory);
  std::string toml = read_file(source_path("cases/spicesat-emm-x/case.toml"));
  std::vector<std::pair<std::string, std::string>> all{
      {"kind = \"emm\"\nmodel_file = \"emm.toml\"", "kind = \"narx\"\nmodel_file = \"narx.csv\""},
      {"duration = 100.0", "duration = 20.0"},
      {"start = 30.0", "start = 1.0"}};
  all.insert(all.end(), edits.begin(), edits.end());
  for (const auto& [from, to] : all) {
    const std::size_t at = toml.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    toml.replace(at, from.size(), to);
  }
  write_file(directory / "case.toml", toml);
  write_file(directory / "narx.csv", model_text);
  return directory;
}

Eigen::MatrixXd history_columns(const fs::path& run, const std::vector<std::string>& names) {
  std::ifstream in(run / "out" / "history.csv");
  return id::select_columns(id::read_history_csv(in, "history.csv"), names).values;
}

TEST(CliNarxPlant, PrescribedMotionGivesIdentifysFreeRun) {
  const ScratchDirectory scratch;
  // Rates about x and z (the model's inputs), piecewise linear: Omega' steps at every row.
  const fs::path run = write_case(
      scratch.path() / "run", model_file_text(model()),
      {{"kind = \"bang_stop_bang\"", "kind = \"prescribed_rate\"\ntable_file = \"rate.csv\""}});
  write_file(run / "rate.csv", "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]\n"
                               "0,0,0,0\n1,0,0,0\n4,0.3,0,-0.1\n9,0.3,0,0.2\n13,-0.1,0,0.2\n"
                               "17,0,0,0\n");
  const CommandResult result = run_slosh({"run", run.string(), "--quiet"});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  const id::NarxModel m = model();
  const Eigen::MatrixXd inputs = history_columns(run, m.input_names);
  const Eigen::MatrixXd plant = history_columns(run, m.output_names);
  const Eigen::MatrixXd free_run = m.simulate(inputs);
  const double peak = plant.cwiseAbs().maxCoeff();
  const double error = (plant - free_run).cwiseAbs().maxCoeff();
  // The same floating-point operations on the same doubles (the history's 17 significant digits
  // round-trip a double); 1e-13 of the peak leaves room only for a different contraction of the
  // two evaluation loops by the compiler. A one-sample lag of the inputs moves Gamma_s by about
  // (dt |Omega"| or the jump of Omega') x the input gain: 1.3e-2 of the peak (measured).
  std::printf("slosh run, plant narx, prescribed rate, %td samples: peak |Gamma_s| %.3e N m, "
              "max |plant - identify free run| %.3e N m (%.1e of the peak, bound 1e-13)\n",
              plant.rows(), peak, error, error / peak);
  EXPECT_EQ(plant.rows(), 2001);
  EXPECT_GT(peak, 1e-6);
  EXPECT_LE(error, 1e-13 * peak);
  EXPECT_EQ(history_columns(run, {"gamma_s_y"}).cwiseAbs().maxCoeff(), 0.0); // not modelled
}

TEST(CliNarxPlant, BadModelFileIsStatus2WithTheReason) {
  const ScratchDirectory scratch;
  const std::string good = model_file_text(model());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    std::size_t at = 0;
    while ((at = text.find(from, at)) != std::string::npos) {
      text.replace(at, from.size(), to);
      at += to.size();
    }
    return text;
  };
  std::string not_finite = good; // the first coefficient of gamma_s_x[k-1]
  const std::size_t first = not_finite.find("gamma_s_x[k-1],") + 15;
  not_finite.replace(first, not_finite.find(',', first) - first, "nan");
  id::NarxModel force = model();
  force.output_names[1] = "force_s_x";
  force.regressor_names = id::narx_regressor_names(force.output_names, force.input_names, 2, 2, 2);
  id::NarxModel unstable = model();
  unstable.coefficients(1, 1) = 2.1;
  unstable.spectral_radius = id::narx_spectral_radius(unstable.coefficients, 2);
  const std::vector<std::pair<std::string, std::string>> cases{
      {replaced("omega_z", "omega_w"), "input 'omega_w' is not one the NARX plant supplies"},
      {model_file_text(force), "output 'force_s_x' is not one the NARX plant supplies"},
      {model_file_text(model(), 0.02), "sample step is 0.020000 s but run.dt_max is 0.010000 s"},
      {model_file_text(unstable), "output recursion is unstable"},
      {replaced("# polynomial NARX", "# NARX"), "line 1: expected the structure line"},
      {replaced("input lags 2", "input lags 1"), "where the structure line implies"},
      {good.substr(0, good.size() - 30), "2 fields; expected the regressor and 2 coefficients"},
      {not_finite, "coefficient 'nan' of gamma_s_x[k-1] is not a finite number"},
      {"", "line 1: expected the structure line"}};
  int index = 0;
  for (const auto& [text, message] : cases) {
    const fs::path run = write_case(scratch.path() / std::to_string(index++), text);
    const CommandResult result = run_slosh({"run", run.string(), "--quiet"});
    EXPECT_EQ(result.exit_code, 2) << message << "\n" << result.output();
    EXPECT_NE(result.err.find("narx.csv: "), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
  }
  const fs::path missing = write_case(scratch.path() / "missing", good);
  fs::remove(missing / "narx.csv");
  const CommandResult result = run_slosh({"run", missing.string(), "--quiet"});
  EXPECT_EQ(result.exit_code, 2) << result.output();
  EXPECT_NE(result.err.find("narx.csv"), std::string::npos) << result.err;
}

TEST(CliNarxPlant, RestartFromCheckpointIsExact) {
  const ScratchDirectory scratch;
  // In the loop (the case's open-loop slew), so Omega' comes from the rigid body and the plant's
  // torque acts on it; checkpoints at 7 and 14 s, the restart continues from 14 s.
  const fs::path run =
      write_case(scratch.path() / "run", model_file_text(model()),
                 {{"duration = 20.0", "duration = 20.0\ncheckpoint_interval = 7.0"}});
  const CommandResult first = run_slosh({"run", run.string(), "--quiet"});
  ASSERT_EQ(first.exit_code, 0) << first.output();
  const std::string whole = read_file(run / "out" / "history.csv");
  ASSERT_TRUE(fs::is_regular_file(run / "out" / "checkpoint.txt"));
  const CommandResult restarted = run_slosh({"run", run.string(), "--quiet", "--restart"});
  ASSERT_EQ(restarted.exit_code, 0) << restarted.output();
  const std::string again = read_file(run / "out" / "history.csv");
  const auto differ = std::mismatch(whole.begin(), whole.end(), again.begin(), again.end());
  const std::size_t at = whole.rfind('\n', static_cast<std::size_t>(differ.first - whole.begin()));
  const std::size_t from = at == std::string::npos ? 0 : at + 1;
  EXPECT_TRUE(whole == again) << "first differing history row, uninterrupted:\n"
                              << whole.substr(from, whole.find('\n', from) - from)
                              << "\nrestarted:\n"
                              << again.substr(from, again.find('\n', from) - from);
  EXPECT_GT(history_columns(run, {"gamma_s_x"}).cwiseAbs().maxCoeff(), 1e-6);
}

} // namespace
