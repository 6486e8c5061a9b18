#pragma once
// Whole-file text reading and writing for the tests.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sloshkit::test_support {

/// The bytes of `path` as stored; "" when the file cannot be opened (tests that care whether the
/// file exists check that separately).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Writes `text` to `path`, creating the parent directories.
inline void write_file(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path());
  }
  std::ofstream(path, std::ios::binary) << text;
}

/// The comma-separated fields of one CSV row (no quoting: the history CSVs have none).
inline std::vector<std::string> split_csv_row(const std::string& row) {
  std::vector<std::string> fields;
  std::stringstream in(row);
  std::string field;
  while (std::getline(in, field, ',')) {
    fields.push_back(field);
  }
  return fields;
}

} // namespace sloshkit::test_support
