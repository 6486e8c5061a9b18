#pragma once
// Sums whose bits do not depend on the OpenMP thread count (internal): partial sums over a fixed
// partition (slabs, blocks of indices) added in partition order. A `reduction(+ : ...)` clause
// adds per-thread partials, whose split and order change with the thread count.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sloshkit::vof::detail {

/// Sum of per-slab partial results in slab order: the reduction pattern that makes OpenMP loops
/// give the same bits with any thread count.
template <typename T> T ordered_sum(const std::vector<T>& partial, T zero) {
  for (const T& value : partial) {
    zero += value;
  }
  return zero;
}

/// Indices per block of blocked_sum (and of other block-partitioned sums): fixed, so the
/// partition does not depend on the thread count.
constexpr std::size_t sum_block_size = 4096;

/// sum over m in [0, count) of term(m) (a double), as partial sums over fixed blocks of indices
/// added in block order: parallel, and the same bits with any thread count.
template <typename Term> double blocked_sum(std::size_t count, Term&& term) {
  constexpr std::size_t block = sum_block_size;
  const auto blocks = static_cast<std::ptrdiff_t>((count + block - 1) / block);
  std::vector<double> partial(static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * block;
    const std::size_t end = std::min(count, begin + block);
    double sum = 0.0;
    for (std::size_t m = begin; m < end; ++m) {
      sum += term(m);
    }
    partial[static_cast<std::size_t>(b)] = sum;
  }
  return ordered_sum(partial, 0.0);
}

} // namespace sloshkit::vof::detail
