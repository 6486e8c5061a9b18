#pragma once
// SIGINT and SIGTERM as a request to stop: while a StopSignals object lives, either signal only
// records itself, and the long-running loop that owns the object polls requested() between units
// of work (a coupled step, a batch child) and stops cleanly. The previous handlers come back when
// the object is destroyed.

#include <csignal>

namespace sloshkit::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal received (SIGINT or SIGTERM), 0 while none was.
  static int requested();

 private:
  struct sigaction old_interrupt_ {};
  struct sigaction old_terminate_ {};
};

} // namespace sloshkit::cli
