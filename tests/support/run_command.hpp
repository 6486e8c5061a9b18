#pragma once
// Running a program as a child process (posix_spawnp, no shell): exit status, stdout and stderr.

#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace sloshkit::test_support {

struct CommandResult {
  int exit_code = -1; ///< the exit status, or -N when signal N ended the program
  std::string out;    ///< stdout
  std::string err;    ///< stderr
  /// stdout then stderr, for searches that do not care on which stream a message came.
  std::string output() const { return out + err; }
};

/// Starts `argv` (argv[0] looked up on PATH) with stdout to `stdout_path` and stderr to
/// `stderr_path` (the same path: both into one file, in order); `environment` entries "NAME=value"
/// replace or add to this process's environment. Returns the child's pid.
inline pid_t start_command(const std::vector<std::string>& argv,
                           const std::filesystem::path& stdout_path,
                           const std::filesystem::path& stderr_path,
                           const std::vector<std::string>& environment = {}) {
  if (argv.empty()) {
    throw std::invalid_argument("start_command: empty argv");
  }
  // An entry "NAME=value" of `environment` replaces NAME in this process's environment.
  const auto overridden = [&](const std::string& entry) {
    for (const std::string& extra : environment) {
      const std::size_t name_end = extra.find('=');
      if (name_end == std::string::npos) {
        throw std::invalid_argument("start_command: environment entry '" + extra +
                                    "' is not NAME=value");
      }
      if (entry.compare(0, name_end + 1, extra, 0, name_end + 1) == 0) {
        return true;
      }
    }
    return false;
  };
  std::vector<std::string> env_text;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (!overridden(*entry)) {
      env_text.emplace_back(*entry);
    }
  }
  env_text.insert(env_text.end(), environment.begin(), environment.end());
  std::vector<std::string> arg_text = argv;
  std::vector<char*> args;
  for (std::string& a : arg_text) {
    args.push_back(a.data());
  }
  args.push_back(nullptr);
  std::vector<char*> envp;
  for (std::string& e : env_text) {
    envp.push_back(e.data());
  }
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  if (stderr_path == stdout_path) {
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  } else {
    posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
  }
  pid_t pid = -1;
  const int failed = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) {
    throw std::runtime_error("cannot start " + argv[0]);
  }
  return pid;
}

/// Waits for `pid` to end: its exit status, or -N when signal N ended it.
inline int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// Runs `argv` to completion (see start_command).
inline CommandResult run_command(const std::vector<std::string>& argv,
                                 const std::vector<std::string>& environment = {}) {
  const ScratchDirectory logs;
  CommandResult result;
  result.exit_code = wait_exit_code(
      start_command(argv, logs.path() / "stdout", logs.path() / "stderr", environment));
  result.out = read_file(logs.path() / "stdout");
  result.err = read_file(logs.path() / "stderr");
  return result;
}

} // namespace sloshkit::test_support
