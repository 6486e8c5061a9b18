// Atomic output files: write a temporary next to the target, then rename it onto the target. The
// temporaries are named ".<name>.tmp-<pid>"; one whose process has ended (killed while writing)
// is removed by the next OutputFiles that writes into its directory.
#include "sloshkit/cli/output_files.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace sloshkit::cli {

namespace fs = std::filesystem;

void remove_stale_temporaries(const fs::path& directory) {
  std::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    std::size_t mark = name.rfind(".tmp-");
    if (mark == std::string::npos) {
      mark = name.rfind(".new-"); // a whole directory being staged
    }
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
      fs::remove_all(it->path(), ignored);
    }
  }
}

OutputLock::OutputLock(const fs::path& directory) {
  const fs::path normal = fs::absolute(directory).lexically_normal();
  const fs::path target = normal.has_filename() ? normal : normal.parent_path();
  std::error_code error;
  fs::create_directories(target.parent_path(), error);
  const fs::path lock = target.parent_path() / ("." + target.filename().string() + ".lock");
  descriptor_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0) {
    throw std::runtime_error("cannot create the lock " + lock.string() + ": " +
                             std::strerror(errno));
  }
  if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    const int reason = errno;
    ::close(descriptor_);
    throw std::runtime_error("the output directory " + target.string() +
                             (reason == EWOULDBLOCK
                                  ? " is in use by another slosh command (lock " + lock.string() +
                                        "); wait for it to finish, or write elsewhere with --output"
                                  : " cannot be locked: " + std::string(std::strerror(reason))));
  }
}

OutputLock::~OutputLock() {
  ::close(descriptor_); // releases the flock
}

namespace {

/// `to` as a tree of hard links to the files of `from` (a copy where linking fails).
void link_tree(const fs::path& from, const fs::path& to) {
  if (fs::is_directory(from)) {
    fs::create_directories(to);
    for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
      link_tree(entry.path(), to / entry.path().filename());
    }
    return;
  }
  std::error_code error;
  fs::create_hard_link(from, to, error);
  if (error) {
    fs::copy_file(from, to);
  }
}

} // namespace

OutputFiles::OutputFiles(fs::path directory) : directory_(std::move(directory)) {}

OutputFiles::OutputFiles(fs::path directory, std::vector<std::string> kept)
    : directory_(fs::absolute(directory).lexically_normal()), whole_(true), kept_(std::move(kept)) {
  if (!directory_.has_filename()) {
    directory_ = directory_.parent_path();
  }
}

OutputFiles::~OutputFiles() {
  if (committed_) {
    return;
  }
  if (whole_) {
    std::error_code ignored;
    if (!staging_.empty()) {
      fs::remove_all(staging_, ignored);
    }
    return;
  }
  for (const auto& [temporary, final_path] : staged_) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  }
}

fs::path OutputFiles::prepare(const std::string& name) {
  if (committed_) {
    throw std::logic_error("OutputFiles::stage after commit");
  }
  std::error_code error;
  if (whole_) {
    if (staging_.empty()) {
      const fs::path parent = directory_.parent_path();
      fs::create_directories(parent, error);
      if (error) {
        throw std::runtime_error("cannot create the output directory " + parent.string() + ": " +
                                 error.message());
      }
      remove_stale_temporaries(parent);
      staging_ = parent / ("." + directory_.filename().string() + ".new-" +
                           std::to_string(static_cast<long>(::getpid())));
      fs::remove_all(staging_, error);
    }
    const fs::path staged = staging_ / name;
    fs::create_directories(staged.parent_path(), error);
    if (error) {
      throw std::runtime_error("cannot create the output directory " +
                               staged.parent_path().string() + ": " + error.message());
    }
    staged_.emplace_back(staged, directory_ / name);
    return staged;
  }
  fs::create_directories(directory_, error);
  if (error) {
    throw std::runtime_error("cannot create the output directory " + directory_.string() + ": " +
                             error.message());
  }
  if (staged_.empty()) {
    remove_stale_temporaries(directory_);
  }
  const fs::path temporary =
      directory_ / ("." + name + ".tmp-" + std::to_string(static_cast<long>(::getpid())));
  staged_.emplace_back(temporary, directory_ / name);
  return temporary;
}

void OutputFiles::stage(const std::string& name, const std::function<void(std::ostream&)>& write) {
  const fs::path temporary = prepare(name);
  const fs::path final_path = directory_ / name;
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

void OutputFiles::stage_file(const std::string& name, const fs::path& source) {
  const fs::path temporary = prepare(name);
  try {
    link_tree(source, temporary);
  } catch (const fs::filesystem_error& e) {
    throw std::runtime_error("cannot write " + (directory_ / name).string() + " from " +
                             source.string() + ": " + e.code().message());
  }
}

void OutputFiles::commit_whole_directory() {
  if (staging_.empty()) {
    committed_ = true;
    return;
  }
  for (const std::string& name : kept_) {
    std::error_code missing;
    if (fs::exists(directory_ / name, missing) && !fs::exists(staging_ / name, missing)) {
      link_tree(directory_ / name, staging_ / name);
    }
  }
  std::error_code exists_error;
  const bool replace = fs::exists(directory_, exists_error);
  int failed = replace ? ::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, directory_.c_str(),
                                     RENAME_EXCHANGE)
                       : ::rename(staging_.c_str(), directory_.c_str());
  if (failed != 0 && replace && (errno == EINVAL || errno == ENOSYS)) {
    // A file system without the exchange (NFS): two renames, the old directory moved aside first;
    // a crash between them leaves it beside the case as .<name>.new-<pid>-old, not lost.
    const fs::path aside = staging_.string() + "-old";
    failed = ::rename(directory_.c_str(), aside.c_str());
    if (failed == 0) {
      failed = ::rename(staging_.c_str(), directory_.c_str());
      const int reason = errno;
      std::error_code ignored;
      fs::rename(aside, failed == 0 ? staging_ : directory_, ignored); // or put the old one back
      errno = reason;
    }
  }
  if (failed != 0) {
    throw std::runtime_error("cannot put " + staging_.string() + " in place of " +
                             directory_.string() + ": " + std::strerror(errno));
  }
  committed_ = true;
  std::error_code ignored;
  fs::remove_all(staging_, ignored); // the old directory, swapped out
}

void OutputFiles::commit() {
  if (whole_) {
    commit_whole_directory();
    return;
  }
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
