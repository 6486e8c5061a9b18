// Geometry of the open part of a cut cell, shared by the PLIC plane of a cut cell, the height
// function curvature, the contact angle and the capillary energy: which neighbours are open, and
// the part of a cell polygon on the fluid side of a plane (the cut wall or an interface plane).
#pragma once

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace sloshkit::vof::detail {

/// True if the cell p is inside the grid and has open volume.
inline bool open_cell(const mesher::CutCellGrid& grid, const Eigen::Vector3i& p) {
  return (p.array() >= 0).all() && (p.array() < grid.cells.array()).all() &&
         grid.open_volume_fraction[grid.cell_index(p.x(), p.y(), p.z())] > 0.0;
}

/// The part of a convex polygon with m . x <= b, vertex order (orientation) kept: Sutherland &
/// Hodgman 1974 for one plane. Polygon is any list of Eigen::Vector3d with size(), operator[] and
/// push_back (a std::vector, or a fixed-capacity list where clipping must not allocate).
template <class Polygon>
Polygon clipped_by_plane(const Polygon& polygon, const Eigen::Vector3d& m, double b) {
  Polygon out;
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    const Eigen::Vector3d& p = polygon[v];
    const Eigen::Vector3d& q = polygon[(v + 1) % polygon.size()];
    const double dp = m.dot(p) - b;
    const double dq = m.dot(q) - b;
    if (dp <= 0.0) {
      out.push_back(p);
    }
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      out.push_back(p + (dp / (dp - dq)) * (q - p));
    }
  }
  return out;
}

} // namespace sloshkit::vof::detail
