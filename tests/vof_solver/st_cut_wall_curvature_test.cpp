// Curvature at the contact line on a cut (embedded) wall, unit test of height_function.hpp with
// contact_angle.hpp: the exact zero-g meniscus of docs/benchmarks.md 2.3 in the upright cut-cell
// cylinder (radius R, contact angle theta measured in the liquid) is the spherical cap of radius
// R_m = R / cos(theta), so every interfacial cell, the contact cells on the cut side wall
// included, must get kappa = div n = -2 / R_m (n out of the liquid points into the cap's sphere)
// when theta is imposed. The volume fractions are the liquid per OPEN volume of each cell
// (c = liquid / open volume, the solver's convention), from sub-cell integration of the liquid
// region intersected with the cylinder divided by that of the cylinder alone.

#include "ns_test_grids.hpp"

#include "sloshkit/vof_solver/contact_angle.hpp"
#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

struct CutWallCurvature {
  int contact_cells = 0;
  double contact_mean_error = 0.0; ///< mean over contact cells of |kappa / kappa_exact - 1|
  double contact_max_error = 0.0;
  double contact_mean_ratio = 0.0; ///< mean of kappa / kappa_exact over contact cells
  double other_max_error = 0.0;    ///< max |kappa / kappa_exact - 1| over the other cells
  /// max |kappa / kappa_exact - 1| over the interior cells, whose blocks meet no wall (r below
  /// R - 3 h): the plain height functions on the same cap, a code path without the wall
  double interior_max_error = 0.0;
};

CutWallCurvature cut_wall_curvature(int cells_per_radius, double theta) {
  const double radius = 1.0;
  const mesher::CutCellGrid grid =
      test::make_upright_cylinder_grid(radius, 1.5 * radius, cells_per_radius);
  const double meniscus_radius = radius / std::cos(theta);
  const double depth = meniscus_radius * (1.0 - std::sin(theta));
  const double contact_line = 0.9 * radius;
  const Eigen::Vector3d centre(0.0, 0.0, contact_line - depth + meniscus_radius);
  auto cylinder = [&](const Eigen::Vector3d& x) { return std::hypot(x.x(), x.y()) - radius; };
  auto liquid = [&](const Eigen::Vector3d& x) {
    return std::max(meniscus_radius - (x - centre).norm(), cylinder(x));
  };
  const std::vector<double> liquid_in_cube = volume_fraction_from_level_set(grid, liquid, 5);
  const std::vector<double> open_in_cube = volume_fraction_from_level_set(grid, cylinder, 5);
  std::vector<double> c(grid.cell_count(), 0.0);
  for (std::size_t n = 0; n < c.size(); ++n) {
    if (open_in_cube[n] > 0.0) {
      c[n] = std::clamp(liquid_in_cube[n] / open_in_cube[n], 0.0, 1.0);
    }
  }
  const CurvatureField field = curvature(grid, c, theta);
  const ContactCells contact = find_contact_cells(grid, c, theta);
  const double exact = -2.0 / meniscus_radius;
  CutWallCurvature out;
  for (std::size_t n = 0; n < c.size(); ++n) {
    if (field.method[n] == CurvatureMethod::none) {
      continue;
    }
    const double ratio = field.curvature[n] / exact;
    const double error = std::abs(ratio - 1.0);
    const Eigen::Vector3d x = grid.cell_centre(
        static_cast<int>(n % grid.cells.x()), static_cast<int>(n / grid.cells.x() % grid.cells.y()),
        static_cast<int>(n / grid.cells.x() / grid.cells.y()));
    if (std::hypot(x.x(), x.y()) < radius - 3.0 * grid.spacing) {
      out.interior_max_error = std::max(out.interior_max_error, error);
    }
    if (contact.plane(n) != nullptr) {
      ++out.contact_cells;
      out.contact_mean_error += error;
      out.contact_mean_ratio += ratio;
      out.contact_max_error = std::max(out.contact_max_error, error);
    } else {
      out.other_max_error = std::max(out.other_max_error, error);
    }
  }
  out.contact_mean_error /= std::max(out.contact_cells, 1);
  out.contact_mean_ratio /= std::max(out.contact_cells, 1);
  return out;
}

TEST(CutWallCurvature, ExactMeniscusCapHasUniformCurvatureAtTheCutWall) {
  // The bound is the cap's: the demand on the zero-g meniscus (docs/benchmarks.md 2.3) is R_m
  // within 1 %. The contact ring is about 2 pi R / h of the (pi R^2 / h^2) interfacial cells, a
  // fraction 2 h / R, so its mean curvature may be off by at most 1 % / (2 h / R) = R / (200 h)
  // (0.06 at R/h = 12, 0.12 at 24) for the cap's mean curvature to be within 1 %. The scatter (mean
  // |error|) is printed: no reference bounds it; the interior cells' error (plain height functions
  // on the same cap, no wall in their blocks) shows what the method reaches away from the wall.
  // Measured (2026-12-25): with the mirror heights of the plain columns (height_function.cpp,
  // add_mirror_heights) mean kappa / exact 0.993 / 1.052, mean |error| 7.1e-2 / 8.8e-2, interior
  // max 3.6e-3 / 1.2e-3 at R/h = 12 / 24. With the contact-plane ghost heights and completed cut
  // cells alone 1.157 / 1.059 and 0.45 / 0.38 (the ring's mean passes the bound at 24 only); with
  // the mirror heights but the cut columns' heights kept at the column centres 3.0 / 5.1 (their
  // mean over the open footprint is off by the 40 deg slope times up to half a cell).
  const double theta = 40.0 * pi / 180.0;
  for (const int cells_per_radius : {12, 24}) {
    const CutWallCurvature r = cut_wall_curvature(cells_per_radius, theta);
    const double tolerance = cells_per_radius / 200.0;
    std::printf("40 deg meniscus cap in the cut cylinder, R/h = %d: %d contact cells, kappa / "
                "exact mean %.4f; contact-cell error mean %.3e, max %.3e; other cells max %.3e; "
                "interior max %.3e\n",
                cells_per_radius, r.contact_cells, r.contact_mean_ratio, r.contact_mean_error,
                r.contact_max_error, r.other_max_error, r.interior_max_error);
    std::printf("  |mean kappa / exact - 1| over the contact cells: measured %.3e, tolerance "
                "R / (200 h) = %.3g\n",
                std::abs(r.contact_mean_ratio - 1.0), tolerance);
    EXPECT_GT(r.contact_cells, 4 * cells_per_radius);
    EXPECT_LT(std::abs(r.contact_mean_ratio - 1.0), tolerance);
  }
}

} // namespace
} // namespace sloshkit::vof
