// The tank's outline in a view and the pixel mapping that fits it (see interface_picture.hpp):
// cross-section circles at stations clustered towards the heads (cosine spacing, where the
// profile curves), each consecutive pair's projected points wrapped in a convex hull (Andrew's
// monotone chain, Andrew 1979).
#include "report/interface_picture.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sloshkit::cli::report {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kStations = 41;
constexpr int kRingPoints = 32;

// Cross-section circles in the body frame, from the lower to the upper end.
std::vector<std::vector<Eigen::Vector3d>> tank_rings(const mesher::Tank& tank) {
  std::vector<std::vector<Eigen::Vector3d>> rings;
  const double low = tank.lower_end();
  const double high = tank.upper_end();
  for (int i = 0; i < kStations; ++i) {
    const double u = 0.5 * (1.0 - std::cos(kPi * i / (kStations - 1)));
    const double axial = low + u * (high - low);
    // The end stations have radius 0 exactly (flat heads: the profile is the full radius there).
    const double radius = tank.profile_radius(
        std::clamp(axial, low + 1e-9 * (high - low), high - 1e-9 * (high - low)));
    std::vector<Eigen::Vector3d> ring;
    for (int k = 0; k < kRingPoints; ++k) {
      const double angle = 2.0 * kPi * k / kRingPoints;
      ring.push_back(
          tank.to_body(Eigen::Vector3d(axial, radius * std::cos(angle), radius * std::sin(angle))));
    }
    rings.push_back(std::move(ring));
  }
  return rings;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) {
    return points;
  }
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) { // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) {
      --k;
    }
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (auto it = points.rbegin() + 1; it != points.rend(); ++it) { // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], *it) <= 0.0) {
      --k;
    }
    hull[k++] = *it;
  }
  hull.resize(k - 1);
  return hull;
}

} // namespace

PictureFrame picture_frame(const mesher::Tank& tank, const View& view, int width, int height) {
  PictureFrame frame;
  frame.view = view;
  frame.width = width;
  frame.height = height;
  frame.tank_centre = tank.spec().centre;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const auto& ring : tank_rings(tank)) {
    for (const Eigen::Vector3d& p : ring) {
      const Eigen::Vector2d uv = (view.to_screen * (p - frame.tank_centre)).head<2>();
      low = low.cwiseMin(uv);
      high = high.cwiseMax(uv);
    }
  }
  const double margin = 6.0; // pixels around the outline
  frame.scale = std::min((width - 2.0 * margin) / (high.x() - low.x()),
                         (height - 2.0 * margin) / (high.y() - low.y()));
  const Eigen::Vector2d middle = 0.5 * (low + high);
  frame.offset = Eigen::Vector2d(0.5 * width - frame.scale * middle.x(),
                                 0.5 * height + frame.scale * middle.y());
  return frame;
}

std::string tank_outline_group(const mesher::Tank& tank, const PictureFrame& frame,
                               const std::string& id) {
  const std::vector<std::vector<Eigen::Vector3d>> rings = tank_rings(tank);
  std::ostringstream d;
  d << std::fixed << std::setprecision(1);
  for (std::size_t i = 0; i + 1 < rings.size(); ++i) {
    std::vector<Eigen::Vector2d> points;
    for (const auto* ring : {&rings[i], &rings[i + 1]}) {
      for (const Eigen::Vector3d& p : *ring) {
        points.push_back(frame.screen(p).head<2>());
      }
    }
    const std::vector<Eigen::Vector2d> hull = convex_hull(points);
    for (std::size_t k = 0; k < hull.size(); ++k) {
      d << (k == 0 ? "M" : "L") << hull[k].x() << ' ' << hull[k].y();
    }
    d << 'Z';
  }
  // The shape once, drawn twice: stroked, then filled over it, so the inner hull edges are painted
  // over and the outer half of the boundary's stroke stays.
  return "<path id=\"" + id + "-shape\" d=\"" + d.str() + "\"/><g id=\"" + id + "\"><use href=\"#" +
         id + "-shape\" fill=\"none\" stroke=\"#667\" stroke-width=\"2.4\" " +
         "stroke-linejoin=\"round\"/><use href=\"#" + id + "-shape\" fill=\"#f1f3f6\"/></g>";
}

} // namespace sloshkit::cli::report
