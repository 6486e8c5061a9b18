// Shared steps of the case-running subcommands (see command_support.hpp).
#include "command_support.hpp"

#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/version.hpp"

#include <omp.h>

#include <fstream>
#include <iostream>
#include <ostream>
#include <stdexcept>

namespace sloshkit::cli {

ProgramInfo prepare_program(const Case& the_case) {
  if (the_case.run.threads > 0) {
    omp_set_num_threads(the_case.run.threads);
  }
  return ProgramInfo{kVersion, kGitVersion, omp_get_max_threads()};
}

std::filesystem::path output_directory(const Case& the_case,
                                       const std::string& override_directory) {
  if (override_directory.empty()) {
    return the_case.output.directory;
  }
  return std::filesystem::absolute(override_directory).lexically_normal();
}

void stage_resolved_toml(OutputFiles& files, const Case& the_case, const ProgramInfo& program) {
  files.stage("resolved.toml",
              [&](std::ostream& out) { write_resolved_toml(out, the_case, program); });
}

coupling::VectorTable read_table_file(const std::filesystem::path& file, const std::string& what,
                                      const coupling::VectorTableKind& kind) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open " + what + " file " + file.string());
  }
  try {
    coupling::VectorTable rows = coupling::read_vector_table_csv(in, file.string(), kind);
    std::cout << "table    " << what << " = " << file.string() << ": " << rows.columns << "\n";
    return rows;
  } catch (const std::invalid_argument& e) {
    const std::string p = kind.prefix;
    throw InputError(std::string(e.what()) + " (" + what + ", a " + kind.name + ": time, " + p +
                     "_x, " + p + "_y, " + p + "_z)");
  }
}

} // namespace sloshkit::cli
