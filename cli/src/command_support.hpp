#pragma once
// What every case-running subcommand does the same way: resolve the output directory, set the
// OpenMP thread count from [run], record the program in out/resolved.toml, and read the CSV
// tables a case names.

#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/case_schema.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/coupling/manoeuvre.hpp"

#include <filesystem>
#include <string>

namespace sloshkit::cli {

/// Applies run.threads (0 keeps the OpenMP default) and returns the version and thread count.
ProgramInfo prepare_program(const Case& the_case);

/// `--output` when given, else output.directory.
std::filesystem::path output_directory(const Case& the_case, const std::string& override_directory);

/// Stages out/resolved.toml.
void stage_resolved_toml(OutputFiles& files, const Case& the_case, const ProgramInfo& program);

/// Reads the table of `kind` named by the case key `what` (a TableReader, case_controller.hpp) and
/// says on stdout which columns it used and how it converted their units; InputError for a
/// missing or malformed file.
coupling::VectorTable read_table_file(const std::filesystem::path& file, const std::string& what,
                                      const coupling::VectorTableKind& kind);

} // namespace sloshkit::cli
