#pragma once
// Exact plane geometry of disk cross-sections: a disk of radius rho centred at the origin (a tank
// cross-section in its transverse coordinates p, q) against rectangles, half-planes and segments.

#include <Eigen/Core>

#include <vector>

namespace sloshkit::mesher::detail {

/// Axis-aligned rectangle [p0, p1] x [q0, q1].
struct Rectangle {
  double p0 = 0.0, p1 = 0.0, q0 = 0.0, q1 = 0.0;
};

/// Area and first moments (int p dA, int q dA) of rect ∩ disk(rho).
struct AreaMoments {
  double area = 0.0, moment_p = 0.0, moment_q = 0.0;
};
/// Closed form: integrate the chord [max(q0, -w), min(q1, w)], w = sqrt(rho^2 - p^2), over p with
/// breakpoints where w = |q0| or |q1|; antiderivatives of w, p w, w^2 are elementary.
AreaMoments rectangle_disk(const Rectangle& rect, double rho);

/// Length of [lo, hi] ∩ [a, b].
inline double overlap(double lo, double hi, double a, double b) {
  const double l = lo > a ? lo : a;
  const double h = hi < b ? hi : b;
  return h > l ? h - l : 0.0;
}

/// Arc of the circle |x| = rho inside the rectangle: total angle, int cos, int sin over the arc.
struct ArcMoments {
  double angle = 0.0, integral_cos = 0.0, integral_sin = 0.0;
};
ArcMoments circle_in_rectangle(const Rectangle& rect, double rho);

/// Distances from the origin at which a growing circle changes how it meets the rectangle: corner
/// distances and the distances of edge lines whose foot point lies on the edge.
void rectangle_critical_radii(const Rectangle& rect, std::vector<double>& radii);
/// Smallest and largest distance from the origin to a point of the rectangle.
double rectangle_min_distance(const Rectangle& rect);
double rectangle_max_distance(const Rectangle& rect);

/// Area of (convex polygon, counter-clockwise) ∩ disk(rho), exact: sum over edges of the signed
/// area of triangle(origin, edge) ∩ disk, a triangle part inside the circle and a sector outside.
double polygon_disk_area(const std::vector<Eigen::Vector2d>& polygon, double rho);
/// Area of a polygon (shoelace).
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);

} // namespace sloshkit::mesher::detail
