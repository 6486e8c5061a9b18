// The sealed checkpoint file of `slosh run` (see checkpoint_file.hpp).
#include "checkpoint_file.hpp"

#include "fnv1a.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/output_files.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSeal = "sloshkit-checkpoint-file";

std::string checksum(const std::string& bytes) {
  Fnv1a64 hash;
  hash.add(bytes);
  return hash.hex();
}

[[noreturn]] void refuse(const fs::path& file, const std::string& why) {
  throw InputError(file.string() + ": " + why);
}

/// The restored time must be one of the run's step instants before its end, and the history
/// (its streamed rows and those the simulation holds) must hold the rows recorded up to it.
void check_restored_time(const fs::path& file, const coupling::CoupledSimulation& simulation,
                         const std::vector<StreamMark>& marks) {
  const coupling::SimulationConfig& config = simulation.config();
  const double t = simulation.time();
  const long steps = simulation.summary().steps;
  char text[200];
  if (!(t >= config.start_time && t < config.end_time)) {
    std::snprintf(text, sizeof text,
                  "the checkpoint's time %.6g s lies outside the run [%.6g, %.6g) s", t,
                  config.start_time, config.end_time);
    refuse(file, text);
  }
  const double step_time = config.start_time + static_cast<double>(steps) * config.time_step;
  if (steps < 0 || !(std::abs(step_time - t) <= 1e-9 * config.time_step)) {
    std::snprintf(text, sizeof text,
                  "the checkpoint's time %.17g s is not step %ld of %.6g s from %.6g s", t, steps,
                  config.time_step, config.start_time);
    refuse(file, text);
  }
  long rows = static_cast<long>(simulation.history().size());
  for (const StreamMark& mark : marks) {
    rows += mark.name == kHistoryFile ? mark.rows : 0;
  }
  const long expected_rows = steps == 0 ? 0 : (steps - 1) / config.history_interval + 1;
  if (rows != expected_rows) {
    refuse(file, "the checkpoint's history (" + std::to_string(rows) +
                     " rows) is not the one recorded up to step " + std::to_string(steps));
  }
}

/// The marks at the start of the checkpoint's body.
std::vector<StreamMark> read_marks(const fs::path& file, std::istream& in) {
  std::string word;
  long count = -1;
  in >> word >> count;
  if (!in || word != "records" || count < 0 || count > 100) {
    refuse(file, "no 'records <count>' line of the streamed files");
  }
  std::vector<StreamMark> marks(static_cast<std::size_t>(count));
  for (StreamMark& mark : marks) {
    std::string rows_word;
    std::string bytes_word;
    std::string sum_word;
    if (!(in >> mark.name >> rows_word >> mark.rows >> bytes_word >> mark.bytes >> sum_word >>
          mark.checksum) ||
        rows_word != "rows" || bytes_word != "bytes" || sum_word != "fnv1a64" || mark.rows < 0) {
      refuse(file, "a streamed file's mark is not '<name> rows <n> bytes <n> fnv1a64 <sum>'");
    }
  }
  return marks;
}

} // namespace

void write_checkpoint_file(const fs::path& file, const std::string& case_hash,
                           const coupling::CoupledSimulation& simulation,
                           const std::vector<StreamMark>& marks) {
  std::ostringstream body;
  body << "records " << marks.size() << '\n';
  for (const StreamMark& mark : marks) {
    body << mark.name << " rows " << mark.rows << " bytes " << mark.bytes << " fnv1a64 "
         << mark.checksum << '\n';
  }
  simulation.write_checkpoint(body);
  const std::string bytes = body.str();
  write_file_atomically(file, [&](std::ostream& out) {
    out << kSeal << " case " << case_hash << " bytes " << bytes.size() << " fnv1a64 "
        << checksum(bytes) << '\n'
        << bytes;
  });
}

std::vector<StreamMark> read_checkpoint_file(const fs::path& file, const std::string& case_hash,
                                             coupling::CoupledSimulation& simulation) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError("--restart: no checkpoint " + file.string() +
                     " (written every run.checkpoint_interval of simulated time, and when a run "
                     "is stopped by SIGINT or SIGTERM)");
  }
  std::string seal;
  std::getline(in, seal);
  std::istringstream fields(seal);
  std::string tag;
  std::string case_word;
  std::string written_hash;
  std::string bytes_word;
  std::size_t size = 0;
  std::string sum_word;
  std::string written_sum;
  if (!(fields >> tag >> case_word >> written_hash >> bytes_word >> size >> sum_word >>
        written_sum) ||
      tag != kSeal || case_word != "case" || bytes_word != "bytes" || sum_word != "fnv1a64") {
    refuse(file, "not a sealed slosh checkpoint (its first line is not '" + std::string(kSeal) +
                     " case ... bytes ... fnv1a64 ...')");
  }
  if (written_hash != case_hash) {
    refuse(file, "written by another case (resolved case hash " + written_hash + ", this case " +
                     case_hash +
                     "): --restart continues only the case that wrote the checkpoint; run without "
                     "--restart to start this case over");
  }
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() != size || checksum(bytes) != written_sum) {
    refuse(file, "damaged: " + std::to_string(bytes.size()) + " bytes of state with checksum " +
                     checksum(bytes) + ", sealed as " + std::to_string(size) + " bytes with " +
                     written_sum + " (edited or truncated); run without --restart to start over");
  }
  std::istringstream state(bytes);
  const std::vector<StreamMark> marks = read_marks(file, state);
  try {
    simulation.read_checkpoint(state);
  } catch (const std::runtime_error& e) {
    refuse(file, std::string(e.what()) + " (a restart needs the case that wrote the checkpoint)");
  }
  check_restored_time(file, simulation, marks);
  return marks;
}

} // namespace sloshkit::cli
