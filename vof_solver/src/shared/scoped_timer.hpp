#pragma once
// Wall-clock timing of a scope (internal): the phase times of the flow step (PhaseTimes in
// flow_solver.hpp) are sums over the phases' scopes.

#include <chrono>

namespace sloshkit::vof::detail {

/// Adds the wall-clock seconds between its construction and its destruction to `seconds`
/// (steady_clock: monotonic, unaffected by changes of the system time).
class ScopedTimer {
 public:
  explicit ScopedTimer(double& seconds) : seconds_(seconds), start_(Clock::now()) {}
  ~ScopedTimer() { seconds_ += std::chrono::duration<double>(Clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  using Clock = std::chrono::steady_clock;
  double& seconds_;
  Clock::time_point start_;
};

} // namespace sloshkit::vof::detail
