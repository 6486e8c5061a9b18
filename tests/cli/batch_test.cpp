// `slosh batch` end to end with a per-case command override standing in for `slosh run`:
// resumption after a kill (finished cases not rerun, identical results), a failing case reported
// while the others finish, input changes detected, the Slurm script (bash -n, a task run locally),
// and sweeps.
#include "ops_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

namespace fs = std::filesystem;
using namespace ops_test;
using namespace sloshkit::test_support;

namespace {

int count_lines(const fs::path& path) {
  const std::string text = read_file(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

std::vector<fs::path> make_cases(const fs::path& root, int count) {
  std::vector<fs::path> cases;
  for (int i = 0; i < count; ++i) {
    cases.push_back(root / ("case-" + std::to_string(i)));
    write_case(cases.back(), 0.002 + 0.001 * i);
  }
  return cases;
}

int count_recorded(const std::vector<fs::path>& cases) {
  int recorded = 0;
  for (const auto& c : cases) {
    recorded += fs::exists(c / "out" / "batch-status.json");
  }
  return recorded;
}

} // namespace

TEST(BatchResume, KilledBatchResumesWithoutRerunningFinishedCases) {
  const ScratchDirectory scratch;
  const auto cases = make_cases(scratch.path() / "cases", 5);
  const fs::path command = write_fake_case_command(scratch.path(), 0.3);
  const std::string override_command = "sh " + command.string() + " {case}";

  // Reference: the same batch run uninterrupted elsewhere.
  const auto reference_cases = make_cases(scratch.path() / "reference", 5);
  const CommandResult reference = run_slosh({"batch", (scratch.path() / "reference").string(), "-j",
                                             "1", "--case-command", override_command});
  ASSERT_EQ(reference.exit_code, 0) << reference.output();

  const pid_t batch = start_slosh({"batch", (scratch.path() / "cases").string(), "-j", "1",
                                   "--threads", "2", "--case-command", override_command},
                                  scratch.path() / "first.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (count_recorded(cases) < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(batch, SIGTERM);
  const int killed_code = wait_exit_code(batch);
  EXPECT_EQ(killed_code, 130) << read_file(scratch.path() / "first.log");
  const int finished_before = count_recorded(cases);
  std::cout << "measured: " << finished_before << " of 5 cases recorded when the batch was killed"
            << " (tolerance: at least 2 and fewer than 5)\n";
  ASSERT_GE(finished_before, 2);
  ASSERT_LT(finished_before, 5);
  std::map<fs::path, fs::file_time_type> finished_times;
  for (const auto& c : cases) {
    if (fs::exists(c / "out" / "batch-status.json")) {
      finished_times[c] = fs::last_write_time(c / "out" / "summary.json");
    }
  }

  const CommandResult rerun = run_slosh({"batch", (scratch.path() / "cases").string(), "-j", "2",
                                         "--threads", "2", "--case-command", override_command});
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output();
  EXPECT_NE(rerun.output().find("complete from an earlier run: skipped"), std::string::npos);
  if (finished_before <= 3) { // an ETA is printed while other cases remain
    EXPECT_NE(rerun.output().find("; batch ETA "), std::string::npos) << rerun.output();
  }
  int reruns = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const int runs = count_lines(cases[i] / "runs.log");
    if (finished_times.count(cases[i]) != 0) {
      EXPECT_EQ(runs, 1) << cases[i] << " ran again";
      EXPECT_EQ(fs::last_write_time(cases[i] / "out" / "summary.json"), finished_times[cases[i]]);
    } else {
      EXPECT_GE(runs, 1);
      reruns += runs;
    }
    EXPECT_EQ(read_file(cases[i] / "out" / "summary.json"),
              read_file(reference_cases[i] / "out" / "summary.json"));
    EXPECT_NE(read_file(cases[i] / "runs.log").find("run 2"), std::string::npos)
        << "OMP_NUM_THREADS not passed to the case";
  }
  std::cout << "measured: finished cases run exactly once after the rerun; " << reruns
            << " runs of the unfinished ones\n";
  // The summaries agree apart from the wall-time column.
  const auto strip_wall_time = [](const std::string& csv) {
    std::string stripped;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
      const auto first = line.find(',', line.find(',') + 1);
      const auto second = line.find(',', first + 1);
      stripped += line.substr(0, first) + line.substr(second) + "\n";
    }
    return stripped;
  };
  EXPECT_EQ(strip_wall_time(read_file(scratch.path() / "cases" / "batch-summary.csv")),
            strip_wall_time(read_file(scratch.path() / "reference" / "batch-summary.csv")));

  // A third run does nothing; changing one input file reruns only that case.
  write_case(cases[3], 0.0042);
  const CommandResult third =
      run_slosh({"batch", (scratch.path() / "cases").string(), "--case-command", override_command});
  ASSERT_EQ(third.exit_code, 0) << third.output();
  EXPECT_NE(third.output().find("4 of 5 cases complete"), std::string::npos) << third.output();
  EXPECT_NE(read_file(cases[3] / "out" / "summary.json").find("0.004032"), std::string::npos);
}

TEST(BatchFailure, FailingCaseIsRecordedAndTheOthersFinish) {
  const ScratchDirectory scratch;
  auto cases = make_cases(scratch.path() / "cases", 4);
  write_case(cases[1], 0.003, true);
  const fs::path command = write_fake_case_command(scratch.path(), 0.05);
  const CommandResult result = run_slosh({"batch", (scratch.path() / "cases").string(), "-j", "2",
                                          "--case-command", "sh " + command.string() + " {case}"});
  EXPECT_EQ(result.exit_code, 3) << result.output();
  const std::string status = read_file(cases[1] / "out" / "batch-status.json");
  EXPECT_NE(status.find("\"state\": \"failed\""), std::string::npos) << status;
  EXPECT_NE(status.find("solver diverged at t = 1.5 s"), std::string::npos) << status;
  for (const std::size_t i : {0u, 2u, 3u}) {
    EXPECT_NE(read_file(cases[i] / "out" / "batch-status.json").find("\"state\": \"ok\""),
              std::string::npos);
  }
  const std::string summary = read_file(scratch.path() / "cases" / "batch-summary.md");
  EXPECT_NE(summary.find("4 cases: 3 ok, 1 failed"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| case-1 | failed |"), std::string::npos) << summary;
  const std::string csv = read_file(scratch.path() / "cases" / "batch-summary.csv");
  EXPECT_NE(csv.find("peak_gamma_s.x"), std::string::npos) << csv;
  // The failed case runs again next time (it is not complete); the others do not.
  const CommandResult again = run_slosh({"batch", (scratch.path() / "cases").string(),
                                         "--case-command", "sh " + command.string() + " {case}"});
  EXPECT_EQ(again.exit_code, 3);
  EXPECT_EQ(count_lines(cases[1] / "runs.log"), 2);
  EXPECT_EQ(count_lines(cases[0] / "runs.log"), 1);
}

TEST(BatchSlurm, ScriptPassesBashNAndRunsATaskLocally) {
  const ScratchDirectory scratch;
  const auto cases = make_cases(scratch.path() / "my cases", 3); // a space in the path on purpose
  const fs::path command = write_fake_case_command(scratch.path(), 0.05);
  const fs::path script = scratch.path() / "batch.slurm";
  const CommandResult emitted =
      run_slosh({"batch", (scratch.path() / "my cases").string(), "--threads", "2", "--emit-slurm",
                 script.string(), "--case-command", "sh '" + command.string() + "' {case}"});
  ASSERT_EQ(emitted.exit_code, 0) << emitted.output();
  const std::string text = read_file(script);
  EXPECT_NE(text.find("#SBATCH --array=0-2"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --cpus-per-task=2"), std::string::npos);
  const CommandResult syntax = run_command({"bash", "-n", script.string()});
  EXPECT_EQ(syntax.exit_code, 0) << syntax.output();
  std::cout << "measured: bash -n exit code " << syntax.exit_code << " (required 0)\n";

  const CommandResult task = run_command({"bash", script.string()}, {"SLURM_ARRAY_TASK_ID=1"});
  ASSERT_EQ(task.exit_code, 0) << task.output();
  EXPECT_FALSE(fs::exists(cases[0] / "out" / "batch-status.json"));
  EXPECT_NE(read_file(cases[1] / "out" / "batch-status.json").find("\"state\": \"ok\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(cases[2] / "out" / "batch-status.json"));
  EXPECT_NE(read_file(cases[1] / "runs.log").find("run 2"), std::string::npos);
  // The task runs the same per-case path as `slosh batch`: run again, it is skipped.
  EXPECT_EQ(run_command({"bash", script.string()}, {"SLURM_ARRAY_TASK_ID=1"}).exit_code, 0);
  EXPECT_EQ(count_lines(cases[1] / "runs.log"), 1);
  EXPECT_EQ(run_command({"bash", script.string()}, {"SLURM_ARRAY_TASK_ID=7"}).exit_code, 2);
  EXPECT_EQ(run_command({"bash", script.string()}).exit_code, 2);

  // The summary step: one case done, two not run.
  const CommandResult summary =
      run_command({"bash", script.string()}, {"SLOSH_BATCH_STEP=summary"});
  EXPECT_EQ(summary.exit_code, 3) << summary.output();
  EXPECT_NE(
      read_file(scratch.path() / "my cases" / "batch-summary.md").find("1 ok, 0 failed, 2 not run"),
      std::string::npos);
}

TEST(BatchSweep, SpicesatPlanAndTrainingSetGrids) {
  const ScratchDirectory scratch;
  write_file(scratch.path() / "base" / "case.toml",
             "[excitation]\naxes = \"x\"\ntorque = 0.006\nt_dur = 6.0\nt_dwell = 10.0\n"
             "[controller]\nkind = \"open_loop\"\n");
  write_file(scratch.path() / "base" / "model.toml", "model = \"four_coefficient\"\n");
  write_file(scratch.path() / "plan.toml",
             "base = \"base\"\noutput = \"plan\"\nrepeats = 3\n"
             "name = \"{excitation.axes}-{controller.kind}-r{repeat}\"\n[parameters]\n"
             "\"excitation.axes\" = [\"x\", \"y\", \"z\", \"xy\", \"xz\", \"yz\", \"xyz\"]\n"
             "\"controller.kind\" = [\"open_loop\", \"pid\"]\n");
  CommandResult result = run_slosh({"sweep", (scratch.path() / "plan.toml").string()});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  int generated = 0;
  for (const auto& entry : fs::directory_iterator(scratch.path() / "plan")) {
    generated += fs::exists(entry.path() / "case.toml") && fs::exists(entry.path() / "model.toml");
  }
  std::cout << "measured: " << generated << " case directories (required 7 x 2 x 3 = 42)\n";
  EXPECT_EQ(generated, 42);
  const std::string xyz = read_file(scratch.path() / "plan" / "xyz-pid-r3" / "case.toml");
  EXPECT_NE(xyz.find("axes = 'xyz'"), std::string::npos) << xyz;
  EXPECT_NE(xyz.find("kind = 'pid'"), std::string::npos) << xyz;
  EXPECT_NE(xyz.find("torque = 0.006"), std::string::npos) << xyz;
  result = run_slosh({"sweep", (scratch.path() / "plan.toml").string()});
  EXPECT_NE(result.output().find("0 new or changed, 42 unchanged"), std::string::npos)
      << result.output();

  write_file(scratch.path() / "train.toml",
             "base = \"base\"\noutput = \"train\"\n[parameters]\n"
             "\"excitation.torque\" = { from = 0.002, to = 0.006, count = 3 }\n"
             "\"excitation.t_dur\" = { from = 5.0, to = 25.0, count = 3 }\n"
             "\"excitation.t_dwell\" = { from = 25.0, to = 40.0, count = 2 }\n");
  result = run_slosh({"sweep", (scratch.path() / "train.toml").string()});
  ASSERT_EQ(result.exit_code, 0) << result.output();
  EXPECT_EQ(
      std::distance(fs::directory_iterator(scratch.path() / "train"), fs::directory_iterator{}),
      18);
  const std::string last =
      read_file(scratch.path() / "train" / "case-017-25-40-0.006" / "case.toml");
  EXPECT_NE(last.find("t_dwell = 40.0"), std::string::npos) << last;
  const auto torque_at = last.find("torque = ");
  ASSERT_NE(torque_at, std::string::npos) << last;
  EXPECT_EQ(std::stod(last.substr(torque_at + 9)), 0.006) << last; // the range end, exactly

  write_file(scratch.path() / "bad.toml",
             "base = \"base\"\n[parameters]\n\"excitation.torque\" = 3\n");
  result = run_slosh({"sweep", (scratch.path() / "bad.toml").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output().find("parameters.excitation.torque"), std::string::npos)
      << result.output();
  write_file(scratch.path() / "typo.toml",
             "base = \"base\"\noutput = \"typo\"\n[parameters]\n\"excitation.torq\" = [1.0]\n");
  result = run_slosh({"sweep", (scratch.path() / "typo.toml").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output().find("not a case.toml parameter"), std::string::npos)
      << result.output();
  EXPECT_FALSE(fs::exists(scratch.path() / "typo")); // nothing written
}
