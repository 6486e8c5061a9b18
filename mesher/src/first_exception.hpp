#pragma once
// An exception may not leave an OpenMP parallel region (the runtime terminates the program).
// FirstException runs each loop iteration under a catch, keeps the first exception thrown, skips
// the remaining iterations once one has failed, and rethrows it after the region.

#include <atomic>
#include <exception>

namespace sloshkit::mesher::detail {

class FirstException {
 public:
  /// Runs `iteration()` unless an earlier one failed; called from inside the parallel loop.
  template <class F> void run(const F& iteration) noexcept {
    if (failed_.load(std::memory_order_relaxed)) {
      return;
    }
    try {
      iteration();
    } catch (...) {
#pragma omp critical(sloshkit_mesher_first_exception)
      if (!error_) {
        error_ = std::current_exception();
      }
      failed_.store(true, std::memory_order_relaxed);
    }
  }

  /// Rethrows the kept exception, if any; called after the parallel region.
  void rethrow() const {
    if (error_) {
      std::rethrow_exception(error_);
    }
  }

 private:
  std::atomic<bool> failed_{false};
  std::exception_ptr error_;
};

} // namespace sloshkit::mesher::detail
