// Atomic output files: write a temporary next to the target, then rename it onto the target. The
// temporaries are named ".<name>.tmp-<pid>"; one whose process has ended (killed while writing)
// is removed by the next OutputFiles that writes into its directory.
#include "sloshkit/cli/output_files.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace sloshkit::cli {

namespace fs = std::filesystem;

void remove_stale_temporaries(const fs::path& directory) {
  std::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    const std::size_t mark = name.rfind(".tmp-");
    if (name.empty() || name[0] != '.' || mark == std::string::npos) {
      continue;
    }
    const std::string digits = name.substr(mark + 5);
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    // kill(pid, 0) fails with ESRCH only when no such process exists; a live process (another
    // run writing into the same directory, or this one) keeps its temporaries.
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

OutputFiles::OutputFiles(fs::path directory) : directory_(std::move(directory)) {}

OutputFiles::~OutputFiles() {
  if (committed_) {
    return;
  }
  for (const auto& [temporary, final_path] : staged_) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  }
}

void OutputFiles::stage(const std::string& name, const std::function<void(std::ostream&)>& write) {
  if (committed_) {
    throw std::logic_error("OutputFiles::stage after commit");
  }
  std::error_code error;
  fs::create_directories(directory_, error);
  if (error) {
    throw std::runtime_error("cannot create the output directory " + directory_.string() + ": " +
                             error.message());
  }
  if (staged_.empty()) {
    remove_stale_temporaries(directory_);
  }
  const fs::path final_path = directory_ / name;
  const fs::path temporary =
      directory_ / ("." + name + ".tmp-" + std::to_string(static_cast<long>(::getpid())));
  staged_.emplace_back(temporary, final_path);
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error("cannot create " + temporary.string() + ": " + std::strerror(errno));
  }
  write(out);
  out.flush();
  if (!out) {
    throw std::runtime_error("cannot write " + final_path.string() + ": " + std::strerror(errno));
  }
  out.close();
  if (out.fail()) {
    throw std::runtime_error("cannot write " + final_path.string() + ": " + std::strerror(errno));
  }
}

void OutputFiles::commit() {
  for (const auto& [temporary, final_path] : staged_) {
    std::error_code error;
    fs::rename(temporary, final_path, error);
    if (error) {
      throw std::runtime_error("cannot rename " + temporary.string() + " to " +
                               final_path.string() + ": " + error.message());
    }
  }
  committed_ = true;
}

std::vector<fs::path> OutputFiles::paths() const {
  std::vector<fs::path> out;
  for (const auto& entry : staged_) {
    out.push_back(entry.second);
  }
  return out;
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  OutputFiles files(path.parent_path().empty() ? fs::path(".") : path.parent_path());
  files.stage(path.filename().string(), write);
  files.commit();
}

} // namespace sloshkit::cli
