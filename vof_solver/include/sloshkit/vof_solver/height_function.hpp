#pragma once
// Interface curvature from generalised height functions (Popinet 2009, JCP 228:5838, sec. 3-4).
//
// kappa = div n (n the unit normal out of the liquid), so a liquid sphere of radius R has
// kappa = 2/R > 0. Heights along the direction closest to the normal give kappa from filtered
// second-order differences of the 3x3 heights; where they are missing, interface positions from
// heights in all three directions are fitted by a paraboloid pinned to the cell's PLIC centroid;
// then the mean of the neighbours' curvatures; then a paraboloid through the neighbouring PLIC
// centroids (order and reasons in src/capillary/height_function.cpp).

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <cstdint>
#include <vector>

namespace sloshkit::vof {

/// How the curvature of a cell was obtained.
enum class CurvatureMethod : std::uint8_t {
  none = 0,              ///< not an interfacial cell (kappa = 0)
  height_function = 1,   ///< 3x3 consistent heights along one direction
  neighbour_average = 2, ///< mean of the heights / mixed-heights curvatures of the 3x3x3 block
  mixed_heights = 3,     ///< paraboloid through heights of all directions and the own centroid
  centroid_fit = 4,      ///< paraboloid through PLIC polygon centroids (3x3x3, else 5x5x5)
};

struct CurvatureField {
  std::vector<double> curvature;       ///< per cell, 1/m; 0 in non-interfacial cells
  std::vector<CurvatureMethod> method; ///< per cell
};

/// Curvature of every interfacial cell (interface_tolerance < c < 1 - interface_tolerance) of c.
/// Closed cells count as copies of the nearest open value along a column (zero normal gradient
/// across cut walls: no contact angle); columns outside the grid box are mirrored across the box
/// walls.
CurvatureField curvature(const mesher::CutCellGrid& grid, const std::vector<double>& c);

/// The same with the static contact angle `contact_angle` (rad, measured in the liquid, [0, pi])
/// on all walls: contact-cell normals rotated to the angle, ghost values and ghost heights across
/// the walls from the contact planes (contact_angle.hpp, docs/contact_angle.md). At exactly 90
/// degrees the box walls are mirrored as in the overload above (the exact ghost there).
CurvatureField curvature(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                         double contact_angle);

} // namespace sloshkit::vof
