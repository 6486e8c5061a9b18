#pragma once
// The sizing checks convert Gamma_s with the case's own satellite: when case.toml gives
// spacecraft.inertia (3 x 3 nested, 9 or 3 numbers) and it includes the frozen liquid
// (spacecraft.inertia_includes_liquid, default true), it replaces the sensors.toml I_sat. The mass
// stays that of sensors.toml: the case's spacecraft.mass is the dry mass, the translation of the
// whole satellite needs the total. The sensor suite itself is that of --sensors, or SPICEsat's.

#include "sloshkit/sizing/sensor_suite.hpp"

#include <filesystem>
#include <string>

namespace sloshkit::cli::report {

/// The sensor suite of `slosh <command> --sensors <path>`: SPICEsat's when `path` is empty, else
/// the file read; a file that cannot be read or is invalid is exit status 2 (CLI::RuntimeError)
/// with a message starting "slosh <command>: ".
sizing::SensorSuite sensor_suite_of_option(const std::string& path, const std::string& command);

/// Returns a note saying where I_sat came from ("" when nothing changed). A malformed inertia is
/// reported in the note and ignored (the case's own check rejects it).
std::string apply_case_spacecraft(const std::filesystem::path& case_dir,
                                  sizing::SensorSuite& suite);

} // namespace sloshkit::cli::report
