// out/resolved.toml: the case as the program understood it. Every parameter of the schema with
// the defaults filled in, in schema order, each with its unit; parameters that were left out and
// have no default are listed as comments. Paths are written relative to the case directory, as in
// case.toml, so that the file copied to another case's case.toml names that case's own out/ and
// files, never the original's. A [program] table records the version and the OpenMP thread count.
// Without [program] the file loads back as the same case.
#include "fnv1a.hpp"
#include "sloshkit/cli/case_schema.hpp"

#include <filesystem>
#include <ostream>
#include <set>
#include <string>

namespace sloshkit::cli {

namespace {

/// The parameter's value, a path relative to the case directory.
std::optional<Value> resolved_value(const Parameter& p, const Case& the_case) {
  std::optional<Value> value = p.fetch(the_case);
  if (value && (p.type == ParameterType::file || p.type == ParameterType::directory)) {
    const std::filesystem::path case_directory =
        std::filesystem::absolute(the_case.directory).lexically_normal();
    value = Value(std::filesystem::path(std::get<std::string>(*value))
                      .lexically_relative(case_directory)
                      .generic_string());
  }
  return value;
}

} // namespace

void write_resolved_parameters(std::ostream& out, const Case& the_case) {
  for (const Section& section : case_sections()) {
    out << "\n[" << section.name << "]\n";
    for (const Parameter& p : case_schema()) {
      if (p.section() != section.name) {
        continue;
      }
      const std::optional<Value> value = resolved_value(p, the_case);
      if (!value) {
        out << "# " << p.key() << ": not given (" << p.condition << ")\n";
        continue;
      }
      out << p.key() << " = " << format_value(*value);
      if (!p.unit.empty()) {
        out << "  # " << p.unit;
      }
      out << "\n";
    }
  }
}

std::string resolved_case_hash(const Case& the_case) {
  // Keys that change neither the motion nor the history up to a checkpoint: a restart may extend
  // the run, checkpoint at another interval, use other threads or write elsewhere.
  static const std::set<std::string> not_hashed = {
      "case.description", "run.duration",     "run.checkpoint_interval",
      "run.threads",      "output.directory", "output.vtk_interval"};
  Fnv1a64 hash;
  for (const Parameter& p : case_schema()) {
    const std::optional<Value> value = resolved_value(p, the_case);
    if (not_hashed.count(p.name) == 0) {
      hash.add(p.name + (value ? " = " + format_value(*value) : std::string(" absent")) + "\n");
    }
  }
  return hash.hex();
}

void write_resolved_toml(std::ostream& out, const Case& the_case, const ProgramInfo& program) {
  out << "# Resolved case: every parameter of " << the_case.file.string()
      << " with the defaults filled in (paths relative to its directory).\n"
         "# Written by slosh; the [program] table at the end is not an input.\n";
  write_resolved_parameters(out, the_case);
  out << "\n[program]\n"
      << "version = " << format_value(Value(program.version)) << "\n"
      << "git_version = " << format_value(Value(program.git_version)) << "\n"
      << "openmp_threads = " << program.openmp_threads << "\n";
}

} // namespace sloshkit::cli
