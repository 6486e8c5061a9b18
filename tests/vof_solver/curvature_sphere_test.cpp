// Height-function curvature of a sphere (the Gerris/Basilisk curvature test gives the 2-D
// figures: relative curvature error rms 3.1e-3 / max 1.3e-2 at D/h = 12.8 and 4.9e-4 / 3.0e-3
// at D/h = 25.6). kappa = 2/R for a liquid sphere of radius R; volume fractions by sub-cell
// integration (leaves of R/320), sphere centres offset from the grid by fixed irrational amounts.
// The cells with a full 3x3 block of heights converge at second order; the few cells fitted by
// mixed heights (pinned to their own PLIC centroid, Basilisk curvature.h) carry a bias of a few
// to ten per cent that does not converge: it is the price of the local restoring response that
// keeps a static drop from drifting (docs/vof_solver.md), and it dominates the max error.

#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace {

using namespace sloshkit;

struct Errors {
  double rms = 0.0, max = 0.0, max_heights = 0.0;
  int cells = 0, height_function = 0, neighbour = 0, mixed = 0, centroid = 0, none = 0;
};

Errors sphere_curvature_error(double radius_in_cells, bool inverted) {
  const int n = static_cast<int>(std::ceil(2.0 * radius_in_cells)) + 8;
  const double h = 1.0 / n;
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(n), h);
  const double radius = radius_in_cells * h;
  const Eigen::Vector3d centre =
      Eigen::Vector3d::Constant(0.5) + h * Eigen::Vector3d(0.1234, 0.2718, 0.3141);
  const int levels = radius_in_cells < 7 ? 6 : (radius_in_cells < 14 ? 5 : 4);
  const double sign = inverted ? -1.0 : 1.0; // inverted: a gas bubble, kappa = -2/R
  const std::vector<double> c = vof::volume_fraction_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return sign * ((x - centre).norm() - radius); },
      levels);
  const vof::CurvatureField field = vof::curvature(grid, c);
  const double exact = sign * 2.0 / radius;
  Errors e;
  for (std::size_t i = 0; i < c.size(); ++i) {
    switch (field.method[i]) {
    case vof::CurvatureMethod::none:
      if (c[i] > vof::interface_tolerance && c[i] < 1.0 - vof::interface_tolerance) {
        ++e.none;
      }
      continue;
    case vof::CurvatureMethod::height_function:
      ++e.height_function;
      e.max_heights =
          std::max(e.max_heights, std::abs(field.curvature[i] - exact) / std::abs(exact));
      break;
    case vof::CurvatureMethod::neighbour_average:
      ++e.neighbour;
      break;
    case vof::CurvatureMethod::mixed_heights:
      ++e.mixed;
      break;
    case vof::CurvatureMethod::centroid_fit:
      ++e.centroid;
      break;
    }
    const double relative = std::abs(field.curvature[i] - exact) / std::abs(exact);
    e.rms += relative * relative;
    e.max = std::max(e.max, relative);
    ++e.cells;
  }
  e.rms = std::sqrt(e.rms / std::max(e.cells, 1));
  return e;
}

TEST(CurvatureSphere, HeightFunctionCurvatureConvergesForSpheresAndBubbles) {
  const double radii[3] = {5.0, 10.0, 20.0};
  // The accuracy demand is the observed order (>= 1.5 for the rms and the height-function max,
  // below). The magnitudes are regression guards at about 1.25 times today's error (rms 5.3e-2,
  // 1.6e-2, 3.9e-3; max 0.135, 0.152, 0.102; height-function max 4.9e-2, 2.0e-2, 4.1e-3), not an
  // accuracy bound: the independent reference, the Gerris/Basilisk 2-D figures above (rms 3.1e-3,
  // max 1.3e-2 at D/h 12.8), is 3-5 times smaller, and before the pinned mixed-height fit this
  // code had rms 1.7e-2, 5.3e-3, 1.5e-3 and max 9.5e-2, 3.4e-2, 1.5e-2 (that fit trades them for
  // the static drop's stability, docs/vof_solver.md).
  const double rms_tolerance[3] = {6.5e-2, 2e-2, 5e-3};
  const double max_tolerance[3] = {0.18, 0.18, 0.13};
  const double max_heights_tolerance[3] = {6e-2, 2.5e-2, 5e-3};
  for (const bool inverted : {false, true}) {
    Errors e[3];
    for (int r = 0; r < 3; ++r) {
      e[r] = sphere_curvature_error(radii[r], inverted);
      std::cout << (inverted ? "bubble" : "drop") << " R/h = " << radii[r] << ": " << e[r].cells
                << " interfacial cells (heights " << e[r].height_function << ", neighbour average "
                << e[r].neighbour << ", mixed heights " << e[r].mixed << ", centroid fit "
                << e[r].centroid << ", none " << e[r].none
                << "); relative curvature error rms measured " << e[r].rms << ", tolerance "
                << rms_tolerance[r] << "; max measured " << e[r].max << ", tolerance "
                << max_tolerance[r] << "; max over height-function cells measured "
                << e[r].max_heights << ", tolerance " << max_heights_tolerance[r] << "\n";
      EXPECT_LT(e[r].rms, rms_tolerance[r]);
      EXPECT_LT(e[r].max, max_tolerance[r]);
      EXPECT_LT(e[r].max_heights, max_heights_tolerance[r]);
      EXPECT_EQ(e[r].none, 0);
    }
    const double order_rms = std::log(e[0].rms / e[2].rms) / std::log(4.0);
    const double order_max = std::log(e[0].max / e[2].max) / std::log(4.0);
    const double order_heights = std::log(e[0].max_heights / e[2].max_heights) / std::log(4.0);
    std::cout << (inverted ? "bubble" : "drop") << " observed order R/h 5 -> 20: rms measured "
              << order_rms << ", tolerance >= 1.5; max over height-function cells measured "
              << order_heights << ", tolerance >= 1.5; max over all cells " << order_max << "\n";
    EXPECT_GE(order_rms, 1.5);
    EXPECT_GE(order_heights, 1.5);
  }
}

} // namespace
