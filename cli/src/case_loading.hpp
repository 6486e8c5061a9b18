#pragma once
// Internals shared by the case loader and the rules between keys (not installed).

#include "sloshkit/cli/case.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sloshkit::cli {

/// "cases/x/case.toml:12:5" or, without a position, "cases/x/case.toml".
std::string at(const std::filesystem::path& file, const std::optional<SourcePosition>& position);

/// Applies every rule between keys (case_rules()); throws InputError on the first one broken.
void check_case_rules(const Case& the_case, const KeyPositions& positions);

/// The candidate closest to `wanted` by edit distance, or "" when none is plausibly meant.
std::string nearest_name(const std::string& wanted, const std::vector<std::string>& candidates);

} // namespace sloshkit::cli
