// Bang-stop-bang slews and torque tables (docs/equations.md, "Manoeuvres and controllers"; the
// SPICEsat paper's slew profile: +T for t_dur, coast for t_dwell, -T for t_dur).
#include "sloshkit/coupling/manoeuvre.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sloshkit::coupling {

AxisSet parse_axis_set(const std::string& text) {
  static const char* allowed[] = {"x", "y", "z", "xy", "xz", "yz", "xyz"};
  if (std::find(std::begin(allowed), std::end(allowed), text) == std::end(allowed)) {
    throw std::invalid_argument("axis set '" + text + "' is not one of x, y, z, xy, xz, yz, xyz");
  }
  AxisSet set{false, false, false};
  for (const char c : text) {
    set[static_cast<std::size_t>(c - 'x')] = true;
  }
  return set;
}

void BangStopBang::validate() const {
  if (!std::isfinite(torque) || !std::isfinite(duration) || !std::isfinite(dwell) ||
      !std::isfinite(start_time)) {
    throw std::invalid_argument(
        "bang-stop-bang: torque, duration, dwell, start time must be finite");
  }
  if (!(duration > 0.0)) {
    throw std::invalid_argument("bang-stop-bang: duration must be > 0 s, got " +
                                std::to_string(duration));
  }
  if (!(dwell >= 0.0)) {
    throw std::invalid_argument("bang-stop-bang: dwell must be >= 0 s, got " +
                                std::to_string(dwell));
  }
  if (!axes[0] && !axes[1] && !axes[2]) {
    throw std::invalid_argument("bang-stop-bang: the axis set is empty");
  }
}

std::array<double, 4> BangStopBang::switch_times() const {
  return {start_time, start_time + duration, start_time + duration + dwell,
          start_time + 2.0 * duration + dwell};
}

Eigen::Vector3d BangStopBang::at(double time) const {
  const std::array<double, 4> s = switch_times();
  double value = 0.0;
  if (time >= s[0] && time < s[1]) {
    value = torque;
  } else if (time >= s[2] && time < s[3]) {
    value = -torque;
  }
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    if (axes[static_cast<std::size_t>(axis)]) {
      out(axis) = value;
    }
  }
  return out;
}

TorqueTable::TorqueTable(std::vector<double> times, std::vector<Eigen::Vector3d> torques)
    : times_(std::move(times)), torques_(std::move(torques)) {
  if (times_.size() != torques_.size()) {
    throw std::invalid_argument("torque table: " + std::to_string(times_.size()) + " times but " +
                                std::to_string(torques_.size()) + " torque rows");
  }
  if (times_.size() < 2) {
    throw std::invalid_argument("torque table: needs at least two rows");
  }
  for (std::size_t i = 0; i < times_.size(); ++i) {
    if (!std::isfinite(times_[i]) || !torques_[i].allFinite()) {
      throw std::invalid_argument("torque table: row " + std::to_string(i + 1) +
                                  " has a non-finite value");
    }
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      throw std::invalid_argument("torque table: time must increase strictly, but row " +
                                  std::to_string(i + 1) + " has t = " + std::to_string(times_[i]) +
                                  " s after t = " + std::to_string(times_[i - 1]) + " s");
    }
  }
}

Eigen::Vector3d TorqueTable::at(double time) const {
  if (time < times_.front() || time > times_.back()) {
    return Eigen::Vector3d::Zero();
  }
  const auto upper = std::upper_bound(times_.begin(), times_.end(), time);
  if (upper == times_.end()) {
    return torques_.back();
  }
  const std::size_t i = static_cast<std::size_t>(upper - times_.begin()) - 1;
  const double fraction = (time - times_[i]) / (times_[i + 1] - times_[i]);
  return torques_[i] + fraction * (torques_[i + 1] - torques_[i]);
}

VectorTable read_vector_table_csv(std::istream& in, const std::string& source,
                                  const VectorTableKind& kind) {
  table::NumericTable rows = table::read_numeric_csv(in, source);
  std::vector<table::ColumnReading> readings{
      table::convert_column(rows, "time", table::Quantity::time)};
  table::require_increasing(rows, "time");
  std::array<const std::vector<double>*, 3> components{};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const std::string name = std::string(kind.prefix) + "_" + "xyz"[axis];
    readings.push_back(table::convert_column(rows, name, kind.quantity));
    components[axis] = &rows.column(name);
  }
  VectorTable out;
  out.times = rows.column("time");
  for (std::size_t row = 0; row < rows.row_count(); ++row) {
    out.values.emplace_back((*components[0])[row], (*components[1])[row], (*components[2])[row]);
  }
  out.columns = table::describe(readings);
  return out;
}

TorqueTable read_torque_table_csv(std::istream& in, const std::string& source) {
  VectorTable rows = read_vector_table_csv(in, source, kTorqueTable);
  return TorqueTable(std::move(rows.times), std::move(rows.values));
}

} // namespace sloshkit::coupling
