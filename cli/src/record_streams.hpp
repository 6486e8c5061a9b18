#pragma once
// The per-instant outputs of `slosh run` (history.csv, wall_loads.csv, the sensor files, pads.csv),
// written to their files as the run goes instead of held in memory until it ends, so that a run's
// memory does not grow with its length.
//
// Each file is built in <output>/.partial/<name>: the header when the run starts, then after every
// step the records the simulation took (CoupledSimulation::take_records) appended. A checkpoint
// flushes the files and records each one's mark: rows, bytes and the FNV-1a checksum of those
// bytes. `--restart` cuts each file back to its mark (the rows appended after the checkpoint by a
// run killed later go) and refuses one that is shorter than its mark or whose bytes do not match
// its checksum; when .partial/ holds no matching file (after a finished run, or a later run of the
// case killed early) the published file is copied back into .partial/ if it matches, so a
// checkpoint of a finished run can still be continued (a longer run.duration). At the end the files
// are staged into the output directory with the other outputs (OutputFiles::stage_file) and
// published with them. Without a checkpoint that refers to them, the partial files of a run that
// fails are removed; those of a run killed or stopped after a checkpoint stay for its restart.

#include "case_simulation.hpp"
#include "fnv1a.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sloshkit::cli {

/// Where a streamed file stood at a checkpoint.
struct StreamMark {
  std::string name; ///< relative to the output directory, e.g. "sensors/gyro.csv"
  long rows = 0;    ///< data rows (the header not counted)
  std::uintmax_t bytes = 0;
  std::string checksum; ///< Fnv1a64::hex of the `bytes` first bytes
};

/// The name of the history among the marks (checkpoint_file.cpp checks its row count).
inline constexpr const char* kHistoryFile = "history.csv";
/// The CFD plant's wall-integral loads beside the history's momentum balance
/// (coupling::write_independent_loads_csv_rows).
inline constexpr const char* kIndependentLoadsFile = "wall_loads.csv";

class RecordStreams {
 public:
  /// The files the case's run writes, in `directory`/.partial. Opens nothing yet.
  RecordStreams(std::filesystem::path directory, const CaseSimulation& built);
  RecordStreams(const RecordStreams&) = delete;
  RecordStreams& operator=(const RecordStreams&) = delete;
  /// Removes the partial files unless a checkpoint refers to them (once staged and published,
  /// they have gone with the directory the outputs replaced).
  ~RecordStreams();

  /// A new run: each file created (truncated) with its header.
  void start();
  /// A restart: each file cut back to its mark and checked against it; throws InputError naming
  /// the file when it is missing, shorter than its mark or changed.
  void resume(const std::vector<StreamMark>& marks);
  /// Appends the records; throws std::runtime_error naming the file when it cannot be written.
  void append(const coupling::RunRecords& records);
  /// Flushes every file and returns the marks a checkpoint records.
  std::vector<StreamMark> flush();
  /// Closes the files and stages each under its name in `files`.
  void stage(OutputFiles& files);

 private:
  struct Stream {
    std::string name;
    std::string header;
    /// Formats the rows of `records` that belong to this file.
    std::function<void(std::ostream&, const coupling::RunRecords&)> rows;
    /// How many rows of `records` belong to this file.
    std::function<long(const coupling::RunRecords&)> count;
    std::filesystem::path path;
    std::ofstream file;
    Fnv1a64 checksum;
    StreamMark mark;
  };

  void open(Stream& stream, std::ios::openmode mode);
  void write(Stream& stream, const std::string& bytes);

  std::filesystem::path directory_;
  std::filesystem::path partial_;
  std::vector<std::unique_ptr<Stream>> streams_;
  std::ostringstream buffer_;
  bool referenced_ = false; ///< by a checkpoint: the files outlive this object
};

} // namespace sloshkit::cli
