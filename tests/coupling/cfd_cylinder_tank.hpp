#pragma once
// The zero-g cylinder tank of the CFD-in-the-loop validation tests: an upright circular cylinder
// (axis z) on the hand-built FAVOR grid of the flow-solver tests (ns_test_grids.hpp), moved to
// sit off the body origin O, filled with water to a flat interface under air.

#include "ns_test_grids.hpp"

#include "sloshkit/vof_solver/fluid_state.hpp"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace sloshkit::coupling::test {

struct CylinderTank {
  double radius = 0.02;                                    ///< R, m
  double height = 0.05;                                    ///< of the tank, m
  double depth = 0.04;                                     ///< liquid depth h, m
  int cells_per_radius = 8;                                ///< R / cell edge
  Eigen::Vector3d bottom_centre = Eigen::Vector3d::Zero(); ///< from O, m

  /// The grid with the tank's bottom centre at bottom_centre (every position shifted).
  mesher::CutCellGrid grid() const {
    mesher::CutCellGrid g = vof::test::make_upright_cylinder_grid(radius, height, cells_per_radius);
    g.origin += bottom_centre;
    for (std::size_t c = 0; c < g.cell_count(); ++c) {
      if (g.wall_area[c] > 0.0) {
        g.wall_centroid[c] += bottom_centre;
      }
    }
    return g;
  }
  /// Liquid below the flat interface z = bottom_centre.z + depth.
  std::vector<double> flat_liquid(const mesher::CutCellGrid& g) const {
    const double level = bottom_centre.z() + depth;
    return vof::test::liquid_from_level_set(
        g, [&](const Eigen::Vector3d& x) { return x.z() - level; });
  }
  /// Liquid under the zero-g equilibrium meniscus of contact angle `theta` (< 90 deg, measured in
  /// the liquid): the spherical cap of radius R / cos(theta) whose contact line is at
  /// bottom_centre.z + depth (docs/benchmarks.md 2.3).
  std::vector<double> meniscus_liquid(const mesher::CutCellGrid& g, double theta) const {
    const double cap_radius = radius / std::cos(theta);
    const double cap_depth = cap_radius * (1.0 - std::sin(theta));
    const Eigen::Vector3d centre =
        bottom_centre + Eigen::Vector3d(0.0, 0.0, depth - cap_depth + cap_radius);
    return vof::test::liquid_from_level_set(
        g, [&](const Eigen::Vector3d& x) { return cap_radius - (x - centre).norm(); });
  }
  /// Wetted wall area over liquid volume of the flat fill, 1/m: (2 pi R h + pi R^2) / (pi R^2 h).
  double wetted_area_per_volume() const { return 2.0 / radius + 1.0 / depth; }
};

/// Water and air at 20 C with water's surface tension (0.0728 N/m) and the given contact angle.
inline vof::Fluids water_air_capillary(double contact_angle) {
  vof::Fluids fluids;
  fluids.surface_tension = 0.0728;
  fluids.contact_angle = contact_angle;
  return fluids;
}

} // namespace sloshkit::coupling::test
