// Faults a run must survive without losing or corrupting anything, through the slosh binary:
// - kill -9 of `slosh run` at a random instant (fixed seeds), then `--restart`: the history and
//   the sensor samples equal an uninterrupted run's byte for byte;
// - kill -9 of a `slosh batch` and its running case mid-way, then the batch again: the finished
//   case is not rerun and every case's outputs equal an uninterrupted batch's;
// - a full disk (a 200 kB tmpfs, skipped where mounting is not permitted): exit status 3 naming
//   the file and the cause, the previous run's outputs intact.

#include "case_test_support.hpp"
#include "support/run_slosh.hpp"

#include <gtest/gtest.h>

#include <sys/mount.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace sloshkit::cli::testing;
using namespace sloshkit::test_support;
namespace fs = std::filesystem;

/// The outputs a restart or a resumed batch must reproduce exactly (summary.json holds wall times).
const std::vector<std::string> kCompared = {"history.csv", "sensors/gyro.csv",
                                            "sensors/accelerometer.csv"};

/// The SPICEsat EMM-plant case in `directory`, run for `duration_s` with `run_keys` added to [run].
fs::path write_emm_case(const fs::path& directory, const std::string& duration_s,
                        const std::string& run_keys = "") {
  write_file(directory / "case.toml",
             edited_text(read_file(source_path("cases/spicesat-emm-x/case.toml")),
                         {{"duration = 100.0", "duration = " + duration_s + "\n" + run_keys}}));
  write_file(directory / "emm.toml", read_file(source_path("cases/spicesat-emm-x/emm.toml")));
  return directory;
}

/// Waits up to 60 s for `file` to exist.
bool wait_for_file(const fs::path& file) {
  for (int poll = 0; poll < 6000 && !fs::exists(file); ++poll) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return fs::exists(file);
}

/// Names of the temporaries (".tmp-" in the name) anywhere under `directory`.
std::vector<std::string> temporaries(const fs::path& directory) {
  std::vector<std::string> found;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
      found.push_back(entry.path().string());
    }
  }
  return found;
}

/// The pids whose parent is `parent` (from /proc).
std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    // /proc/PID/stat: "pid (comm) state ppid ...", comm may hold spaces: parse after the last ')'.
    const std::string stat = read_file(entry.path() / "stat");
    const std::size_t close = stat.rfind(')');
    int ppid = 0;
    if (close != std::string::npos &&
        std::sscanf(stat.c_str() + close + 1, " %*c %d", &ppid) == 1 && ppid == parent) {
      children.push_back(static_cast<pid_t>(std::stoi(name)));
    }
  }
  return children;
}

// 100 s of EMM plant (1e4 steps, under a second) with a checkpoint every 5 s; each seed kills the
// run with SIGKILL at a drawn instant after its first checkpoint, so the restart starts from
// whichever checkpoint was last completed, and a kill may land while one is being written. The
// instants are stratified (seed k draws uniformly in the k-th third of the first 60 % of the
// uninterrupted run's wall time) so that early, middle and late kills are all exercised and the
// run has not ended before the kill.
TEST(CliFaults, KilledRunRestartsToTheUninterruptedOutputs) {
  const ScratchDirectory scratch;
  const std::string run_keys = "checkpoint_interval = 5.0";
  const fs::path whole = write_emm_case(scratch.path() / "whole", "100.0", run_keys);
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(run_slosh({"run", whole.string(), "--quiet"}).exit_code, 0);
  const double whole_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  for (const unsigned seed : {0u, 1u, 2u}) {
    const fs::path killed =
        write_emm_case(scratch.path() / ("killed" + std::to_string(seed)), "100.0", run_keys);
    std::mt19937 random(seed);
    const double fifth_ms = 0.2 * whole_ms;
    double delay_ms = fifth_ms * (seed + std::uniform_real_distribution<double>(0.0, 1.0)(random));
    // The delay is a fraction of the uninterrupted run's wall time, which the machine's load can
    // change between the two runs: a run that ends before the kill is started again with half the
    // delay (at most four times), so the kill lands mid-run without depending on the load.
    int exit_code = 0;
    for (int attempt = 0; attempt < 4 && exit_code != -SIGKILL; ++attempt, delay_ms *= 0.5) {
      fs::remove_all(killed / "out");
      const pid_t pid =
          start_slosh({"run", killed.string(), "--quiet"}, scratch.path() / "log.txt");
      ASSERT_TRUE(wait_for_file(killed / "out" / "checkpoint.txt"));
      std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(delay_ms)));
      ::kill(pid, SIGKILL);
      exit_code = wait_exit_code(pid);
      std::printf(
          "seed %u: SIGKILL %.0f ms after the first checkpoint (uninterrupted run %.0f ms): "
          "exit %d\n",
          seed, delay_ms, whole_ms, exit_code);
    }
    ASSERT_EQ(exit_code, -SIGKILL)
        << "the run ended before the kill: " << read_file(scratch.path() / "log.txt");
    const CommandResult restarted = run_slosh({"run", killed.string(), "--restart", "--quiet"});
    ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
    for (const std::string& file : kCompared) {
      EXPECT_EQ(read_file(killed / "out" / file), read_file(whole / "out" / file))
          << "seed " << seed << ": " << file;
    }
    EXPECT_EQ(temporaries(killed), std::vector<std::string>{}) << "seed " << seed;
  }
}

// Two EMM cases run one at a time; SIGKILL of the batch and of its running case (stopped first so
// that it starts no other) while the second runs, then the batch again.
TEST(CliFaults, KilledBatchResumesToTheUninterruptedOutputs) {
  const ScratchDirectory scratch;
  const std::vector<std::string> names = {"a", "b"};
  for (const char* batch : {"whole", "killed"}) {
    for (const std::string& name : names) {
      write_emm_case(scratch.path() / batch / name, name == "a" ? "50.0" : "150.0");
    }
  }
  const fs::path whole = scratch.path() / "whole";
  const fs::path killed = scratch.path() / "killed";
  const CommandResult reference = run_slosh({"batch", whole.string(), "-j", "1"});
  ASSERT_EQ(reference.exit_code, 0) << reference.output();

  const pid_t batch = start_slosh({"batch", killed.string(), "-j", "1"}, scratch.path() / "log");
  ASSERT_TRUE(wait_for_file(killed / "a" / "out" / "batch-status.json"));
  ASSERT_TRUE(wait_for_file(killed / "b" / "out"));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(batch, SIGSTOP);
  const std::vector<pid_t> cases = children_of(batch);
  for (const pid_t running : cases) {
    ::kill(-running, SIGKILL); // each case runs in its own process group
  }
  ::kill(batch, SIGKILL);
  ASSERT_EQ(wait_exit_code(batch), -SIGKILL);
  std::printf("killed the batch and %zu running case(s) 200 ms into case b\n", cases.size());
  ASSERT_EQ(cases.size(), 1u) << read_file(scratch.path() / "log");
  EXPECT_FALSE(fs::exists(killed / "b" / "out" / "batch-status.json"));
  const auto a_summary_time = fs::last_write_time(killed / "a" / "out" / "summary.json");

  const CommandResult resumed = run_slosh({"batch", killed.string(), "-j", "1"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output();
  EXPECT_NE(resumed.output().find("complete from an earlier run: skipped"), std::string::npos)
      << resumed.output();
  EXPECT_EQ(fs::last_write_time(killed / "a" / "out" / "summary.json"), a_summary_time);
  for (const std::string& name : names) {
    for (const std::string& file : kCompared) {
      EXPECT_EQ(read_file(killed / name / "out" / file), read_file(whole / name / "out" / file))
          << name << "/out/" << file;
    }
    EXPECT_EQ(temporaries(killed / name), std::vector<std::string>{}) << name;
  }
}

/// A 200 kB tmpfs at `directory` for the life of the object (root with CAP_SYS_ADMIN only).
class SmallFileSystem {
 public:
  explicit SmallFileSystem(const fs::path& directory) : directory_(directory) {
    fs::create_directories(directory);
    mounted_ = ::mount("tmpfs", directory.c_str(), "tmpfs", 0, "size=200k") == 0;
  }
  ~SmallFileSystem() {
    if (mounted_) {
      ::umount(directory_.c_str());
    }
  }
  SmallFileSystem(const SmallFileSystem&) = delete;
  SmallFileSystem& operator=(const SmallFileSystem&) = delete;
  bool mounted() const { return mounted_; }

 private:
  fs::path directory_;
  bool mounted_ = false;
};

// A 0.1 s run fits in 200 kB; the 50 s run after it does not (its 5000 sensor samples alone take
// about 400 kB). The second must end with status 3 and the first run's outputs stay as they were.
TEST(CliFaults, FullDiskEndsWithStatus3AndKeepsThePreviousOutputs) {
  const ScratchDirectory scratch;
  const SmallFileSystem disk(scratch.path() / "disk");
  if (!disk.mounted()) {
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root with CAP_SYS_ADMIN)";
  }
  const fs::path c = write_emm_case(scratch.path() / "disk" / "case", "0.1");
  ASSERT_EQ(run_slosh({"run", c.string(), "--quiet"}).exit_code, 0);
  std::vector<std::pair<fs::path, std::string>> before;
  for (const auto& entry : fs::recursive_directory_iterator(c / "out")) {
    if (entry.is_regular_file()) {
      before.emplace_back(entry.path(), read_file(entry.path()));
    }
  }
  write_emm_case(c, "50.0");
  const CommandResult full = run_slosh({"run", c.string(), "--quiet"});
  std::printf("full disk: exit %d | %s", full.exit_code, full.err.c_str());
  EXPECT_EQ(full.exit_code, 3);
  EXPECT_NE(full.err.find("slosh: failed: cannot write " + (c / "out").string()), std::string::npos)
      << full.err;
  EXPECT_NE(full.err.find(": No space left on device"), std::string::npos) << full.err;
  std::size_t files_after = 0;
  for (const auto& entry : fs::recursive_directory_iterator(c / "out")) {
    files_after += entry.is_regular_file() ? 1 : 0;
  }
  EXPECT_EQ(files_after, before.size());
  for (const auto& [file, text] : before) {
    EXPECT_EQ(read_file(file), text) << file;
  }
  EXPECT_EQ(temporaries(c), std::vector<std::string>{});
  // Nothing of the failed run is left beside out/ either: the case directory holds what it held.
  std::vector<std::string> entries;
  for (const auto& entry : fs::directory_iterator(c)) {
    entries.push_back(entry.path().filename().string());
  }
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{".out.lock", "case.toml", "emm.toml", "out"}));
}

} // namespace
