// Height-function curvature of a thin tilted liquid sheet: two parallel planes 2.6 cells apart,
// normal (1, 0.35, 1) / |.|, so that the 3x3 blocks of cells on the two faces share column bases
// read with opposite liquid sides. The curvature of a plane is zero; the heights of a plane are
// linear in the block offsets, so every cell whose curvature comes from a full block of heights
// must give zero to round-off. A column read for one face and reused for the other (the heights
// of a column depend on the side the liquid is on) puts the other face's heights into the block
// and a curvature of order 1/h into those cells.

#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using namespace sloshkit;

TEST(CurvatureThinSheet, BothFacesOfATiltedSheetAreFlat) {
  const int n = 24;
  const double h = 1.0 / n;
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(n), h);
  const Eigen::Vector3d normal = Eigen::Vector3d(1.0, 0.35, 1.0).normalized();
  const Eigen::Vector3d centre =
      Eigen::Vector3d::Constant(0.5) + h * Eigen::Vector3d(0.13, 0.29, 0.0);
  const double half_thickness = 1.3 * h;
  const std::vector<double> c = vof::volume_fraction_from_level_set(
      grid,
      [&](const Eigen::Vector3d& x) { return std::abs(normal.dot(x - centre)) - half_thickness; },
      5);
  const vof::CurvatureField field = vof::curvature(grid, c);
  // Cells within 3 of the box faces are left out: the box faces are symmetry planes for the
  // heights, and a tilted plane is not symmetric across them.
  int height_cells = 0;
  double largest = 0.0; // max |kappa| h over the height-function cells
  for (int k = 3; k < n - 3; ++k) {
    for (int j = 3; j < n - 3; ++j) {
      for (int i = 3; i < n - 3; ++i) {
        const std::size_t m = grid.cell_index(i, j, k);
        if (field.method[m] == vof::CurvatureMethod::height_function) {
          ++height_cells;
          largest = std::max(largest, std::abs(field.curvature[m]) * h);
        }
      }
    }
  }
  std::printf("  %d height-function cells off the box faces; max |kappa| h measured %.3e, "
              "tolerance 1e-9\n",
              height_cells, largest);
  // Not vacuous: both faces cross the inner 18^3 cells over most of their area.
  EXPECT_GT(height_cells, 300);
  // Round-off of sums of O(1) heights over a 3x3 block, far below a real curvature error.
  EXPECT_LT(largest, 1e-9);
}

} // namespace
