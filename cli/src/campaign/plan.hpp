#pragma once
// A campaign plan: the manoeuvres to run from one base case, which of them the reduced models are
// fitted on and which are held out to score them, and the models to fit. The plan file (TOML):
//   base = "base"                   # base case directory, relative to the plan file
//   cases = "cases"                 # where the generated case directories go (default "cases")
//   report = "report"               # where the report goes (default "report")
//   cell_size = 0.006               # optional: grid.cell_size of every case, m
//   start = 1.0                     # optional: excitation.start of every case, s
//   settle = 30.0                   # optional: run.duration = start + 2 t_dur + t_dwell + settle
//   models = ["four_coefficient", "spring_mass", "narx", "neural_narx", "sindy", "dmdc"]
//   [[manoeuvre]]                   # one bang-stop-bang slew per entry
//   name = "x-train-1"              # optional: default <role>-<axis>-<torque>-<t_dur>-<t_dwell>
//   axis = "x"                      # x, y, z or xyz (the bang torque on each of those axes)
//   torque = 0.004                  # N m
//   t_dur = 10.0                    # s, each bang
//   t_dwell = 30.0                  # s, the coast between the bangs
//   role = "training"               # or "held_out"
// Every case is the base case with excitation.kind = "bang_stop_bang" and the manoeuvre's axes,
// torque, t_dur and t_dwell set (plus the optional overrides above).

#include "batch/sweep.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sloshkit::cli::campaign {

enum class Role { training, held_out };

struct Manoeuvre {
  std::string name;
  std::string axes;     ///< "x", "y", "z" or "xyz"
  double torque = 0.0;  ///< N m
  double t_dur = 0.0;   ///< s
  double t_dwell = 0.0; ///< s
  Role role = Role::training;
};

struct Plan {
  std::filesystem::path file;             ///< the plan file
  std::filesystem::path base;             ///< base case directory
  std::filesystem::path cases_directory;  ///< generated cases
  std::filesystem::path report_directory; ///< report, scores and model files
  std::optional<double> cell_size;        ///< m
  std::optional<double> start;            ///< s
  std::optional<double> settle;           ///< s
  std::vector<std::string> models;
  std::vector<Manoeuvre> manoeuvres;
};

/// The models a plan may ask for.
const std::vector<std::string>& known_models();

/// Reads and checks a plan file. Throws InputError "file:line:column: key: what is wrong; allowed:
/// ..." for malformed TOML, an unknown key, a missing or wrong value, two manoeuvres with one name,
/// a plan without a training or a held-out manoeuvre, or a held-out axis no training manoeuvre
/// excites (no model of it could be fitted).
Plan read_plan(const std::filesystem::path& file);

/// The case directory of a manoeuvre.
std::filesystem::path case_directory(const Plan& plan, const Manoeuvre& manoeuvre);

/// The run duration of a manoeuvre when the plan sets `settle`.
std::optional<double> run_duration(const Plan& plan, const Manoeuvre& manoeuvre);

/// One case spec per manoeuvre, in plan order, for batch::write_cases.
std::vector<batch::CaseSpec> case_specs(const Plan& plan);

} // namespace sloshkit::cli::campaign
