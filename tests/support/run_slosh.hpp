#pragma once
// Running the `slosh` binary of this build (sloshkit_add_test(... RUNS_SLOSH) defines SLOSH_BINARY
// and SLOSHKIT_SOURCE_DIR and builds slosh first).

#include "support/run_command.hpp"

#ifndef SLOSH_BINARY
#error "support/run_slosh.hpp needs SLOSH_BINARY: register the test with RUNS_SLOSH"
#endif

namespace sloshkit::test_support {

/// Runs `slosh arguments...` to completion.
inline CommandResult run_slosh(const std::vector<std::string>& arguments,
                               const std::vector<std::string>& environment = {}) {
  std::vector<std::string> argv = {SLOSH_BINARY};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return run_command(argv, environment);
}

/// Starts `slosh arguments...` in the background, stdout and stderr to `log`.
inline pid_t start_slosh(const std::vector<std::string>& arguments,
                         const std::filesystem::path& log) {
  std::vector<std::string> argv = {SLOSH_BINARY};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return start_command(argv, log, log);
}

/// A directory of the source tree (cases/..., docs/...).
inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(SLOSHKIT_SOURCE_DIR) / relative;
}

} // namespace sloshkit::test_support
