#pragma once
// A numeric table as sloshkit writes and reads it (history.csv, pads.csv, sensors/*.csv, torque
// and rate tables): a header line of comma-separated `name [unit]` columns, then one row of
// numbers per sample. Lines starting with '#' and blank lines are skipped. Columns are kept by
// name so that readers never depend on column order.

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace sloshkit::table {

struct NumericTable {
  std::string source;                       ///< where it came from (file name), for messages
  std::vector<std::string> names;           ///< column names without the unit, e.g. "gamma_s_x"
  std::vector<std::string> units;           ///< unit text inside the brackets ("" if none)
  std::vector<std::vector<double>> columns; ///< columns[c][row]
  std::vector<std::size_t> lines;           ///< line number in the source of each row

  std::size_t row_count() const { return lines.size(); }
  /// Index of the column called `name`, or -1 if absent.
  int find(const std::string& name) const;
  /// Index of `name`; throws std::invalid_argument naming the source and the columns present.
  std::size_t index(const std::string& name) const;
  const std::vector<double>& column(const std::string& name) const;
};

/// Reads a table. Throws std::invalid_argument naming `source` and the line for an empty stream,
/// a first line of numbers (no header), a malformed header field (`[` without `]`, an empty or
/// repeated name), a row with the wrong number of fields, a field that is not a number, and NaN
/// or infinity (a table sample must be finite).
NumericTable read_numeric_csv(std::istream& in, const std::string& source);

/// The comma-separated fields of one line (no quoting), each trimmed of blanks; a trailing comma
/// ends in an empty field.
std::vector<std::string> split_csv_fields(const std::string& line);

/// True if the whole field is a number (strtod: decimal or hexadecimal, also "nan" and "inf"),
/// stored in `value`.
bool parse_csv_number(const std::string& field, double& value);

} // namespace sloshkit::table
