// OutputFiles: outputs appear all together or not at all, and no temporary is left behind; the
// temporaries of a killed writer are removed by the next one.

#include "case_test_support.hpp"
#include "sloshkit/cli/output_files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace {

using sloshkit::cli::OutputFiles;
using sloshkit::cli::testing::ScratchDirectory;
using sloshkit::test_support::read_file;
namespace fs = std::filesystem;

std::size_t entries(const fs::path& directory) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory)) {
    ++n;
  }
  return n;
}

TEST(CliOutputFiles, CommitPutsEveryFileInPlace) {
  const ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out" / "nested";
  {
    OutputFiles files(out);
    files.stage("a.txt", [](std::ostream& o) { o << "alpha"; });
    files.stage("b.txt", [](std::ostream& o) { o << "beta"; });
    EXPECT_FALSE(fs::exists(out / "a.txt")) << "visible before commit";
    files.commit();
  }
  EXPECT_EQ(read_file(out / "a.txt"), "alpha");
  EXPECT_EQ(read_file(out / "b.txt"), "beta");
  EXPECT_EQ(entries(out), 2u) << "temporaries left behind";
}

TEST(CliOutputFiles, AFailingWriterLeavesThePreviousOutputsUntouched) {
  const ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  fs::create_directories(out);
  std::ofstream(out / "a.txt") << "old";
  EXPECT_THROW(
      {
        OutputFiles files(out);
        files.stage("a.txt", [](std::ostream& o) { o << "new"; });
        files.stage("b.txt", [](std::ostream&) { throw std::runtime_error("solver blew up"); });
        files.commit();
      },
      std::runtime_error);
  EXPECT_EQ(read_file(out / "a.txt"), "old");
  EXPECT_FALSE(fs::exists(out / "b.txt"));
  EXPECT_EQ(entries(out), 1u) << "temporaries left behind";
}

TEST(CliOutputFiles, AnUnwritableDirectoryIsReported) {
  const ScratchDirectory scratch;
  std::ofstream(scratch.path() / "plain_file") << "x";
  OutputFiles files(scratch.path() / "plain_file" / "out");
  EXPECT_THROW(files.stage("a.txt", [](std::ostream& o) { o << "a"; }), std::runtime_error);
}

// A writer killed between its temporary and the rename leaves ".<name>.tmp-<pid>" behind; the
// next OutputFiles in the directory removes it, and keeps the temporaries of live processes (its
// own, another run's) and files that only look alike.
TEST(CliOutputFiles, StaleTemporariesOfEndedProcessesAreRemoved) {
  const ScratchDirectory scratch;
  const pid_t ended = ::fork();
  if (ended == 0) {
    ::_exit(0);
  }
  ::waitpid(ended, nullptr, 0);
  const fs::path dir = scratch.path();
  const std::string stale = ".history.csv.tmp-" + std::to_string(ended);
  const std::string live = ".history.csv.tmp-" + std::to_string(::getppid());
  for (const std::string& name :
       {stale, live, std::string("notes.tmp-1"), std::string(".checkpoint.txt.tmp-x1")}) {
    std::ofstream(dir / name) << "x";
  }
  OutputFiles files(dir);
  files.stage("summary.json", [](std::ostream& out) { out << "{}\n"; });
  files.commit();
  EXPECT_FALSE(fs::exists(dir / stale));
  EXPECT_TRUE(fs::exists(dir / live));
  EXPECT_TRUE(fs::exists(dir / "notes.tmp-1"));
  EXPECT_TRUE(fs::exists(dir / ".checkpoint.txt.tmp-x1"));
  EXPECT_EQ(read_file(dir / "summary.json"), "{}\n");
}

// The whole directory replaced: a stale file of an earlier command disappears, the kept entries
// survive as the same files (hard links: a log another process still appends to stays its file),
// and a failing writer leaves the old directory exactly as it was, with no staging directory.
TEST(CliOutputFiles, WholeDirectoryIsReplacedKeepingOnlyTheKeptEntries) {
  const ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  fs::create_directories(out / "sensors");
  std::ofstream(out / "pads.csv") << "stale";
  std::ofstream(out / "sensors" / "pads.csv") << "stale";
  std::ofstream(out / "history.csv") << "old";
  std::ofstream(out / "checkpoint.txt") << "state";
  std::ofstream log(out / "batch.log");
  {
    OutputFiles failing(out, {"checkpoint.txt", "batch.log"});
    failing.stage("history.csv", [](std::ostream& o) { o << "new"; });
    EXPECT_THROW(
        failing.stage("summary.json", [](std::ostream&) { throw std::runtime_error("disk full"); }),
        std::runtime_error);
  }
  EXPECT_EQ(read_file(out / "history.csv"), "old");
  EXPECT_EQ(entries(scratch.path()), 1u) << "a staging directory was left behind";
  OutputFiles files(out, {"checkpoint.txt", "batch.log", "vtk"});
  files.stage("history.csv", [](std::ostream& o) { o << "new"; });
  files.stage("sensors/gyro.csv", [](std::ostream& o) { o << "gyro"; });
  files.commit();
  log << "appended after the swap";
  log.close();
  EXPECT_EQ(read_file(out / "history.csv"), "new");
  EXPECT_EQ(read_file(out / "sensors" / "gyro.csv"), "gyro");
  EXPECT_FALSE(fs::exists(out / "pads.csv"));
  EXPECT_FALSE(fs::exists(out / "sensors" / "pads.csv"));
  EXPECT_EQ(read_file(out / "checkpoint.txt"), "state");
  EXPECT_EQ(read_file(out / "batch.log"), "appended after the swap");
  EXPECT_EQ(entries(scratch.path()), 1u) << "the old directory was left behind";
}

// A file written piece by piece in the old directory (the streamed history in out/.partial/) is
// published under its name with the staged ones; the partial directory, not kept, goes with the
// old directory; a source that does not exist is a write failure naming the output.
TEST(CliOutputFiles, AFinishedFileIsStagedUnderItsName) {
  const ScratchDirectory scratch;
  const fs::path out = scratch.path() / "out";
  fs::create_directories(out / ".partial" / "sensors");
  std::ofstream(out / ".partial" / "sensors" / "gyro.csv") << "streamed rows";
  {
    OutputFiles missing(out, {});
    EXPECT_THROW(missing.stage_file("history.csv", out / ".partial" / "history.csv"),
                 std::runtime_error);
  }
  OutputFiles files(out, {});
  files.stage("summary.json", [](std::ostream& o) { o << "{}"; });
  files.stage_file("sensors/gyro.csv", out / ".partial" / "sensors" / "gyro.csv");
  files.commit();
  EXPECT_EQ(read_file(out / "sensors" / "gyro.csv"), "streamed rows");
  EXPECT_EQ(read_file(out / "summary.json"), "{}");
  EXPECT_FALSE(fs::exists(out / ".partial"));
  EXPECT_EQ(entries(scratch.path()), 1u) << "the old directory was left behind";
}

} // namespace
