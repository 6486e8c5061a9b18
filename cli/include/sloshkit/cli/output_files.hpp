#pragma once
// All-or-nothing output: a command stages every file it writes, and only when all of them have
// been written completely are they renamed into place (rename(2) within one directory is atomic).
// A failure part-way leaves the previous outputs untouched and no temporary files behind; those of
// a process killed while writing are removed by the next one that writes into the directory. A
// command's whole output directory can also be replaced at once (the second constructor).

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace sloshkit::cli {

class OutputFiles {
 public:
  /// Files go into `directory`, created (with its parents) when the first file is staged.
  explicit OutputFiles(std::filesystem::path directory);
  /// The whole of `directory` replaced at commit: files (names may hold subdirectories,
  /// "sensors/gyro.csv") are written into a fresh sibling ".<name>.new-<pid>", the entries
  /// `kept` of the old directory (files written during the run, another process's log) are
  /// hard-linked into it, and it is swapped with the old directory in one rename
  /// (renameat2 RENAME_EXCHANGE), which is then removed. The directory never holds files of two
  /// commands, and a failure before the swap leaves the old one as it was.
  OutputFiles(std::filesystem::path directory, std::vector<std::string> kept);
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  /// Removes the staged temporaries unless commit() has run.
  ~OutputFiles();

  /// Writes `name` (inside the directory) to a temporary file through `write`; throws
  /// std::runtime_error when the file cannot be created or written.
  void stage(const std::string& name, const std::function<void(std::ostream&)>& write);

  /// Stages the finished file `source` as `name`: a hard link to it (a copy where linking fails),
  /// so that a file written piece by piece during a run is published with the others.
  void stage_file(const std::string& name, const std::filesystem::path& source);

  /// Renames every staged file onto its final name.
  void commit();

  const std::filesystem::path& directory() const { return directory_; }
  /// Final paths of the files staged so far, in order.
  std::vector<std::filesystem::path> paths() const;

 private:
  /// Registers `name` and returns the temporary path its contents go to.
  std::filesystem::path prepare(const std::string& name);
  void commit_whole_directory();

  std::filesystem::path directory_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_; ///< temp, final
  bool committed_ = false;
  bool whole_ = false;
  std::vector<std::string> kept_;
  std::filesystem::path staging_; ///< whole_: the fresh directory, once the first file is staged
};

/// An exclusive lock on an output directory for as long as the object lives, so that two commands
/// never interleave their files there: flock(2) on "<parent>/.<name>.lock" (beside the directory,
/// so it survives the directory's replacement; the kernel releases it when the process ends, even
/// by kill -9). Throws std::runtime_error when another process holds it.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& directory);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int descriptor_ = -1;
};

/// Removes the temporaries ".<name>.tmp-<pid>" in `directory` whose process no longer exists
/// (left by a run killed while writing); OutputFiles calls it before its first file.
void remove_stale_temporaries(const std::filesystem::path& directory);

/// One file written atomically: OutputFiles with a single stage and commit.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

} // namespace sloshkit::cli
