// LeVeque 3-D deformation, T = 3, at 32^3 and 64^3 (label `long`): observed order of the L1 shape
// error (demanded >= 1.5), volume to round-off, boundedness, and the misplaced (torn-off) volume
// decreasing with resolution; at T / 2 the 64^3 liquid centroid within h / 10 of the time integral
// of the liquid-averaged velocity (vof_deformation_case.hpp; the sheet is resolved at 64^3).

#include "vof_deformation_case.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace {

using sloshkit::vof::test::DeformationResult;
using sloshkit::vof::test::run_leveque_deformation;

TEST(VofDeformationLong, LeVeque32And64CubedOrder) {
  const DeformationResult coarse = run_leveque_deformation(32, 0.5);
  const DeformationResult fine = run_leveque_deformation(64, 0.5);
  const double order = sloshkit::vof::test::observed_order(coarse.l1_error, fine.l1_error);
  for (const DeformationResult* r : {&coarse, &fine}) {
    std::cout << "LeVeque T = 3, " << r->steps << " steps (" << r->seconds << " s): L1 error "
              << r->l1_error << " m^3, volume change measured " << r->volume_change
              << " (tolerance 1e-12), c range measured [" << r->c_min << ", " << r->c_max
              << "] (tolerance [-1e-12, 1 + 1e-12]), cells > 3h from the sphere off by > 1e-6: "
              << r->flotsam << " holding " << r->misplaced_far / r->sphere_volume
              << " of the volume; centroid at T / 2 moved " << r->centroid_moved
              << " m, off the integral of the liquid-averaged velocity by "
              << r->centroid_path_error << " m\n";
    EXPECT_LE(r->volume_change, 1e-12);
    EXPECT_GE(r->c_min, -1e-12);
    EXPECT_LE(r->c_max, 1.0 + 1e-12);
  }
  std::cout << "LeVeque L1 error 64^3: measured " << fine.l1_error
            << " m^3, tolerance 3.0e-3; observed order 32 -> 64 measured " << order
            << ", tolerance >= 1.5\n";
  std::cout << "LeVeque 64^3 centroid at T / 2 off its velocity integral: measured "
            << fine.centroid_path_error * 64 << " h, tolerance 0.1 h\n";
  EXPECT_LT(fine.l1_error, 3.0e-3);
  EXPECT_LT(fine.centroid_path_error, 0.1 / 64);
  EXPECT_GE(order, 1.5);
  EXPECT_LT(fine.misplaced_far, 0.8 * coarse.misplaced_far);
}

} // namespace
