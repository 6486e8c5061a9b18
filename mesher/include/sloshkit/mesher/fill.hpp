#pragma once
// Initial liquid regions for a fill ratio, and the per-cell initial liquid fraction.
//
// Settled liquid: the liquid occupies tank ∩ {x : up . (x - centre) <= level}, where up is the unit
// vector opposite to the direction the liquid settles toward (the apparent gravity). The level
// solves V(level) = fill_ratio * V_tank, with V(level) = int rho-profile cross-section areas (exact
// 1-D integrals: along the axis the cross-sections are disks; for any other direction the tank's
// disk at axial s is cut by a chord, area rho^2 acos(t / rho) - t sqrt(rho^2 - t^2)). "Both ends":
// gas in the slab |s| < w normal to the axis at the tank centre, liquid at both ends. Given region:
// the liquid is tank ∩ (a sphere or an axis-aligned box). "Menisci": the zero-g equilibrium of
// "both ends" for a contact angle theta < 90 deg: the gas is a band of the cylinder closed by two
// spherical caps of radius R_m = R / cos(theta), for s < 0 the sphere centred on the axis at
// s = +d, for s >= 0 the one at s = -d, so each cap meets the cylinder wall at theta (Concus &
// Finn, "Capillary surfaces in a cylinder"; the exact cap of docs/benchmarks.md 2.3). Cell
// fraction: c = V(cell ∩ tank ∩ liquid) / V(cell ∩ tank) by adaptive quadrature of exact
// cross-section areas (not point sampling).

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/tank.hpp"

#include <Eigen/Core>

#include <vector>

namespace sloshkit::mesher {

enum class LiquidRegionKind {
  settled,   ///< half-space up . (x - tank centre) <= level
  both_ends, ///< |s| >= gas_half_width (s axial from the tank centre)
  menisci,   ///< (|s| + d)^2 + rho^2 >= R_m^2 (s axial, rho radial from the tank axis)
  sphere,    ///< |x - sphere_centre| <= sphere_radius
  box        ///< box_min <= x <= box_max (body-frame, axis-aligned)
};

/// The liquid region (intersected with the tank). Body-frame coordinates, m.
struct LiquidRegion {
  LiquidRegionKind kind = LiquidRegionKind::settled;
  Eigen::Vector3d up =
      Eigen::Vector3d::UnitZ(); ///< settled: normal pointing into the gas (normalised on use)
  double level = 0.0;           ///< settled: up . (x - tank centre) at the surface
  double gas_half_width = 0.0;  ///< both_ends
  double meniscus_radius = 0.0; ///< menisci: R_m = R / cos(theta), m
  double meniscus_centre_offset = 0.0; ///< menisci: d, m
  Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();
  double sphere_radius = 0.0;
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d box_max = Eigen::Vector3d::Zero();
};

/// Whether a body-frame point is liquid: inside the tank and inside the region.
bool liquid_contains(const Tank& tank, const LiquidRegion& region, const Eigen::Vector3d& point);

/// Result of a settled-level solve.
struct SettledFill {
  LiquidRegion region;
  double level_above_lowest_point = 0.0; ///< m, along `up` from the lowest point of the tank
  double liquid_volume = 0.0;            ///< V(level), m^3, equals the target to 1e-12 relative
  int iterations = 0;
};

/// Liquid settled toward `settling_direction` (any non-zero vector, e.g. the apparent gravity
/// g - a_O), filling `fill_ratio` in (0, 1) of the tank.
SettledFill settled_liquid(const Tank& tank, double fill_ratio,
                           const Eigen::Vector3d& settling_direction);
/// Gas slab at the centre normal to the axis; throws if fill_ratio is outside (0, 1).
LiquidRegion both_ends_liquid(const Tank& tank, double fill_ratio);
/// Liquid at both ends with the equilibrium menisci of `contact_angle` (rad, through the liquid,
/// in (0, pi/2)): the caps' offset d holds the gas (1 - fill_ratio) V_tank in closed form (the gas
/// volume is linear in d). Throws std::invalid_argument if the angle is not below 90 deg, if the
/// gas is too little for two caps, or if the lens does not fit in the cylindrical part.
LiquidRegion menisci_liquid(const Tank& tank, double fill_ratio, double contact_angle);
LiquidRegion sphere_liquid(const Eigen::Vector3d& centre, double radius);
LiquidRegion box_liquid(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner);

/// Exact volume of tank ∩ {up . (x - centre) <= level}, m^3 (`up` need not be normalised).
double volume_below_level(const Tank& tank, const Eigen::Vector3d& up, double level);
/// min and max of up . (x - centre) over the tank (`up` normalised inside).
Eigen::Vector2d level_range(const Tank& tank, const Eigen::Vector3d& up);
/// Volume of tank ∩ region, m^3 (exact integrals; sphere regions by adaptive quadrature to 1e-12).
double liquid_volume(const Tank& tank, const LiquidRegion& region);

/// Per-cell initial liquid fraction c = V(cell ∩ tank ∩ liquid) / V(cell ∩ tank), in [0, 1]; 0 in
/// closed cells. Indexed by grid.cell_index. Deterministic with any thread count.
std::vector<double> initial_liquid_fraction(const Tank& tank, const CutCellGrid& grid,
                                            const LiquidRegion& region);

/// Liquid volume held by a fraction field: sum c * open_volume_fraction * spacing^3, m^3.
double grid_liquid_volume(const CutCellGrid& grid, const std::vector<double>& liquid_fraction);

} // namespace sloshkit::mesher
