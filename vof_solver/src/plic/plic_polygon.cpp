// The PLIC polygon: intersection of the plane n . xi = alpha with the unit cube.
//
// The polygon's vertices are the crossings of the plane with the cube's 12 edges (a convex polygon
// of 3 to 6 vertices); they are ordered by angle about their mean in the plane's own basis, which
// for a convex polygon is its boundary order. Its area-weighted centroid is the fan sum
// sum_t A_t (v0 + v_t + v_{t+1}) / 3 / sum_t A_t.

#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>

namespace sloshkit::vof {

std::vector<Eigen::Vector3d> plane_polygon(const InterfacePlane& plane) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Vector3d& n = plane.normal;
  if (n.lpNorm<1>() == 0.0) {
    return points;
  }
  for (int d = 0; d < 3; ++d) {
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
    for (int corner = 0; corner < 4; ++corner) {
      // The edge along d at (x_t1, x_t2) in {0,1}^2: n_d x_d = alpha - n_t1 x_t1 - n_t2 x_t2.
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p[t1] = corner & 1;
      p[t2] = (corner >> 1) & 1;
      const double rest = plane.alpha - n[t1] * p[t1] - n[t2] * p[t2];
      if (n[d] == 0.0) {
        continue; // parallel edge: it lies in the plane only in degenerate cases, whose
                  // vertices the other edges already supply
      }
      const double x = rest / n[d];
      if (x < 0.0 || x > 1.0) {
        continue;
      }
      p[d] = x;
      const bool duplicate =
          std::any_of(points.begin(), points.end(),
                      [&](const Eigen::Vector3d& q) { return (q - p).squaredNorm() < 1e-24; });
      if (!duplicate) {
        points.push_back(p);
      }
    }
  }
  if (points.size() < 3) {
    points.clear();
    return points;
  }
  const Eigen::Vector3d unit = n.normalized();
  const Eigen::Vector3d helper =
      std::abs(unit.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = unit.cross(helper).normalized();
  const Eigen::Vector3d e2 = unit.cross(e1);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  std::vector<std::pair<double, Eigen::Vector3d>> by_angle;
  by_angle.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d r = p - mean;
    by_angle.emplace_back(std::atan2(r.dot(e2), r.dot(e1)), p);
  }
  std::sort(by_angle.begin(), by_angle.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // (e1, e2, unit) is right handed, so increasing angle is counter-clockwise seen from +unit,
  // i.e. from the gas side.
  for (std::size_t v = 0; v < points.size(); ++v) {
    points[v] = by_angle[v].second;
  }
  return points;
}

Eigen::Vector3d polygon_centroid(const std::vector<Eigen::Vector3d>& polygon) {
  if (polygon.size() < 3) {
    return Eigen::Vector3d::Constant(0.5);
  }
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
    const double a = 0.5 * (polygon[t] - polygon[0]).cross(polygon[t + 1] - polygon[0]).norm();
    weighted += a * (polygon[0] + polygon[t] + polygon[t + 1]) / 3.0;
    area += a;
  }
  if (!(area > 0.0)) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : polygon) {
      mean += p;
    }
    return mean / static_cast<double>(polygon.size());
  }
  return weighted / area;
}

} // namespace sloshkit::vof
