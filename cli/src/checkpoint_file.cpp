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
/// must hold the rows recorded up to it.
void check_restored_time(const fs::path& file, const coupling::CoupledSimulation& simulation) {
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
  const std::vector<coupling::HistoryRow>& rows = simulation.history();
  const long expected_rows = steps == 0 ? 0 : (steps - 1) / config.history_interval + 1;
  bool ordered = true;
  for (std::size_t n = 0; n < rows.size(); ++n) {
    ordered = ordered && rows[n].time <= t && (n == 0 || rows[n].time > rows[n - 1].time);
  }
  if (static_cast<long>(rows.size()) != expected_rows || !ordered) {
    refuse(file, "the checkpoint's history (" + std::to_string(rows.size()) +
                     " rows) is not the one recorded up to step " + std::to_string(steps));
  }
}

} // namespace

void write_checkpoint_file(const fs::path& file, const std::string& case_hash,
                           const coupling::CoupledSimulation& simulation) {
  std::ostringstream body;
  simulation.write_checkpoint(body);
  const std::string bytes = body.str();
  write_file_atomically(file, [&](std::ostream& out) {
    out << kSeal << " case " << case_hash << " bytes " << bytes.size() << " fnv1a64 "
        << checksum(bytes) << '\n'
        << bytes;
  });
}

void read_checkpoint_file(const fs::path& file, const std::string& case_hash,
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
  try {
    simulation.read_checkpoint(state);
  } catch (const std::runtime_error& e) {
    refuse(file, std::string(e.what()) + " (a restart needs the case that wrote the checkpoint)");
  }
  check_restored_time(file, simulation);
}

} // namespace sloshkit::cli
