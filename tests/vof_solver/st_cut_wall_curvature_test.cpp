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
  // Measured: mean |error| 4.50e-1 / 3.81e-1, mean kappa / exact 0.843 / 0.941 at R/h
  // = 12 / 24, with the neighbour fill limited to pure cut cells open >= 0.3 (height_function.cpp:
  // filling all of them gave 7.6e-2 / 1.79e-1 and 0.937 / 0.945 here, but a gas jet in the SPICEsat
  // zero-g test). Without the completion of the cut cells (c summed as a fraction of the cube) the
  // mean |error| was 1.05 / 2.1.
  const double theta = 40.0 * pi / 180.0;
  const struct {
    int cells_per_radius;
    double mean_error_tolerance;
    double mean_ratio_tolerance;
  } cases[] = {{12, 0.55, 0.2}, {24, 0.45, 0.08}};
  for (const auto& test_case : cases) {
    const CutWallCurvature r = cut_wall_curvature(test_case.cells_per_radius, theta);
    std::printf("40 deg meniscus cap in the cut cylinder, R/h = %d: %d contact cells, kappa / "
                "exact mean %.4f; contact-cell error mean %.3e, max %.3e; other cells max %.3e\n",
                test_case.cells_per_radius, r.contact_cells, r.contact_mean_ratio,
                r.contact_mean_error, r.contact_max_error, r.other_max_error);
    std::printf("  contact-cell mean |error|: measured %.3e, tolerance %.3g; |mean kappa / exact - "
                "1|: measured %.3e, tolerance %.3g\n",
                r.contact_mean_error, test_case.mean_error_tolerance,
                std::abs(r.contact_mean_ratio - 1.0), test_case.mean_ratio_tolerance);
    EXPECT_GT(r.contact_cells, 4 * test_case.cells_per_radius);
    EXPECT_LT(r.contact_mean_error, test_case.mean_error_tolerance);
    EXPECT_LT(std::abs(r.contact_mean_ratio - 1.0), test_case.mean_ratio_tolerance);
  }
}

} // namespace
} // namespace sloshkit::vof
