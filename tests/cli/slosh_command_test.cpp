// The `slosh` binary end to end on case directories generated here: exit status 2 and one clear
// message on stderr for each kind of bad input, and no output written; the generated
// docs/case_files.md matches `slosh schema --markdown`; command-line misuse is exit status 2.

#include "case_test_support.hpp"
#include "support/run_slosh.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace {

using namespace sloshkit::cli::testing;
using sloshkit::test_support::CommandResult;
using sloshkit::test_support::read_file;
using sloshkit::test_support::run_slosh;
namespace fs = std::filesystem;

struct BadCase {
  std::string kind;
  std::string toml; ///< "" : no case.toml at all
  std::string expected;
};

TEST(CliSloshCommand, BadCasesExitWithStatus2AndOneMessageAndWriteNothing) {
  const ScratchDirectory scratch;
  const std::vector<BadCase> cases = {
      {"missing case.toml", "", "case.toml: no such file"},
      {"malformed TOML", edited_case_toml("[grid]", "[grid"), "case.toml:5:6: malformed TOML"},
      {"unknown key", edited_case_toml("cell_size", "cel_size"),
       "unknown key 'grid.cel_size' = 0.003; did you mean 'grid.cell_size'?"},
      {"wrong type", edited_case_toml("fill_ratio = 0.7", "fill_ratio = \"70 %\""),
       "initial.fill_ratio = \"70 %\" has the wrong type; expected a real number, (0, 1), got a "
       "string"},
      {"fill out of range", edited_case_toml("fill_ratio = 0.7", "fill_ratio = 1.0"),
       "initial.fill_ratio = 1.0 is out of range; allowed: (0, 1)"},
      {"negative length", edited_case_toml("diameter = 0.09", "diameter = -0.09"),
       "tank.diameter = -0.09 m is out of range; allowed: > 0 m"},
      {"knuckle not below dish",
       edited_case_toml("diameter = 0.09", "diameter = 0.09\ndish_factor = 0.5\n"
                                           "knuckle_factor = 0.55"),
       "tank.knuckle_factor = 0.55 is not smaller than tank.dish_factor = 0.5"},
      {"head deeper than radius",
       edited_case_toml("diameter = 0.09", "diameter = 0.09\n"
                                           "dish_factor = 0.45"),
       "so the head would be deeper than the tank radius"},
      {"grid too coarse", edited_case_toml("cell_size = 0.003", "cell_size = 0.012"),
       "grid.cell_size = 0.012 m gives 7.5 cells across the tank diameter 0.09 m, too coarse"},
  };
  int index = 0;
  for (const BadCase& bad : cases) {
    const fs::path directory = scratch.path() / ("case" + std::to_string(index++));
    fs::create_directories(directory);
    if (!bad.toml.empty()) {
      std::ofstream(directory / "case.toml") << bad.toml;
    }
    const CommandResult result = run_slosh({"mesh", directory.string()});
    std::printf("%-24s exit %d | %s", bad.kind.c_str(), result.exit_code, result.err.c_str());
    EXPECT_EQ(result.exit_code, 2) << bad.kind;
    EXPECT_EQ(result.err.rfind("slosh: " + directory.string() + "/case.toml", 0), 0u)
        << bad.kind << ": " << result.err;
    EXPECT_NE(result.err.find(bad.expected), std::string::npos) << bad.kind << ": " << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << bad.kind << ": not one line";
    EXPECT_TRUE(result.out.empty()) << bad.kind << ": " << result.out;
    EXPECT_FALSE(fs::exists(directory / "out")) << bad.kind << ": wrote output";
  }
}

TEST(CliSloshCommand, MissingCaseDirectory) {
  const ScratchDirectory scratch;
  const CommandResult result = run_slosh({"mesh", (scratch.path() / "nowhere").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("nowhere: no such case directory"), std::string::npos) << result.err;
}

TEST(CliSloshCommand, AnUnwritableOutputIsStatus3AndWritesNothing) {
  const ScratchDirectory scratch;
  const fs::path directory = write_case(scratch.path(), "coarse",
                                        edited_case_toml("cell_size = 0.003", "cell_size = 0.01"));
  std::ofstream(scratch.path() / "not_a_directory") << "x";
  const CommandResult result = run_slosh({"mesh", directory.string(), "--output",
                                          (scratch.path() / "not_a_directory" / "out").string()});
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("slosh: failed: cannot create the output directory"), std::string::npos)
      << result.err;
  EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(CliSloshCommand, CommandLineMisuseIsStatus2) {
  EXPECT_EQ(run_slosh({"no_such_command"}).exit_code, 2);
  EXPECT_EQ(run_slosh({"mesh"}).exit_code, 2);
  EXPECT_EQ(run_slosh({"--help"}).exit_code, 0);
}

TEST(CliSloshCommand, CheckAcceptsTheShippedCase) {
  const CommandResult result =
      run_slosh({"check", std::string(SLOSHKIT_SOURCE_DIR) + "/cases/spicesat"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("case.toml: ok"), std::string::npos) << result.out;
}

TEST(CliSloshCommand, CaseFilesDocumentationIsGeneratedFromTheSchema) {
  const CommandResult result = run_slosh({"schema", "--markdown"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out, read_file(fs::path(SLOSHKIT_SOURCE_DIR) / "docs" / "case_files.md"))
      << "docs/case_files.md is stale: regenerate it with "
         "`build/bin/slosh schema --markdown > docs/case_files.md`";
}

} // namespace
