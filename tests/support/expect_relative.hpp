#pragma once
// Relative-error check that prints the measured value and its tolerance (docs/benchmarks.md: every
// validation test prints "measured X, tolerance Y").

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::test_support {

/// Checks |measured / expected - 1| <= tolerance and prints both numbers.
inline void expect_relative(const char* what, double measured, double expected, double tolerance) {
  const double error = std::abs(measured / expected - 1.0);
  std::printf("%s: measured %.12g, expected %.12g, relative error %.3g, tolerance %.3g\n", what,
              measured, expected, error, tolerance);
  EXPECT_LE(error, tolerance) << what;
}

} // namespace sloshkit::test_support
