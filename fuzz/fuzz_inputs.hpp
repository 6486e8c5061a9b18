#pragma once
// One fuzz input handed to the readers `slosh` applies to user files: the case loader (the one of
// `slosh check` and `slosh run`) and the CSV table reader (histories, and the torque and rate
// tables of `slosh run` with their unit checks). A reader may refuse an input only with its
// documented error type (InputError for the case, std::invalid_argument for a CSV); any other
// exception escapes to the caller, and a crash, hang or sanitizer report ends the process.

#include <filesystem>
#include <string>

namespace sloshkit::fuzz {

/// Where the drivers put their scratch files: /dev/shm where it exists (a file rewritten at every
/// input is flushed each time on a journalling disk), else the temporary directory.
std::filesystem::path scratch_root();

/// Writes `text` as `<case_directory>/case.toml` and loads the case.
void feed_case_text(const std::filesystem::path& case_directory, const std::string& text);

/// Parses `text` as a history and as a torque and a rate table; a table that parses is also made
/// a torque table and interpolated at its ends and midpoint.
void feed_csv_text(const std::string& text);

} // namespace sloshkit::fuzz
