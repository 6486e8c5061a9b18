#pragma once
// RK4 over one coupling step in equal sub-steps with the frame motion linear in time (private to
// coupling): the mechanical-analogue plants' integrator. The sub-step h keeps fastest * h <= 0.01
// (fastest: the plant's natural frequency or the body rate, rad/s), so the RK4 error per step,
// of order (fastest h)^5, stays below 1e-10 of the state.
#include "sloshkit/coupling/slosh_plant.hpp"

#include <algorithm>
#include <cmath>

namespace sloshkit::coupling::detail {

template <class State, class Rate>
State rk4_substeps(State s, const vof::FrameMotion& start, const vof::FrameMotion& end, double dt,
                   double natural_frequency, const Rate& rate) {
  const double fastest = std::max(
      natural_frequency, std::max(start.angular_velocity.norm(), end.angular_velocity.norm()));
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt * fastest / 0.01)));
  const double h = dt / substeps;
  for (int k = 0; k < substeps; ++k) {
    const double f0 = static_cast<double>(k) / substeps;
    const double f1 = static_cast<double>(k + 1) / substeps;
    const vof::FrameMotion m0 = interpolate(start, end, f0);
    const vof::FrameMotion mh = interpolate(start, end, 0.5 * (f0 + f1));
    const vof::FrameMotion m1 = interpolate(start, end, f1);
    const State k1 = rate(s, m0);
    const State k2 = rate(State(s + 0.5 * h * k1), mh);
    const State k3 = rate(State(s + 0.5 * h * k2), mh);
    const State k4 = rate(State(s + h * k3), m1);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

} // namespace sloshkit::coupling::detail
