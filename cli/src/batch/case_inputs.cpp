// Input hashing and case discovery for the batch runner (see case_inputs.hpp).
#include "batch/case_inputs.hpp"

#include "batch/file_text.hpp"
#include "fnv1a.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>

namespace sloshkit::cli::batch {
namespace fs = std::filesystem;

namespace {

void collect_strings(const toml::node& node, std::vector<std::string>& strings) {
  if (const auto* table = node.as_table()) {
    for (const auto& [key, value] : *table) {
      collect_strings(value, strings);
    }
  } else if (const auto* array = node.as_array()) {
    for (const auto& value : *array) {
      collect_strings(value, strings);
    }
  } else if (node.is_string()) {
    strings.push_back(node.value_or(std::string{}));
  }
}

} // namespace

std::vector<fs::path> case_input_files(const fs::path& case_dir) {
  const fs::path case_file = case_dir / "case.toml";
  std::vector<fs::path> files = {case_file};
  std::vector<std::string> strings;
  try {
    collect_strings(toml::parse_file(case_file.string()), strings);
  } catch (const toml::parse_error&) {
    return files; // the run itself reports the malformed file; the hash still covers its bytes
  }
  std::set<fs::path> referenced;
  for (const std::string& text : strings) {
    if (text.empty() || text.size() > 4096) {
      continue;
    }
    std::error_code error;
    const fs::path candidate = fs::path(text).is_absolute() ? fs::path(text) : case_dir / text;
    if (fs::is_regular_file(candidate, error) && !fs::equivalent(candidate, case_file, error)) {
      referenced.insert(candidate.lexically_normal());
    }
  }
  files.insert(files.end(), referenced.begin(), referenced.end());
  return files;
}

std::string hash_case_inputs(const fs::path& case_dir) {
  Fnv1a64 hash;
  for (const fs::path& file : case_input_files(case_dir)) {
    const std::string bytes = read_file(file);
    hash.add(file.lexically_relative(case_dir).generic_string());
    hash.add(std::string(1, '\0') + std::to_string(bytes.size()) + std::string(1, '\0'));
    hash.add(bytes);
  }
  return hash.hex();
}

fs::path directory_path(const fs::path& path) {
  fs::path normal = fs::absolute(path).lexically_normal();
  return normal.has_filename() ? normal : normal.parent_path();
}

std::vector<fs::path> discover_cases(const std::vector<std::string>& arguments) {
  std::set<fs::path> cases;
  for (const std::string& argument : arguments) {
    const fs::path path(argument);
    std::error_code error;
    if (!fs::is_directory(path, error)) {
      throw std::invalid_argument(argument + ": not a directory (give case directories, or a "
                                             "directory holding case directories)");
    }
    if (fs::is_regular_file(path / "case.toml")) {
      cases.insert(directory_path(path));
      continue;
    }
    const std::size_t before = cases.size();
    for (auto it = fs::recursive_directory_iterator(path); it != fs::recursive_directory_iterator();
         ++it) {
      if (it->is_directory() && it->path().filename() == "out") {
        it.disable_recursion_pending();
      } else if (it->is_directory() && fs::is_regular_file(it->path() / "case.toml")) {
        cases.insert(directory_path(it->path()));
        it.disable_recursion_pending();
      }
    }
    if (cases.size() == before) {
      throw std::invalid_argument(argument +
                                  ": holds no case directory (a directory with case.toml)");
    }
  }
  return {cases.begin(), cases.end()};
}

} // namespace sloshkit::cli::batch
