// Units of table columns by quantity and their SI factors (units.hpp). Exact factors: 1 ms =
// 1e-3 s, 1 min = 60 s, 1 deg = pi/180 rad (SI Brochure, 9th edition, tables 8 and 4).
#include "sloshkit/table/units.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sloshkit::table {
namespace {

/// SI value = given value * numerator / denominator; a division by the exact integer keeps a
/// decimal multiple exact where the double allows it (1500 ms -> 1.5 s, not 1.5000000000000002).
struct UnitFactor {
  const char* unit;
  double numerator;
  double denominator;
};

constexpr Quantity kQuantities[] = {Quantity::time, Quantity::torque, Quantity::force,
                                    Quantity::rate, Quantity::angular_acceleration};

/// The accepted units of `quantity`, the SI unit first.
std::vector<UnitFactor> units_of(Quantity quantity) {
  switch (quantity) {
  case Quantity::time:
    return {{"s", 1.0, 1.0}, {"ms", 1.0, 1e3}, {"min", 60.0, 1.0}};
  case Quantity::torque:
    return {{"N m", 1.0, 1.0}, {"mN m", 1.0, 1e3}, {"uN m", 1.0, 1e6}};
  case Quantity::force:
    return {{"N", 1.0, 1.0}, {"mN", 1.0, 1e3}};
  case Quantity::rate:
    return {{"rad/s", 1.0, 1.0}, {"deg/s", M_PI, 180.0}};
  case Quantity::angular_acceleration:
    return {{"rad/s^2", 1.0, 1.0}, {"deg/s^2", M_PI, 180.0}};
  }
  return {};
}

std::string joined(const std::vector<std::string>& texts) {
  std::string list;
  for (const std::string& text : texts) {
    list += (list.empty() ? "" : ", ") + text;
  }
  return list;
}

std::string with_article(Quantity quantity) {
  return (quantity == Quantity::angular_acceleration ? "an " : "a ") + to_string(quantity);
}

std::string allowed(Quantity quantity) {
  return "allowed for " + with_article(quantity) + ": " + joined(accepted_units(quantity));
}

} // namespace

std::string to_string(Quantity quantity) {
  switch (quantity) {
  case Quantity::time:
    return "time";
  case Quantity::torque:
    return "torque";
  case Quantity::force:
    return "force";
  case Quantity::rate:
    return "rate";
  case Quantity::angular_acceleration:
    return "angular acceleration";
  }
  return "quantity";
}

std::vector<std::string> accepted_units(Quantity quantity) {
  std::vector<std::string> units;
  for (const UnitFactor& u : units_of(quantity)) {
    units.emplace_back(u.unit);
  }
  return units;
}

std::string describe(const ColumnReading& reading) {
  std::ostringstream text;
  text << reading.name << " [" << reading.unit << "]";
  if (reading.unit != reading.si_unit) {
    text << " -> " << reading.si_unit << " (x " << reading.factor << ")";
  }
  return text.str();
}

std::string describe(const std::vector<ColumnReading>& readings) {
  std::vector<std::string> texts;
  for (const ColumnReading& reading : readings) {
    texts.push_back(describe(reading));
  }
  return joined(texts);
}

ColumnReading convert_column(NumericTable& table, const std::string& name, Quantity quantity) {
  const std::size_t c = table.index(name);
  const std::string& unit = table.units[c];
  const std::string column = table.source + ": column '" + name + "'";
  if (unit.empty()) {
    throw std::invalid_argument(column + " has no unit; " + with_article(quantity) +
                                " is expected, write it as `" + name + " [" +
                                units_of(quantity).front().unit + "]` (" + allowed(quantity) + ")");
  }
  const std::vector<UnitFactor> units = units_of(quantity);
  for (const UnitFactor& u : units) {
    if (unit == u.unit) {
      ColumnReading reading{name, unit, units.front().unit, u.numerator / u.denominator};
      if (unit != reading.si_unit) {
        for (double& value : table.columns[c]) {
          value = value * u.numerator / u.denominator;
        }
      }
      table.units[c] = reading.si_unit;
      return reading;
    }
  }
  for (const Quantity other : kQuantities) {
    for (const UnitFactor& u : units_of(other)) {
      if (unit == u.unit) {
        throw std::invalid_argument(column + " is in " + unit + ", " + with_article(other) +
                                    ", but " + with_article(quantity) + " is expected here; " +
                                    allowed(quantity));
      }
    }
  }
  throw std::invalid_argument(column + " has the unit '" + unit + "', not a unit of " +
                              with_article(quantity) + " that sloshkit knows; " +
                              allowed(quantity));
}

void require_increasing(const NumericTable& table, const std::string& name) {
  const std::vector<double>& values = table.column(name);
  for (std::size_t row = 1; row < values.size(); ++row) {
    if (!(values[row] > values[row - 1])) {
      std::ostringstream message;
      message << table.source << ":" << table.lines[row] << ": column '" << name
              << "' must increase strictly from row to row, but is " << values[row] << " after "
              << values[row - 1];
      throw std::invalid_argument(message.str());
    }
  }
}

} // namespace sloshkit::table
