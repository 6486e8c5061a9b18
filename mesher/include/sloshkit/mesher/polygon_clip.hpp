#pragma once
// The part of a convex polygon on one side of a line (2D) or of a plane (3D): Sutherland &
// Hodgman 1974 for one clipping plane. Used by the liquid fill's tank cross-sections and by the
// solver's cut-cell polygons (the cut wall, the interface plane).

#include <cstddef>

namespace sloshkit::mesher {

/// The part of `polygon` with normal . x <= offset, vertex order (orientation) kept. Polygon is a
/// list of Eigen vectors with size(), operator[] and push_back: a std::vector, or a
/// fixed-capacity list where clipping must not allocate.
template <class Polygon, class Point>
Polygon clipped_by_plane(const Polygon& polygon, const Point& normal, double offset) {
  Polygon out;
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    const Point& p = polygon[v];
    const Point& q = polygon[(v + 1) % polygon.size()];
    const double dp = normal.dot(p) - offset;
    const double dq = normal.dot(q) - offset;
    if (dp <= 0.0) {
      out.push_back(p);
    }
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) {
      out.push_back(p + (dp / (dp - dq)) * (q - p));
    }
  }
  return out;
}

} // namespace sloshkit::mesher
