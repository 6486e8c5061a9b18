// Units of table columns: each accepted unit converted to SI against the factor written out by
// hand here, and one refusal per cause (no unit, an unknown unit, a unit of another quantity,
// time that does not increase), each message naming the source, the column and what is allowed.
#include "sloshkit/table/units.hpp"

#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using namespace sloshkit::table;
using sloshkit::test_support::thrown_message;

NumericTable parse(const std::string& text) {
  std::istringstream in(text);
  return read_numeric_csv(in, "t.csv");
}

/// Column `name` of a one-column table `name [unit]` holding `value`, converted as `quantity`.
double converted(const std::string& unit, double value, Quantity quantity) {
  std::ostringstream text;
  text.precision(17);
  text << "q [" << unit << "]\n" << value << "\n";
  NumericTable t = parse(text.str());
  convert_column(t, "q", quantity);
  EXPECT_EQ(t.units[0], accepted_units(quantity).front());
  return t.columns[0][0];
}

TEST(TableUnits, ConvertsEveryAcceptedUnitToSi) {
  // Decimal prefixes divide by an exact power of ten, so the SI value is the correctly rounded
  // decimal: exact equality.
  EXPECT_EQ(converted("s", 2.5, Quantity::time), 2.5);
  EXPECT_EQ(converted("ms", 1500.0, Quantity::time), 1.5);
  EXPECT_EQ(converted("ms", 10.0, Quantity::time), 0.01);
  EXPECT_EQ(converted("min", 2.5, Quantity::time), 150.0);
  EXPECT_EQ(converted("N m", 6e-3, Quantity::torque), 6e-3);
  EXPECT_EQ(converted("mN m", 6.0, Quantity::torque), 6e-3);
  EXPECT_EQ(converted("uN m", 3.0, Quantity::torque), 3e-6);
  EXPECT_EQ(converted("N", 0.0475, Quantity::force), 0.0475);
  EXPECT_EQ(converted("mN", 47.5, Quantity::force), 0.0475);
  EXPECT_EQ(converted("rad/s", 0.1, Quantity::rate), 0.1);
  // Degrees: x pi / 180, two roundings of half an ulp each, so within 2 ulp (4.4e-16 relative).
  EXPECT_NEAR(converted("deg/s", 90.0, Quantity::rate), std::acos(0.0), 4.4e-16 * std::acos(0.0));
  EXPECT_NEAR(converted("deg/s", 0.015, Quantity::rate), 2.6179938779914941e-4, 1e-19);
  EXPECT_EQ(converted("rad/s^2", 1.0, Quantity::angular_acceleration), 1.0);
  EXPECT_NEAR(converted("deg/s^2", 180.0, Quantity::angular_acceleration), std::acos(-1.0),
              4.4e-16 * std::acos(-1.0));
}

TEST(TableUnits, ReportsWhatItReadAndConverted) {
  NumericTable t = parse("time [ms],torque_x [N m]\n0,1\n");
  const ColumnReading time = convert_column(t, "time", Quantity::time);
  const ColumnReading torque = convert_column(t, "torque_x", Quantity::torque);
  EXPECT_EQ(describe({time, torque}), "time [ms] -> s (x 0.001), torque_x [N m]");
  // A second conversion of a converted column is the identity.
  EXPECT_EQ(describe(convert_column(t, "time", Quantity::time)), "time [s]");
}

TEST(TableUnits, RefusesAColumnWithoutUnit) {
  NumericTable t = parse("time,x [m]\n0,1\n");
  EXPECT_EQ(
      thrown_message<std::invalid_argument>([&] { convert_column(t, "time", Quantity::time); }),
      "t.csv: column 'time' has no unit; a time is expected, write it as `time [s]` "
      "(allowed for a time: s, ms, min)");
}

TEST(TableUnits, RefusesAnUnknownUnit) {
  NumericTable t = parse("time [h],torque_x [kN m]\n0,1\n");
  EXPECT_EQ(
      thrown_message<std::invalid_argument>([&] { convert_column(t, "time", Quantity::time); }),
      "t.csv: column 'time' has the unit 'h', not a unit of a time that sloshkit knows; "
      "allowed for a time: s, ms, min");
  EXPECT_EQ(thrown_message<std::invalid_argument>(
                [&] { convert_column(t, "torque_x", Quantity::torque); }),
            "t.csv: column 'torque_x' has the unit 'kN m', not a unit of a torque that sloshkit "
            "knows; allowed for a torque: N m, mN m, uN m");
}

TEST(TableUnits, RefusesAUnitOfAnotherQuantity) {
  NumericTable t = parse("time [s],torque_x [rad/s],force_x [N m],omega_x [deg/s^2]\n0,1,2,3\n");
  EXPECT_EQ(thrown_message<std::invalid_argument>(
                [&] { convert_column(t, "torque_x", Quantity::torque); }),
            "t.csv: column 'torque_x' is in rad/s, a rate, but a torque is expected here; "
            "allowed for a torque: N m, mN m, uN m");
  EXPECT_EQ(
      thrown_message<std::invalid_argument>([&] { convert_column(t, "force_x", Quantity::force); }),
      "t.csv: column 'force_x' is in N m, a torque, but a force is expected here; allowed "
      "for a force: N, mN");
  EXPECT_EQ(
      thrown_message<std::invalid_argument>([&] { convert_column(t, "omega_x", Quantity::rate); }),
      "t.csv: column 'omega_x' is in deg/s^2, an angular acceleration, but a rate is "
      "expected here; allowed for a rate: rad/s, deg/s");
  EXPECT_EQ(t.columns[1][0], 1.0) << "a refused column is left as it was";
}

TEST(TableUnits, RefusesAMissingColumn) {
  NumericTable t = parse("time [s],omega_x [rad/s]\n0,1\n");
  EXPECT_EQ(thrown_message<std::invalid_argument>(
                [&] { convert_column(t, "torque_x", Quantity::torque); }),
            "t.csv: no column 'torque_x'; columns present: time, omega_x");
}

TEST(TableUnits, RefusesTimeThatDoesNotIncrease) {
  EXPECT_EQ(thrown_message<std::invalid_argument>(
                [] { require_increasing(parse("time [s]\n0\n1\n# gap\n1\n"), "time"); }),
            "t.csv:5: column 'time' must increase strictly from row to row, but is 1 after 1");
  EXPECT_EQ(thrown_message<std::invalid_argument>(
                [] { require_increasing(parse("time [s]\n0\n2\n1.5\n"), "time"); }),
            "t.csv:4: column 'time' must increase strictly from row to row, but is 1.5 after 2");
  EXPECT_EQ(thrown_message<std::invalid_argument>(
                [] { require_increasing(parse("time [s]\n0\n1e-9\n"), "time"); }),
            "");
}

} // namespace
