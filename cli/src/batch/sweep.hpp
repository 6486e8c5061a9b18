#pragma once
// Sweeps: case directories generated from a base case and lists or ranges of parameters.
//   base = "../spicesat-x"          # base case directory, relative to the sweep file
//   output = "plan"                 # where the cases go, relative to the sweep file
//   name = "{excitation.axes}-r{repeat}"   # optional; {key} = the value, {repeat}, {index}
//   repeats = 3                     # optional: each combination this many times (repeat = 1..N)
//   mode = "grid"                   # "grid" (Cartesian product) or "random" (count samples)
//   count = 20                      # random mode: number of cases
//   seed = 1                        # random mode
//   [parameters]                    # dotted case.toml key -> list of values or a range
//   "excitation.axes" = ["x", "y", "z"]
//   "excitation.torque" = { from = 0.002, to = 0.006, count = 5 }   # grid: count values, ends
//   incl.
// Parameters are taken in the order of their keys (TOML tables are unordered; toml++ sorts them),
// the first slowest in the grid. In random mode a range is sampled uniformly and a list uniformly
// by element. Each case directory is a copy of the base directory (its out/ left out) with
// case.toml's keys set; a case whose generated files are unchanged is left untouched, so a batch
// over the sweep resumes.

#include <toml++/toml.h>

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace sloshkit::cli::batch {

struct GeneratedCase {
  std::filesystem::path directory;
  bool written = false; ///< false: existed with identical contents
};

/// One case to generate from a base case: its directory name and the case.toml values to set, as
/// dotted keys (e.g. "excitation.torque") on the top level of `values`.
struct CaseSpec {
  std::string name;
  toml::table values;
};

/// Writes one case directory per spec under `output`: a copy of `base` (its out/ left out) with
/// the spec's values set in case.toml, which starts with the comment line `header`. A case whose
/// files are unchanged is left untouched (a batch over the cases resumes). Throws
/// std::invalid_argument naming `source_file` for two specs with one name or a dotted key that
/// crosses a non-table value of the base case.
std::vector<GeneratedCase> write_cases(const std::filesystem::path& base,
                                       const std::filesystem::path& output,
                                       const std::vector<CaseSpec>& specs,
                                       const std::string& header,
                                       const std::filesystem::path& source_file);

/// Reads the sweep file `sweep_file` and writes the cases. Throws std::invalid_argument (file, key,
/// value, allowed) on bad input, before writing anything.
std::vector<GeneratedCase> generate_sweep(const std::filesystem::path& sweep_file);

} // namespace sloshkit::cli::batch
