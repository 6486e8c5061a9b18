#pragma once
// Commanded-torque profiles (docs/equations.md, "Manoeuvres and controllers"): the SPICEsat
// bang-stop-bang slew
//   Gamma(t) = +T on [t0, t0 + t_dur),  0 on [t0 + t_dur, t0 + t_dur + t_dwell),
//              -T on [t0 + t_dur + t_dwell, t0 + 2 t_dur + t_dwell),  0 otherwise,
// applied with the same T on every axis of the chosen set (x, y, z, xy, xz, yz, xyz), and torque
// tables (time, torque per axis) interpolated linearly, zero outside the table's time span.

#include "sloshkit/table/units.hpp"

#include <Eigen/Core>

#include <array>
#include <istream>
#include <string>
#include <vector>

namespace sloshkit::coupling {

/// Which body axes a manoeuvre drives.
using AxisSet = std::array<bool, 3>;

/// Parses one of "x", "y", "z", "xy", "xz", "yz", "xyz"; throws std::invalid_argument otherwise.
AxisSet parse_axis_set(const std::string& text);

struct BangStopBang {
  double torque = 0.0;     ///< T, N m (sign gives the direction of the first pulse)
  double duration = 0.0;   ///< t_dur, s
  double dwell = 0.0;      ///< t_dwell, s
  double start_time = 0.0; ///< t0, s
  AxisSet axes{true, false, false};

  /// Throws std::invalid_argument for a non-positive duration, negative dwell, non-finite values
  /// or an empty axis set.
  void validate() const;
  Eigen::Vector3d at(double time) const;
  /// The four instants at which the torque switches: t0, t0 + t_dur, ..., t0 + 2 t_dur + t_dwell.
  std::array<double, 4> switch_times() const;
};

/// Piecewise-linear torque table.
class TorqueTable {
 public:
  /// Throws std::invalid_argument unless the sizes match, there are at least two rows, times are
  /// strictly increasing and every value is finite (the message gives the offending row).
  TorqueTable(std::vector<double> times, std::vector<Eigen::Vector3d> torques);
  Eigen::Vector3d at(double time) const;
  const std::vector<double>& times() const { return times_; }
  const std::vector<Eigen::Vector3d>& torques() const { return torques_; }

 private:
  std::vector<double> times_;
  std::vector<Eigen::Vector3d> torques_;
};

/// What a vector table holds: columns time and <prefix>_x, <prefix>_y, <prefix>_z of `quantity`.
struct VectorTableKind {
  const char* prefix;
  table::Quantity quantity;
  const char* name; ///< for messages: "torque table"
};
inline constexpr VectorTableKind kTorqueTable{"torque", table::Quantity::torque, "torque table"};
inline constexpr VectorTableKind kRateTable{"omega", table::Quantity::rate, "rate table"};

/// Rows of a vector table: time (s) and a 3-vector (SI).
struct VectorTable {
  std::vector<double> times;
  std::vector<Eigen::Vector3d> values;
  std::string columns; ///< the columns used and their unit conversions (table::describe)
};

/// Reads a table of `kind` (table::read_numeric_csv): the columns are found by name, their units
/// checked and converted to SI (table::convert_column; time in s, ms or min), and time must
/// increase strictly. Throws std::invalid_argument naming `source`, the line or column and what
/// is allowed.
VectorTable read_vector_table_csv(std::istream& in, const std::string& source,
                                  const VectorTableKind& kind);

/// read_vector_table_csv of a kTorqueTable, as a TorqueTable.
TorqueTable read_torque_table_csv(std::istream& in, const std::string& source);

} // namespace sloshkit::coupling
