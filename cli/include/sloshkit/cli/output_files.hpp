#pragma once
// All-or-nothing output: a command stages every file it writes, and only when all of them have
// been written completely are they renamed into place (rename(2) within one directory is atomic).
// A failure part-way leaves the previous outputs untouched and no temporary files behind; those of
// a process killed while writing are removed by the next one that writes into the directory.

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
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  /// Removes the staged temporaries unless commit() has run.
  ~OutputFiles();

  /// Writes `name` (inside the directory) to a temporary file through `write`; throws
  /// std::runtime_error when the file cannot be created or written.
  void stage(const std::string& name, const std::function<void(std::ostream&)>& write);

  /// Renames every staged file onto its final name.
  void commit();

  const std::filesystem::path& directory() const { return directory_; }
  /// Final paths of the files staged so far, in order.
  std::vector<std::filesystem::path> paths() const;

 private:
  std::filesystem::path directory_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_; ///< temp, final
  bool committed_ = false;
};

/// Removes the temporaries ".<name>.tmp-<pid>" in `directory` whose process no longer exists
/// (left by a run killed while writing); OutputFiles calls it before its first file.
void remove_stale_temporaries(const std::filesystem::path& directory);

/// One file written atomically: OutputFiles with a single stage and commit.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

} // namespace sloshkit::cli
