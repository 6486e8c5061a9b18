// The numeric CSV reader: names, units and values by column, and one refusal per kind of
// malformed table, each message naming the source, the line and the column.
#include "sloshkit/table/numeric_csv.hpp"

#include "support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using sloshkit::table::NumericTable;
using sloshkit::table::read_numeric_csv;
using sloshkit::test_support::thrown_message;

NumericTable parse(const std::string& text) {
  std::istringstream in(text);
  return read_numeric_csv(in, "t.csv");
}

/// The message of parsing `text`, "" when it parses.
std::string refusal(const std::string& text) {
  return thrown_message<std::invalid_argument>([&] { parse(text); });
}

TEST(NumericCsv, ReadsColumnsByNameWithUnitsAndSourceLines) {
  const NumericTable t = parse("# written by hand\n time [s] , gamma_s_x [N m],count\n"
                               "0,1.5,3\n\n0.25,-2.5e-3,0x10\n");
  ASSERT_EQ(t.names, (std::vector<std::string>{"time", "gamma_s_x", "count"}));
  EXPECT_EQ(t.units, (std::vector<std::string>{"s", "N m", ""}));
  ASSERT_EQ(t.row_count(), 2u);
  EXPECT_EQ(t.lines, (std::vector<std::size_t>{3, 5}));
  EXPECT_EQ(t.column("gamma_s_x"), (std::vector<double>{1.5, -2.5e-3}));
  EXPECT_EQ(t.column("count")[1], 16.0); // strtod reads hexadecimal too
  EXPECT_EQ(t.find("omega_x"), -1);
  const std::string missing = thrown_message<std::invalid_argument>([&] { t.column("omega_x"); });
  EXPECT_EQ(missing, "t.csv: no column 'omega_x'; columns present: time, gamma_s_x, count");
}

TEST(NumericCsv, AHeaderWithoutRowsIsAnEmptyTable) {
  const NumericTable t = parse("time [s],x [m]\n");
  EXPECT_EQ(t.row_count(), 0u);
  EXPECT_EQ(t.columns.size(), 2u);
}

TEST(NumericCsv, RefusesATableWithoutHeader) {
  const std::string e = refusal("0,0,0,0\n1,0.006,0,0\n");
  EXPECT_NE(e.find("t.csv:1: no header: the first line is numbers"), std::string::npos) << e;
  EXPECT_NE(e.find("`time [s],torque_x [N m],...`"), std::string::npos) << e;
  // after a comment line too: the first line that is not a comment is the header
  EXPECT_NE(refusal("# torque\n0,0\n").find("t.csv:2: no header"), std::string::npos);
}

TEST(NumericCsv, RefusesAnEmptyTable) {
  EXPECT_NE(refusal("").find("t.csv: empty table"), std::string::npos);
  EXPECT_NE(refusal("# only a comment\n\n").find("t.csv: empty table"), std::string::npos);
}

TEST(NumericCsv, RefusesMalformedHeaderFields) {
  EXPECT_EQ(refusal("time [s,x\n0,1\n"),
            "t.csv:1: header field 'time [s' opens '[' without ']'; write `name [unit]`");
  EXPECT_EQ(refusal("time [s] 2,x\n0,1\n"),
            "t.csv:1: header field 'time [s] 2' has text after ']'; write `name [unit]`");
  EXPECT_EQ(refusal("time [s], [m]\n0,1\n"),
            "t.csv:1: column 2 of the header has no name; write `name [unit]`");
  EXPECT_EQ(refusal("time [s],x [m],x [mm]\n0,1,2\n"),
            "t.csv:1: column 'x' appears twice in the header");
}

TEST(NumericCsv, RefusesARowWithTheWrongNumberOfFields) {
  EXPECT_EQ(refusal("time [s],x [m]\n0,1\n1\n"), "t.csv:3: 1 fields, the header has 2");
  EXPECT_EQ(refusal("time [s],x [m]\n0,1,\n"), "t.csv:2: 3 fields, the header has 2");
}

TEST(NumericCsv, RefusesAFieldThatIsNotANumber) {
  EXPECT_EQ(refusal("time [s],x [m]\n0,1\n1,one\n"), "t.csv:3: column 'x' is 'one', not a number");
  EXPECT_EQ(refusal("time [s],x [m]\n0,\n"), "t.csv:2: column 'x' is '', not a number");
  EXPECT_EQ(refusal("time [s],x [m]\n0,1.5 m\n"), "t.csv:2: column 'x' is '1.5 m', not a number");
}

TEST(NumericCsv, RefusesNonFiniteSamples) {
  for (const std::string value : {"nan", "inf", "-Infinity", "1e400"}) {
    const std::string e = refusal("time [s],x [m]\n0,0\n1," + value + "\n");
    EXPECT_EQ(e, "t.csv:3: column 'x' is " + value +
                     "; every sample must be finite (repair or drop the row)");
  }
  EXPECT_NE(refusal("time [s],x [m]\nnan,0\n").find("column 'time' is nan"), std::string::npos);
}

} // namespace
