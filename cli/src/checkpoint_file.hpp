#pragma once
// <output>/checkpoint.txt of `slosh run`: a first line that seals the checkpoint,
//   sloshkit-checkpoint-file case <hash> bytes <n> fnv1a64 <checksum>
// then n bytes: the marks of the streamed record files (record_streams.hpp),
//   records <count>
//   <name> rows <rows> bytes <bytes> fnv1a64 <checksum>     (one line per file)
// and the state of CoupledSimulation::write_checkpoint. <hash> is resolved_case_hash of the
// case (case_schema.hpp), so a restart refuses a checkpoint of another case or of an edited one;
// the checksum covers the n bytes, so an edited or truncated checkpoint is refused too. After
// reading, the restored time and step count must lie inside the run, and the history's mark must
// hold the rows recorded up to that step.

#include "record_streams.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sloshkit::cli {

/// Writes the sealed checkpoint atomically, with the marks of the streamed files.
void write_checkpoint_file(const std::filesystem::path& file, const std::string& case_hash,
                           const coupling::CoupledSimulation& simulation,
                           const std::vector<StreamMark>& marks);

/// Restores `simulation` from a sealed checkpoint and returns the marks of the streamed files;
/// throws InputError naming the file when it is missing, of another case, damaged, or holds a
/// time outside the run.
std::vector<StreamMark> read_checkpoint_file(const std::filesystem::path& file,
                                             const std::string& case_hash,
                                             coupling::CoupledSimulation& simulation);

} // namespace sloshkit::cli
