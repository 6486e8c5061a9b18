#include "fuzz_inputs.hpp"

#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/coupling/manoeuvre.hpp"
#include "sloshkit/identify/dataset.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sloshkit::fuzz {

std::filesystem::path scratch_root() {
  return std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                   : std::filesystem::temp_directory_path();
}

void feed_case_text(const std::filesystem::path& case_directory, const std::string& text) {
  std::ofstream(case_directory / "case.toml", std::ios::binary | std::ios::trunc) << text;
  try {
    (void)cli::load_case(case_directory);
  } catch (const cli::InputError&) {
    // refused with a message: the documented outcome of bad input
  }
}

void feed_csv_text(const std::string& text) {
  try {
    std::istringstream in(text);
    (void)identify::read_history_csv(in, "fuzz.csv");
  } catch (const std::invalid_argument&) {
  }
  for (const coupling::VectorTableKind& kind : {coupling::kTorqueTable, coupling::kRateTable}) {
    try {
      std::istringstream in(text);
      coupling::VectorTable rows = coupling::read_vector_table_csv(in, "fuzz.csv", kind);
      const coupling::TorqueTable table(std::move(rows.times), std::move(rows.values));
      const double first = table.times().front();
      const double last = table.times().back();
      (void)table.at(first);
      (void)table.at(0.5 * (first + last));
      (void)table.at(last);
    } catch (const std::invalid_argument&) {
    }
  }
}

} // namespace sloshkit::fuzz
