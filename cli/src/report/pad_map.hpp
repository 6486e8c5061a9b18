#pragma once
// The pad map of the report: every pressure pad of the case drawn where it sits on the unrolled
// tank wall, coloured by its reading at one instant (the peak time). The wall is laid out in the
// pads' own surface coordinates (vof_solver/pad_pressures.hpp), to scale:
//   lower head | cylinder | upper head
// the heads as the azimuthal equidistant discs about their apexes (radius: the meridian arc from
// apex to tangent line), the cylinder unrolled with the axial position s across and the arc R phi
// down (phi from -pi at the top to pi at the bottom).

#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/table/numeric_csv.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace sloshkit::cli::report {

/// Where the three parts of the wall are drawn, px.
struct PadMapLayout {
  double pixels_per_metre = 0.0;
  double lower_head_radius = 0.0;                         ///< m, meridian arc apex to tangent line
  double upper_head_radius = 0.0;                         ///< m
  double cylinder_length = 0.0;                           ///< m, between the tangent lines
  double circumference = 0.0;                             ///< m, 2 pi R
  Eigen::Vector2d lower_centre = Eigen::Vector2d::Zero(); ///< px, the lower apex
  Eigen::Vector2d cylinder_corner = Eigen::Vector2d::Zero(); ///< px, (s, phi) = (-L/2, -pi)
  Eigen::Vector2d upper_centre = Eigen::Vector2d::Zero();    ///< px, the upper apex
  double width = 0.0;                                        ///< px
  double height = 0.0;                                       ///< px
};

/// The layout for `tank` at about `target_width` px across (std::invalid_argument for an
/// ellipsoidal head, which has no pads).
PadMapLayout pad_map_layout(const mesher::Tank& tank, double target_width);

/// The picture position of a wall point given in surface coordinates, px.
Eigen::Vector2d pad_map_position(const PadMapLayout& layout, const vof::SurfacePoint& point);

/// The map as SVG: `pressures` (Pa, one per pad, same order), each pad a square of its size at
/// its orientation, colour on a diverging scale symmetric about 0 up to the largest |p| (legend in
/// psi and Pa), `caption` above it.
std::string svg_pad_map(const mesher::Tank& tank, const std::vector<vof::PadPatch>& pads,
                        const std::vector<double>& pressures, const std::string& caption);

/// The map of the case in `case_dir` at the peak of its `pads` history (out/pads.csv: time, then
/// one column per pad in Pa): the instant and pad of the largest |p|. Empty, with a note, when the
/// case has no pads or its layout and the history do not match.
std::string load_pad_map(const std::filesystem::path& case_dir, const table::NumericTable& pads,
                         std::vector<std::string>& notes);

} // namespace sloshkit::cli::report
