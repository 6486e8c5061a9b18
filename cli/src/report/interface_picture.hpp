#pragma once
// Pictures of the liquid: the PLIC interface polygons of a snapshot and the tank outline in fixed
// orthographic views, as SVG fragments for the HTML report.
//
// A view is a rotation from the body frame to screen axes (right, up, towards the viewer). The
// tank outline is the projection of the tank as a solid of revolution: the union of the convex
// hulls of consecutive cross-section circles (each piece between two stations is a frustum, whose
// projection is the hull of its two projected circles). The facets are drawn back to front
// (painter's algorithm, by the depth of their centroids), Lambert-shaded by their normal under a
// fixed light, light blue where the viewer sees the liquid surface from the gas (the normal, out
// of the liquid, faces the viewer), dark blue where it looks at the surface through the liquid.

#include "report/interface_snapshots.hpp"

#include "sloshkit/mesher/tank.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace sloshkit::cli::report {

struct View {
  std::string id;          ///< short name used in element ids: "axial", "across", "iso"
  std::string description; ///< e.g. "along the tank axis x (y right, z up)"
  Eigen::Matrix3d to_screen = Eigen::Matrix3d::Identity(); ///< rows: right, up, towards viewer
};

/// Along the tank axis (looking down -axis), across it (looking down -q, the axis to the right)
/// and isometric (towards the viewer (a + p + q) / sqrt 3 in the tank's axes a, p, q).
std::vector<View> tank_views(const mesher::Tank& tank);

/// Pixel mapping of one view, fixed for every snapshot: the tank's projection fits the picture.
struct PictureFrame {
  View view;
  int width = 0;
  int height = 0;
  double scale = 0.0;                               ///< pixels per metre
  Eigen::Vector2d offset = Eigen::Vector2d::Zero(); ///< pixel of the tank centre
  Eigen::Vector3d tank_centre = Eigen::Vector3d::Zero();

  Eigen::Vector3d screen(const Eigen::Vector3d& body_point) const; ///< (x px, y px, depth m)
};

PictureFrame picture_frame(const mesher::Tank& tank, const View& view, int width, int height);

/// The outline as an SVG group with the given id (to be placed in <defs> and drawn with <use>):
/// the hulls stroked, then filled over, so only the outer boundary's stroke stays visible.
std::string tank_outline_group(const mesher::Tank& tank, const PictureFrame& frame,
                               const std::string& id);

struct FacetPicture {
  std::string svg;        ///< an SVG group (<g id=...>) of paths
  std::size_t drawn = 0;  ///< facets drawn
  std::size_t facets = 0; ///< facets in the snapshot
};

/// The CSS of the facets' shade classes (q0, q1, ...), to be placed once in the page.
std::string facet_shade_css();

/// The snapshot's facets as an SVG group with the given id. When the paths would exceed
/// `byte_budget`, the facets of smallest projected area are left out until they fit (`drawn` <
/// `facets` says so).
FacetPicture interface_facets_group(const InterfaceSnapshot& snapshot, const PictureFrame& frame,
                                    const std::string& id, std::size_t byte_budget);

} // namespace sloshkit::cli::report
