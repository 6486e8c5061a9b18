// LeVeque 3-D deformation at 32^3 (LeVeque 1996; vof_deformation_case.hpp): L1 shape error,
// liquid volume to round-off, boundedness. At T = 3 the sphere is drawn into a sheet far thinner
// than a cell at 32^3 and 64^3; the sheet tears and its pieces do not come back, so the "no
// flotsam" criterion is checked where the interface stays resolved (T = 1.5) and only reported for
// T = 3. At T / 2 (largest stretch) the liquid centroid is checked against the time integral of
// the liquid-averaged analytic velocity (vof_deformation_case.hpp), within h / 10 where the
// interface is resolved: at T = 1.5 (the centroid moves 11.5 h by then; a scheme that does not
// move the liquid misses by that, one 10 % slow by 1.3 h). The bound is the same fraction of a cell
// as for the rigid motions (vof_translation_rotation_test.cpp), not this scheme's measured error.
// At T = 3 the sheet at T / 2 is thinner than a cell at 32^3: the miss is printed (0.19 h) and
// asserted at 64^3 in the long test, where the sheet is resolved (0.065 h; it falls at order 2.5).
// The 64^3 run and the observed order are in vof_deformation_long_test.cpp (label `long`).

#include "vof_deformation_case.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace {

using sloshkit::vof::test::DeformationResult;
using sloshkit::vof::test::run_leveque_deformation;

void report(const char* name, const DeformationResult& r) {
  std::cout << name << " (" << r.steps << " steps, " << r.seconds << " s): L1 error " << r.l1_error
            << " m^3 (" << r.l1_error / r.sphere_volume
            << " of the sphere volume); volume change measured " << r.volume_change
            << ", tolerance 1e-12; c range measured [" << r.c_min << ", " << r.c_max
            << "], tolerance [-1e-12, 1 + 1e-12]; cells > 3h from the exact sphere off by > 1e-6: "
            << r.flotsam << " holding " << r.misplaced_far / r.sphere_volume << " of the volume\n";
}

void print_centroid_path(const DeformationResult& r, const char* tolerance) {
  const double h = 1.0 / 32;
  std::cout << "  centroid at T / 2: moved " << r.centroid_moved / h
            << " h; off the integral of the liquid-averaged velocity by "
            << r.centroid_path_error / h << " h, tolerance " << tolerance << "\n";
}

void expect_conservative_and_bounded(const DeformationResult& r) {
  EXPECT_LE(r.volume_change, 1e-12);
  EXPECT_GE(r.c_min, -1e-12);
  EXPECT_LE(r.c_max, 1.0 + 1e-12);
}

TEST(VofDeformation, LeVeque32CubedPeriod3) {
  const DeformationResult r = run_leveque_deformation(32, 0.5);
  report("LeVeque 32^3, T = 3", r);
  const double tolerance = 8.5e-3;
  std::cout << "LeVeque 32^3 T = 3 L1 error: measured " << r.l1_error << " m^3, tolerance "
            << tolerance << " m^3\n";
  print_centroid_path(r, "none at 32^3 (sheet thinner than a cell; 0.1 h at 64^3, long test)");
  expect_conservative_and_bounded(r);
  EXPECT_LT(r.l1_error, tolerance);
}

TEST(VofDeformation, LeVeque32CubedPeriod1p5HasNoFlotsam) {
  const DeformationResult r = run_leveque_deformation(32, 0.5, 1.5);
  report("LeVeque 32^3, T = 1.5", r);
  const double tolerance = 1.5e-3;
  std::cout << "LeVeque 32^3 T = 1.5: L1 error measured " << r.l1_error << " m^3, tolerance "
            << tolerance << "; flotsam cells measured " << r.flotsam << ", tolerance 0\n";
  print_centroid_path(r, "0.1 h");
  expect_conservative_and_bounded(r);
  EXPECT_LT(r.l1_error, tolerance);
  EXPECT_EQ(r.flotsam, 0);
  EXPECT_LT(r.centroid_path_error, 0.1 / 32);
}

} // namespace
