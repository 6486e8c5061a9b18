#pragma once
// Scratch case directories for the case-file tests: a minimal valid case.toml, and edits of it.

#include "support/scratch_dir.hpp"
#include "support/text_file.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sloshkit::cli::testing {

using test_support::ScratchDirectory;

/// The smallest valid case: the SPICEsat tank at 70 % fill on a 3 mm grid.
inline std::string minimal_case_toml() {
  return "[tank]\n"
         "diameter = 0.09\n"
         "straight_length = 0.1295\n"
         "\n"
         "[grid]\n"
         "cell_size = 0.003\n"
         "\n"
         "[initial]\n"
         "fill_ratio = 0.7\n"
         "\n"
         "[run]\n"
         "duration = 1.0\n";
}

using Edits = std::vector<std::pair<std::string, std::string>>;

/// `text` with the first occurrence of each `from` replaced by its `to`, in order.
inline std::string edited_text(std::string text, const Edits& edits) {
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) {
      throw std::logic_error("edited_text: '" + from + "' is not in the text");
    }
    text.replace(at, from.size(), to);
  }
  return text;
}

/// minimal_case_toml() with the first occurrence of `from` replaced by `to`.
inline std::string edited_case_toml(const std::string& from, const std::string& to) {
  return edited_text(minimal_case_toml(), {{from, to}});
}

/// Writes `<parent>/<name>/case.toml` and returns the case directory.
inline std::filesystem::path write_case(const std::filesystem::path& parent,
                                        const std::string& name, const std::string& toml) {
  const std::filesystem::path directory = parent / name;
  test_support::write_file(directory / "case.toml", toml);
  return directory;
}

} // namespace sloshkit::cli::testing
