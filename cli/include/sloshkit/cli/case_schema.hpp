#pragma once
// The case-file schema: every parameter of case.toml declared once, with its type, SI unit,
// default (or that it is required), allowed range and help text. The loader checks input against
// it, `slosh schema` prints it, and out/resolved.toml is written from it; so a new parameter is one
// declaration in case_schema.cpp plus its field in case.hpp.

#include "sloshkit/cli/case.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace sloshkit::cli {

/// file: an input file that must exist; directory: an output directory, created when needed.
enum class ParameterType {
  real,
  integer,
  boolean,
  text,
  choice,
  file,
  directory,
  vector3,
  matrix3
};

/// A parameter value as read from TOML (choices and files as their strings).
using Value =
    std::variant<bool, std::int64_t, double, std::string, Eigen::Vector3d, Eigen::Matrix3d>;

/// An interval of the real line; for vectors it bounds every component.
struct Range {
  std::optional<double> min;
  bool min_inclusive = true;
  std::optional<double> max;
  bool max_inclusive = true;

  bool contains(double x) const;
  bool unbounded() const { return !min && !max; }
  /// "> 0", "[0, 180]", "(0, 1)", "any"
  std::string describe() const;
};

enum class Presence {
  required,    ///< must be given
  defaulted,   ///< has a default value
  conditional, ///< required or used only for some other settings (see `condition`)
};

struct Parameter {
  std::string name; ///< dotted: "tank.diameter"
  ParameterType type = ParameterType::real;
  std::string unit; ///< SI unit; "" for dimensionless, "deg" where the name says so
  Presence presence = Presence::required;
  Value default_value;   ///< meaningful when presence == defaulted
  std::string condition; ///< when presence == conditional: when it is required
  Range range;
  std::vector<std::string> choices; ///< for ParameterType::choice
  std::string help;

  /// Stores a checked value into the case (files are resolved against case.directory).
  std::function<void(Case&, const Value&)> store;
  /// Reads the value back from a case; nullopt for an absent conditional parameter.
  std::function<std::optional<Value>(const Case&)> fetch;

  std::string section() const; ///< "tank"
  std::string key() const;     ///< "diameter"
  /// The type with its constraint for messages: "real number in m, allowed > 0".
  std::string describe_allowed() const;
};

struct Section {
  std::string name; ///< "tank"
  std::string help;
};

/// The sections in the order they are documented and written.
const std::vector<Section>& case_sections();
/// Every parameter, grouped by section in case_sections() order.
const std::vector<Parameter>& case_schema();
/// nullptr when there is no such parameter.
const Parameter* find_parameter(const std::string& dotted_name);

/// The rules between parameters that load_case enforces after the per-key checks, in words.
const std::vector<std::string>& case_rules();

/// The value as it would be written in TOML: 0.09, "both_ends", [0.0, 0.15, 0.0], true.
std::string format_value(const Value& value);
std::string type_name(ParameterType type);

/// `slosh schema`: plain text, or Markdown (docs/case_files.md is generated from it).
void print_schema_text(std::ostream& out);
void print_schema_markdown(std::ostream& out);

/// What out/resolved.toml records about the program that resolved the case.
struct ProgramInfo {
  std::string version;     ///< "0.1.0"
  std::string git_version; ///< `git describe` of the build
  int openmp_threads = 0;  ///< threads the run uses
};

/// Every parameter with the defaults filled in, paths relative to the case directory (the
/// sections of out/resolved.toml without its header comment and [program] table).
void write_resolved_parameters(std::ostream& out, const Case& the_case);
/// FNV-1a hash of the resolved parameters that fix the motion and its history (all but the
/// description, run.duration, run.checkpoint_interval, run.threads and where outputs go): a
/// checkpoint records it, and a restart refuses a checkpoint of another case.
std::string resolved_case_hash(const Case& the_case);
/// A header comment, write_resolved_parameters, then a [program] table.
void write_resolved_toml(std::ostream& out, const Case& the_case, const ProgramInfo& program);

} // namespace sloshkit::cli
