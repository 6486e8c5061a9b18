#pragma once
// Copies and fills of the step's cell and face arrays, split over the OpenMP threads (internal):
// a serial copy or zero fill of a 0.5 MB array on the first thread holds the others at the next
// barrier. Element-wise, so the result is the same with any thread count.

#include <cstddef>
#include <vector>

namespace sloshkit::vof::detail {

/// to = from; `to` keeps its allocation when it already has from.size() entries.
inline void parallel_copy(const std::vector<double>& from, std::vector<double>& to) {
  to.resize(from.size());
  const double* source = from.data();
  double* target = to.data();
  const auto count = static_cast<std::ptrdiff_t>(from.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    target[n] = source[n];
  }
}

/// v = `size` copies of `value`; `v` keeps its allocation when it already has `size` entries.
inline void parallel_fill(std::vector<double>& v, std::size_t size, double value) {
  v.resize(size);
  double* target = v.data();
  const auto count = static_cast<std::ptrdiff_t>(size);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    target[n] = value;
  }
}

} // namespace sloshkit::vof::detail
