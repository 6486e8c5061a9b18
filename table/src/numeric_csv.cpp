// Reader of numeric CSV tables with a `name [unit]` header (numeric_csv.hpp).
#include "sloshkit/table/numeric_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace sloshkit::table {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

bool is_content(const std::string& line) {
  const std::string text = trim(line);
  return !text.empty() && text.front() != '#';
}

std::string at_line(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line) + ": ";
}

void read_header(const std::string& line, std::size_t line_number, NumericTable& table) {
  const std::vector<std::string> fields = split_csv_fields(line);
  bool all_numbers = true;
  for (const std::string& field : fields) {
    double value = 0.0;
    all_numbers = all_numbers && parse_csv_number(field, value);
  }
  if (all_numbers) {
    throw std::invalid_argument(
        at_line(table.source, line_number) +
        "no header: the first line is numbers, not column names; the first line must name every "
        "column as `name [unit]`, e.g. `time [s],torque_x [N m],...`");
  }
  for (const std::string& field : fields) {
    const auto open = field.find('[');
    std::string name = trim(field.substr(0, open));
    std::string unit;
    if (open != std::string::npos) {
      const auto close = field.find(']', open);
      if (close == std::string::npos) {
        throw std::invalid_argument(at_line(table.source, line_number) + "header field '" + field +
                                    "' opens '[' without ']'; write `name [unit]`");
      }
      if (!trim(field.substr(close + 1)).empty()) {
        throw std::invalid_argument(at_line(table.source, line_number) + "header field '" + field +
                                    "' has text after ']'; write `name [unit]`");
      }
      unit = trim(field.substr(open + 1, close - open - 1));
    }
    if (name.empty()) {
      throw std::invalid_argument(at_line(table.source, line_number) + "column " +
                                  std::to_string(table.names.size() + 1) +
                                  " of the header has no name; write `name [unit]`");
    }
    if (table.find(name) >= 0) {
      throw std::invalid_argument(at_line(table.source, line_number) + "column '" + name +
                                  "' appears twice in the header");
    }
    table.names.push_back(name);
    table.units.push_back(unit);
  }
  table.columns.assign(table.names.size(), {});
}

void read_row(const std::string& line, std::size_t line_number, NumericTable& table) {
  const std::vector<std::string> fields = split_csv_fields(line);
  if (fields.size() != table.names.size()) {
    throw std::invalid_argument(at_line(table.source, line_number) + std::to_string(fields.size()) +
                                " fields, the header has " + std::to_string(table.names.size()));
  }
  for (std::size_t c = 0; c < fields.size(); ++c) {
    double value = 0.0;
    if (!parse_csv_number(fields[c], value)) {
      throw std::invalid_argument(at_line(table.source, line_number) + "column '" + table.names[c] +
                                  "' is '" + fields[c] + "', not a number");
    }
    if (!std::isfinite(value)) {
      throw std::invalid_argument(at_line(table.source, line_number) + "column '" + table.names[c] +
                                  "' is " + fields[c] +
                                  "; every sample must be finite (repair or drop the row)");
    }
    table.columns[c].push_back(value);
  }
  table.lines.push_back(line_number);
}

std::string column_list(const NumericTable& table) {
  std::string list;
  for (const std::string& name : table.names) {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

} // namespace

std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) {
    fields.push_back(trim(field));
  }
  if (!line.empty() && trim(line).back() == ',') {
    fields.emplace_back();
  }
  return fields;
}

bool parse_csv_number(const std::string& field, double& value) {
  if (field.empty()) {
    return false;
  }
  const char* begin = field.c_str();
  char* end = nullptr;
  errno = 0;
  value = std::strtod(begin, &end);
  return end == begin + field.size();
}

int NumericTable::find(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name) {
      return static_cast<int>(c);
    }
  }
  return -1;
}

std::size_t NumericTable::index(const std::string& name) const {
  const int c = find(name);
  if (c < 0) {
    throw std::invalid_argument(source + ": no column '" + name +
                                "'; columns present: " + column_list(*this));
  }
  return static_cast<std::size_t>(c);
}

const std::vector<double>& NumericTable::column(const std::string& name) const {
  return columns[index(name)];
}

NumericTable read_numeric_csv(std::istream& in, const std::string& source) {
  NumericTable table;
  table.source = source;
  std::string line;
  std::size_t line_number = 0;
  bool header_read = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!is_content(line)) {
      continue;
    }
    if (header_read) {
      read_row(line, line_number, table);
    } else {
      read_header(line, line_number, table);
      header_read = true;
    }
  }
  if (!header_read) {
    throw std::invalid_argument(source + ": empty table; expected a header line of `name [unit]` "
                                         "columns, e.g. `time [s],...`, then rows of numbers");
  }
  return table;
}

} // namespace sloshkit::table
