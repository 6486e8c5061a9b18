// Clipping the interface facets at the tank wall (see wall_clip.hpp).
#include "report/wall_clip.hpp"

#include <utility>

namespace sloshkit::cli::report {

namespace {

// The outward wall normal at `point`: the gradient of the signed distance by central differences
// (the distance is exact in the meridian plane, so a step far below the cell size is safe).
Eigen::Vector3d wall_normal(const mesher::Tank& tank, const Eigen::Vector3d& point) {
  const double step = 1e-7 * tank.overall_length();
  Eigen::Vector3d gradient;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = step * Eigen::Vector3d::Unit(a);
    gradient(a) = tank.signed_distance(point + e) - tank.signed_distance(point - e);
  }
  return gradient.normalized();
}

// The part of `polygon` with (v - origin) . normal <= 0 (Sutherland-Hodgman, one plane).
std::vector<Eigen::Vector3d> clip_by_plane(const std::vector<Eigen::Vector3d>& polygon,
                                           const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& normal) {
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector3d& a = polygon[k];
    const Eigen::Vector3d& b = polygon[(k + 1) % polygon.size()];
    const double da = (a - origin).dot(normal);
    const double db = (b - origin).dot(normal);
    if (da <= 0.0) {
      kept.push_back(a);
    }
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      kept.push_back(a + da / (da - db) * (b - a));
    }
  }
  return kept;
}

} // namespace

void clip_facets_to_wall(InterfaceSnapshot& snapshot, const mesher::Tank& tank) {
  InterfaceSnapshot clipped;
  clipped.time = snapshot.time;
  for (std::size_t f = 0; f < snapshot.polygons.size(); ++f) {
    std::vector<Eigen::Vector3d>& polygon = snapshot.polygons[f];
    bool outside = false;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : polygon) {
      outside = outside || tank.signed_distance(v) > 0.0;
      centroid += v / static_cast<double>(polygon.size());
    }
    if (outside) {
      const Eigen::Vector3d normal = wall_normal(tank, centroid);
      polygon = clip_by_plane(polygon, centroid - tank.signed_distance(centroid) * normal, normal);
    }
    if (polygon.size() >= 3) {
      clipped.polygons.push_back(std::move(polygon));
      clipped.normals.push_back(snapshot.normals[f]);
    }
  }
  snapshot = std::move(clipped);
}

} // namespace sloshkit::cli::report
