// Fixed views of the tank and the interface facets drawn in them (see interface_picture.hpp).
// Facet paths use integer pixels and relative moves ("M12 34l3 -4l-2 5z"), about 6 bytes per
// vertex; consecutive facets of one shade share a <path> whose class (facet_shade_css) gives its
// colour; a stroke of the fill colour closes the hairline cracks that rounding leaves between
// neighbours.
#include "report/interface_picture.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace sloshkit::cli::report {

namespace {

const char kAxisNames[] = {'x', 'y', 'z'};

// Lambert shading under a light from the upper left front of the screen, with an ambient floor so
// that facets edge-on to the light stay visible; quantised to a few levels so that neighbours
// share a colour (and a path).
constexpr int kShadeLevels = 8;

// The shade class of a facet: 0..kShadeLevels-1 seen from the gas, the next kShadeLevels seen
// through the liquid.
int shade_class(const Eigen::Vector3d& screen_normal) {
  static const Eigen::Vector3d light = Eigen::Vector3d(-0.35, 0.55, 0.76).normalized();
  const double lambert = std::abs(screen_normal.normalized().dot(light));
  const int level = std::min(kShadeLevels - 1, static_cast<int>(lambert * kShadeLevels));
  return screen_normal.z() > 0.0 ? level : kShadeLevels + level;
}

} // namespace

std::string facet_shade_css() {
  std::string css;
  for (int c = 0; c < 2 * kShadeLevels; ++c) {
    const double intensity = 0.45 + 0.55 * (c % kShadeLevels + 0.5) / kShadeLevels;
    // Liquid surface seen from the gas: light blue; seen through the liquid: dark blue.
    const std::array<double, 3> base = c < kShadeLevels ? std::array<double, 3>{110.0, 175.0, 235.0}
                                                        : std::array<double, 3>{25.0, 70.0, 150.0};
    char colour[8];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", static_cast<int>(base[0] * intensity),
                  static_cast<int>(base[1] * intensity), static_cast<int>(base[2] * intensity));
    css += ".q" + std::to_string(c) + "{fill:" + colour + ";stroke:" + colour + "}";
  }
  return css + "g.facets path{stroke-width:.6}";
}

std::vector<View> tank_views(const mesher::Tank& tank) {
  const int a = tank.axis_index();
  const int p = (a + 1) % 3;
  const int q = (a + 2) % 3;
  const Eigen::Vector3d ea = Eigen::Vector3d::Unit(a);
  const Eigen::Vector3d ep = Eigen::Vector3d::Unit(p);
  const Eigen::Vector3d eq = Eigen::Vector3d::Unit(q);
  const auto name = [](int axis) { return std::string(1, kAxisNames[axis]); };
  std::vector<View> views(3);
  views[0].id = "axial";
  views[0].description = "along the tank axis (" + name(p) + " right, " + name(q) + " up)";
  views[0].to_screen << ep.transpose(), eq.transpose(), ea.transpose();
  views[1].id = "across";
  views[1].description = "across the axis (" + name(a) + " right, " + name(p) + " up)";
  views[1].to_screen << ea.transpose(), ep.transpose(), eq.transpose();
  const Eigen::Vector3d towards = (ea + ep + eq).normalized();
  const Eigen::Vector3d up = (eq - eq.dot(towards) * towards).normalized();
  const Eigen::Vector3d right = up.cross(towards);
  views[2].id = "iso";
  views[2].description = "isometric (" + name(q) + " up)";
  views[2].to_screen << right.transpose(), up.transpose(), towards.transpose();
  return views;
}

Eigen::Vector3d PictureFrame::screen(const Eigen::Vector3d& body_point) const {
  const Eigen::Vector3d s = view.to_screen * (body_point - tank_centre);
  return {offset.x() + scale * s.x(), offset.y() - scale * s.y(), s.z()};
}

FacetPicture interface_facets_group(const InterfaceSnapshot& snapshot, const PictureFrame& frame,
                                    const std::string& id, std::size_t byte_budget) {
  struct Facet {
    double depth = 0.0;
    double area = 0.0; // projected, square pixels
    int shade = 0;
    std::string path;
  };
  std::vector<Facet> facets;
  for (std::size_t f = 0; f < snapshot.polygons.size(); ++f) {
    const std::vector<Eigen::Vector3d>& polygon = snapshot.polygons[f];
    if (polygon.size() < 3) {
      continue;
    }
    Facet facet;
    std::vector<Eigen::Vector2i> pixels;
    for (const Eigen::Vector3d& p : polygon) {
      const Eigen::Vector3d s = frame.screen(p);
      facet.depth += s.z() / static_cast<double>(polygon.size());
      pixels.emplace_back(static_cast<int>(std::lround(s.x())),
                          static_cast<int>(std::lround(s.y())));
    }
    for (std::size_t k = 0; k < pixels.size(); ++k) { // shoelace
      const Eigen::Vector2i& a = pixels[k];
      const Eigen::Vector2i& b = pixels[(k + 1) % pixels.size()];
      facet.area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    facet.area = std::abs(facet.area);
    facet.path = "M" + std::to_string(pixels[0].x()) + " " + std::to_string(pixels[0].y());
    for (std::size_t k = 1; k < pixels.size(); ++k) {
      const Eigen::Vector2i step = pixels[k] - pixels[k - 1];
      if (step != Eigen::Vector2i::Zero()) {
        facet.path += "l" + std::to_string(step.x()) + " " + std::to_string(step.y());
      }
    }
    facet.path += "z";
    const Eigen::Vector3d normal = frame.view.to_screen * snapshot.normals[f];
    facet.shade = shade_class(normal);
    facets.push_back(std::move(facet));
  }
  // The largest `count` facets (by projected area), drawn back to front.
  std::vector<std::size_t> by_area(facets.size());
  std::iota(by_area.begin(), by_area.end(), 0);
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](std::size_t a, std::size_t b) { return facets[a].area > facets[b].area; });
  const auto draw = [&](std::size_t count) {
    std::vector<std::size_t> back_to_front(by_area.begin(),
                                           by_area.begin() + static_cast<std::ptrdiff_t>(count));
    std::stable_sort(back_to_front.begin(), back_to_front.end(), [&](std::size_t a, std::size_t b) {
      return facets[a].depth < facets[b].depth;
    });
    std::string svg = "<g id=\"" + id + "\" class=\"facets\">";
    int shade = -1;
    for (const std::size_t f : back_to_front) {
      if (facets[f].shade != shade) {
        svg += (shade < 0 ? "" : "\"/>");
        shade = facets[f].shade;
        svg += "<path class=\"q" + std::to_string(shade) + "\" d=\"";
      }
      svg += facets[f].path;
    }
    return svg + (shade < 0 ? "" : "\"/>") + "</g>";
  };
  FacetPicture picture;
  picture.facets = facets.size();
  picture.drawn = facets.size();
  picture.svg = draw(picture.drawn);
  while (picture.svg.size() > byte_budget && picture.drawn > 0) {
    // Shrink in proportion to the excess (and by at least one facet).
    const double fraction =
        0.97 * static_cast<double>(byte_budget) / static_cast<double>(picture.svg.size());
    picture.drawn = std::min(
        picture.drawn - 1, static_cast<std::size_t>(fraction * static_cast<double>(picture.drawn)));
    picture.svg = draw(picture.drawn);
  }
  return picture;
}

} // namespace sloshkit::cli::report
