// Small helpers on the Case struct.
#include "sloshkit/cli/case.hpp"

#include "sloshkit/cli/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sloshkit::cli {

namespace {

constexpr int kMaxHistoryIntervalSteps = std::numeric_limits<int>::max();

double rounded_history_interval_steps(const Case& the_case) {
  return std::round(the_case.output.history_interval / the_case.run.dt_max);
}

} // namespace

std::string history_interval_problem(const Case& the_case) {
  const double steps = rounded_history_interval_steps(the_case);
  // Checked as a double before the conversion: lround of a quotient beyond the range of long
  // (history_interval = 1e300 s) is undefined, and one beyond int wraps.
  if (steps <= static_cast<double>(kMaxHistoryIntervalSteps)) {
    return "";
  }
  char text[400];
  std::snprintf(text, sizeof text,
                "output.history_interval = %.6g s is %.10g coupling steps of run.dt_max = %.6g s "
                "between history rows; allowed: at most %d (an interval longer than "
                "run.duration = %.6g s records only its first and last instants)",
                the_case.output.history_interval, steps, the_case.run.dt_max,
                kMaxHistoryIntervalSteps, the_case.run.duration);
  return text;
}

int history_interval_steps(const Case& the_case) {
  const std::string problem = history_interval_problem(the_case);
  if (!problem.empty()) {
    throw InputError(key_location(the_case, "output.history_interval") + ": " + problem);
  }
  return std::max(1, static_cast<int>(rounded_history_interval_steps(the_case)));
}

Eigen::Vector3d axis_mask(AxisSet axes) {
  switch (axes) {
  case AxisSet::x:
    return {1.0, 0.0, 0.0};
  case AxisSet::y:
    return {0.0, 1.0, 0.0};
  case AxisSet::z:
    return {0.0, 0.0, 1.0};
  case AxisSet::xy:
    return {1.0, 1.0, 0.0};
  case AxisSet::xz:
    return {1.0, 0.0, 1.0};
  case AxisSet::yz:
    return {0.0, 1.0, 1.0};
  case AxisSet::xyz:
    return {1.0, 1.0, 1.0};
  }
  return Eigen::Vector3d::Zero();
}

} // namespace sloshkit::cli
