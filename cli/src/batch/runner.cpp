// Batch runner: a scheduler loop over child processes (see runner.hpp).
//   loop: start cases while fewer than `jobs` run -> waitpid(WNOHANG) -> record finished cases
//         -> redraw the progress line; stop children on SIGINT/SIGTERM.
// ETA = (pending cases x mean wall time of the cases finished so far + remaining time of the
// running ones) / jobs; a running case's remaining time comes from the last "NN%" its log printed.
#include "batch/runner.hpp"

#include "batch/case_inputs.hpp"
#include "stop_signals.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <optional>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace sloshkit::cli::batch {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

std::string format_duration(double seconds) {
  const long total = static_cast<long>(seconds + 0.5);
  char text[32];
  if (total >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60,
                  total % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  }
  return text;
}

/// The tail of a log: the last non-empty line, and the last percentage printed.
struct LogTail {
  std::string last_line;
  std::optional<double> percent;
};

LogTail read_log_tail(const fs::path& log) {
  LogTail tail;
  std::ifstream in(log, std::ios::binary);
  if (!in) {
    return tail;
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff start = std::max<std::streamoff>(0, size - 4096);
  in.seekg(start);
  std::string text(static_cast<std::size_t>(size - start), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  std::replace(text.begin(), text.end(), '\r', '\n');
  std::size_t end = text.find_last_not_of(" \t\n");
  if (end != std::string::npos) {
    const std::size_t begin = text.rfind('\n', end);
    tail.last_line = text.substr(begin == std::string::npos ? 0 : begin + 1,
                                 end - (begin == std::string::npos ? 0 : begin + 1) + 1);
    if (tail.last_line.size() > 300) {
      tail.last_line = tail.last_line.substr(0, 300) + "...";
    }
  }
  for (std::size_t percent = text.rfind('%'); percent != std::string::npos && percent > 0;
       percent = text.rfind('%', percent - 1)) {
    std::size_t digits = percent;
    while (digits > 0 && (std::isdigit(static_cast<unsigned char>(text[digits - 1])) ||
                          text[digits - 1] == '.')) {
      --digits;
    }
    if (digits < percent) {
      const double value = std::atof(text.substr(digits, percent - digits).c_str());
      if (value >= 0.0 && value <= 100.0) {
        tail.percent = value;
        break;
      }
    }
  }
  return tail;
}

struct Running {
  std::size_t index;
  pid_t pid;
  Clock::time_point start;
  std::string input_hash;
};

pid_t spawn_case(const fs::path& case_dir, const BatchOptions& options) {
  fs::create_directories(case_dir / "out");
  std::vector<std::string> arguments;
  if (options.command_template.empty()) {
    arguments = {fs::read_symlink("/proc/self/exe").string(), "run", case_dir.string()};
  } else {
    std::string command = options.command_template;
    const std::string quoted = shell_quote(case_dir.string());
    for (std::size_t at = command.find("{case}"); at != std::string::npos;
         at = command.find("{case}", at + quoted.size())) {
      command.replace(at, 6, quoted);
    }
    arguments = {"/bin/sh", "-c", command};
  }
  std::vector<std::string> environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text(*entry);
    if (text.rfind("OMP_NUM_THREADS=", 0) != 0 && text.rfind("SLOSH_CASE_DIR=", 0) != 0) {
      environment.push_back(text);
    }
  }
  environment.push_back("OMP_NUM_THREADS=" + std::to_string(options.threads_per_case));
  environment.push_back("SLOSH_CASE_DIR=" + case_dir.string());

  std::vector<char*> argv;
  for (std::string& a : arguments) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (std::string& e : environment) {
    envp.push_back(e.data());
  }
  envp.push_back(nullptr);

  const std::string log = (case_dir / "out" / kLogFile).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  // Own process group, so a stop request reaches the case's whole process tree.
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    throw std::runtime_error("cannot start " + std::string(argv[0]) + ": " + std::strerror(error));
  }
  return pid;
}

} // namespace

int BatchResult::failed() const {
  return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(), [](const CaseOutcome& o) {
    return !o.interrupted && o.status.state == "failed";
  }));
}

std::string case_name(const fs::path& case_dir) {
  return case_dir.filename().string();
}

std::string effective_version(const BatchOptions& options) {
  return options.command_template.empty()
             ? options.program_version
             : options.program_version + " | command: " + options.command_template;
}

BatchResult run_batch(const std::vector<fs::path>& cases, const BatchOptions& options) {
  const Clock::time_point batch_start = Clock::now();
  const std::string version = effective_version(options);
  const int jobs = std::max(1, options.jobs);
  BatchResult result;
  result.outcomes.resize(cases.size());

  const StopSignals stop_signals;

  std::vector<std::size_t> pending;
  int done = 0;
  int skipped = 0;
  int failed = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CaseOutcome& outcome = result.outcomes[i];
    outcome.case_dir = cases[i];
    const std::string hash = hash_case_inputs(cases[i]);
    const std::optional<CaseStatus> previous = read_case_status(cases[i]);
    if (!options.force && previous && is_complete(*previous, cases[i], hash, version)) {
      outcome.status = *previous;
      outcome.skipped = true;
      ++skipped;
      ++done;
    } else {
      pending.push_back(i);
    }
  }
  std::reverse(pending.begin(), pending.end()); // pop_back takes them in order

  std::vector<Running> running;
  std::vector<double> run_times;
  const auto print_event = [&](const std::string& text) {
    if (options.progress != nullptr) {
      *options.progress << (options.progress_redraw ? "\r\033[K" : "") << text << "\n";
    }
  };
  // The batch ETA and the running cases' state, shared by the redrawn bar and the event lines.
  struct Estimate {
    std::string eta = "?";
    std::string running;
  };
  const auto estimate = [&]() {
    Estimate e;
    double mean = 0.0;
    for (const double t : run_times) {
      mean += t / static_cast<double>(run_times.size());
    }
    double remaining = 0.0;
    bool eta_known = !run_times.empty();
    for (const Running& r : running) {
      const double elapsed = seconds_since(r.start);
      const LogTail tail = read_log_tail(cases[r.index] / "out" / kLogFile);
      double left = std::max(0.0, mean - elapsed);
      e.running += " " + case_name(cases[r.index]) + " " + format_duration(elapsed);
      if (tail.percent && *tail.percent > 0.0) {
        left = elapsed * (100.0 - *tail.percent) / *tail.percent;
        eta_known = true;
        char text[48];
        std::snprintf(text, sizeof text, " %.0f%% eta %s", *tail.percent,
                      format_duration(left).c_str());
        e.running += text;
      }
      remaining += left;
    }
    if (eta_known) {
      e.eta = format_duration((remaining + mean * static_cast<double>(pending.size())) / jobs);
    }
    return e;
  };
  Clock::time_point last_draw = Clock::now() - std::chrono::seconds(10);
  const auto draw_progress = [&](bool force_draw) {
    if (options.progress == nullptr || !options.progress_redraw ||
        (!force_draw && seconds_since(last_draw) < 0.5)) {
      return;
    }
    last_draw = Clock::now();
    const Estimate e = estimate();
    const int total = static_cast<int>(cases.size());
    const int width = 24;
    const int filled = total > 0 ? done * width / total : width;
    std::string bar = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                      std::string(static_cast<std::size_t>(width - filled), '.') + "]";
    *options.progress << "\r\033[K" << bar << " " << done << "/" << total << " (" << failed
                      << " failed, " << skipped << " skipped) elapsed "
                      << format_duration(seconds_since(batch_start)) << " ETA " << e.eta << " |"
                      << e.running << std::flush;
  };

  if (skipped > 0) {
    print_event(std::to_string(skipped) + " of " + std::to_string(cases.size()) +
                " cases complete from an earlier run: skipped");
  }
  while ((!pending.empty() || !running.empty())) {
    while (!StopSignals::requested() && !pending.empty() &&
           static_cast<int>(running.size()) < jobs) {
      const std::size_t index = pending.back();
      pending.pop_back();
      fs::remove(status_path(cases[index])); // an interrupted rerun must not look complete
      Running r{index, -1, Clock::now(), hash_case_inputs(cases[index])};
      try {
        r.pid = spawn_case(cases[index], options);
      } catch (const std::exception& error) {
        CaseOutcome& outcome = result.outcomes[index];
        outcome.status = {
            "failed", error.what(), 127, r.input_hash, version, 0.0, options.threads_per_case, {}};
        write_case_status(cases[index], outcome.status);
        outcome.ran = true;
        ++failed;
        ++done;
        continue;
      }
      running.push_back(r);
      if (!options.progress_redraw) {
        print_event("start " + case_name(cases[index]));
      }
    }
    if (StopSignals::requested()) {
      for (const Running& r : running) {
        ::kill(-r.pid, SIGTERM);
      }
      for (const Running& r : running) {
        int status = 0;
        while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
        }
        result.outcomes[r.index].interrupted = true;
      }
      for (const std::size_t index : pending) {
        result.outcomes[index].interrupted = true;
      }
      running.clear();
      pending.clear();
      result.interrupted = true;
      print_event("batch interrupted: unfinished cases are not recorded and run next time");
      break;
    }
    int wait_status = 0;
    const pid_t finished = ::waitpid(-1, &wait_status, WNOHANG);
    if (finished <= 0) {
      draw_progress(false);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    const auto it = std::find_if(running.begin(), running.end(),
                                 [finished](const Running& r) { return r.pid == finished; });
    if (it == running.end()) {
      continue; // not one of ours
    }
    const Running r = *it;
    running.erase(it);
    CaseOutcome& outcome = result.outcomes[r.index];
    CaseStatus& status = outcome.status;
    status.input_hash = r.input_hash;
    status.program_version = version;
    status.wall_seconds = seconds_since(r.start);
    status.threads = options.threads_per_case;
    const fs::path& case_dir = cases[r.index];
    if (WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
      status.state = "ok";
      status.exit_code = 0;
      status.outputs = list_outputs(case_dir);
      run_times.push_back(status.wall_seconds);
    } else {
      status.state = "failed";
      const LogTail tail = read_log_tail(case_dir / "out" / kLogFile);
      if (WIFEXITED(wait_status)) {
        status.exit_code = WEXITSTATUS(wait_status);
        status.message = "exit code " + std::to_string(status.exit_code);
      } else {
        status.exit_code = -WTERMSIG(wait_status);
        status.message = "killed by signal " + std::to_string(WTERMSIG(wait_status));
      }
      if (!tail.last_line.empty()) {
        status.message += ": " + tail.last_line;
      }
      ++failed;
    }
    write_case_status(case_dir, status);
    outcome.ran = true;
    ++done;
    char line[256];
    std::snprintf(line, sizeof line, "[%d/%zu] %-6s %s (%.1f s)", done, cases.size(),
                  status.state.c_str(), case_name(case_dir).c_str(), status.wall_seconds);
    print_event(line + (status.state == "failed" ? " " + status.message : std::string()) +
                (options.progress_redraw || (pending.empty() && running.empty())
                     ? std::string()
                     : "; batch ETA " + estimate().eta));
    draw_progress(true);
  }
  if (options.progress != nullptr && options.progress_redraw) {
    *options.progress << "\n";
  }
  result.wall_seconds = seconds_since(batch_start);
  return result;
}

} // namespace sloshkit::cli::batch
