// Geometry of the open part of a cut cell, shared by the PLIC plane of a cut cell, the height
// function curvature, the contact angle and the capillary energy: which neighbours are open, and
// the part of a cell polygon on the fluid side of a plane (the cut wall or an interface plane;
// the mesher's one-plane clip).
#pragma once

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/polygon_clip.hpp"

#include <Eigen/Core>

namespace sloshkit::vof::detail {

using mesher::clipped_by_plane;

/// True if the cell p is inside the grid and has open volume.
inline bool open_cell(const mesher::CutCellGrid& grid, const Eigen::Vector3i& p) {
  return (p.array() >= 0).all() && (p.array() < grid.cells.array()).all() &&
         grid.open_volume_fraction[grid.cell_index(p.x(), p.y(), p.z())] > 0.0;
}

} // namespace sloshkit::vof::detail
