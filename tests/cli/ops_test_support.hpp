#pragma once
// Fixtures for the end-to-end tests of the ops subcommands (batch, sweep): a fake per-case command
// and case directories. Scratch directories, files and child processes: tests/support/.

#include "support/run_slosh.hpp"
#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include <filesystem>

namespace ops_test {

/// A fake per-case command: appends to <case>/runs.log, fails if case.toml contains "fail = true",
/// prints progress, sleeps `seconds` in steps, and writes out/summary.json computed from
/// case.toml's torque value (so results are deterministic per case).
std::filesystem::path write_fake_case_command(const std::filesystem::path& directory,
                                              double seconds);
/// A case directory with a [excitation] torque.
void write_case(const std::filesystem::path& case_dir, double torque, bool fail = false);

} // namespace ops_test
