#pragma once
// The units a table column may be given in, by quantity, and their conversion to SI. A column a
// computation uses is checked against the quantity it must hold: a unit of that quantity is
// converted to its SI unit (time [ms] -> s), an unknown unit, a missing one or a unit of another
// quantity (rad/s where a torque is expected) is refused with a message naming the source, the
// column and the units allowed.

#include "sloshkit/table/numeric_csv.hpp"

#include <string>
#include <vector>

namespace sloshkit::table {

enum class Quantity { time, torque, force, rate, angular_acceleration };

/// "time", "torque", "force", "rate", "angular acceleration".
std::string to_string(Quantity quantity);
/// The units accepted for `quantity`, SI unit first, e.g. {"s", "ms", "min"}.
std::vector<std::string> accepted_units(Quantity quantity);

/// What one column was read as: `name [unit]` and, for a unit other than the SI one, the factor
/// that converted it.
struct ColumnReading {
  std::string name;
  std::string unit;    ///< as given in the header
  std::string si_unit; ///< what it holds now
  double factor = 1.0; ///< SI value = factor * given value
};

/// "time [ms] -> s (x 0.001)" or "torque_x [N m]".
std::string describe(const ColumnReading& reading);
/// The readings joined by ", ".
std::string describe(const std::vector<ColumnReading>& readings);

/// Checks that column `name` of `table` holds `quantity` and converts it to the SI unit in place
/// (the unit text becomes the SI unit). Throws std::invalid_argument naming the source, the column
/// and the accepted units when the column is absent, has no unit, an unknown unit or a unit of
/// another quantity.
ColumnReading convert_column(NumericTable& table, const std::string& name, Quantity quantity);

/// Throws std::invalid_argument naming the source and the line unless column `name` increases
/// strictly from row to row.
void require_increasing(const NumericTable& table, const std::string& name);

} // namespace sloshkit::table
