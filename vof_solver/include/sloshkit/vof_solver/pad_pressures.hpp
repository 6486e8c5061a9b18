#pragma once
// Pressure pads on the tank wall (the SPICEsat liquid sensing suite, docs/equations.md "Sensors and
// sizing"): square patches defined on the exact tank surface, each read as the area-weighted mean
// of the wall pressure over the cut-cell wall patches whose centroids fall inside it,
//   p_pad = sum_c A_c p_w,c / sum_c A_c,   p_w,c = p_c + rho_c a(x_c) . (x_w,c - x_c),
// with A_c the cell's wall area, x_w,c its wall centroid, x_c the cell centre and
// a = g - a_O - w' x r - w x (w x r) the body acceleration (the cell's hydrostatic gradient
// carries the centre pressure to the wall, as in the wall loads, wall_loads.hpp). A pad whose
// patch holds no wall centroid (grid spacing comparable to the pad) reads the wall cell whose
// centroid is nearest to the pad centre. The pressure is the solver's (zero volume-weighted mean
// over the tank: an incompressible flow fixes it up to a constant); readings relative to a tare
// are formed by the caller.
//
// Surface coordinates (u, v) of a wall point, in metres on the exact surface:
//  * cylinder: u = s (axial position from the tank centre), v = R phi, phi the azimuth about the
//    axis measured from body axis (axis + 1) % 3 towards (axis + 2) % 3, in (-pi, pi];
//  * heads: the azimuthal equidistant map about the apex, (u, v) = sigma (cos phi, sin phi),
//    sigma the meridian arc length from the apex (crown: L beta; knuckle: L beta_t + r (psi -
//    beta_t), beta the crown angle from the axis, beta_t = atan2(a, c) at the tangency, psi the
//    knuckle angle). Torispherical, hemispherical and flat heads.
// A pad is the square |e1 . d| <= size/2, |e2 . d| <= size/2 with d = (u, v) - centre and
// e1 = (cos orientation, sin orientation), e2 = e1 rotated by 90 degrees (v wrapped on the
// cylinder).

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/fluid_state.hpp"
#include "sloshkit/vof_solver/frame_motion.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace sloshkit::vof {

/// The part of the tank wall a point or pad lies on.
enum class WallPart { cylinder, lower_head, upper_head };

struct SurfacePoint {
  WallPart part = WallPart::cylinder;
  Eigen::Vector2d coordinates = Eigen::Vector2d::Zero(); ///< (u, v), m (see the file comment)
};

/// Surface coordinates of the wall point nearest to `point` (body frame, m; inside or near the
/// wall). Throws std::invalid_argument for an ellipsoidal head (no closed-form arc length).
SurfacePoint surface_coordinates(const mesher::Tank& tank, const Eigen::Vector3d& point);
/// The body-frame point on the exact tank surface with the given surface coordinates.
Eigen::Vector3d surface_position(const mesher::Tank& tank, const SurfacePoint& point);
/// Meridian arc length from a head's apex to its tangent line, m.
double head_meridian_length(const mesher::Tank& tank, mesher::TankEnd end);

/// One square pad on the tank surface.
struct PadPatch {
  std::string name;         ///< e.g. "pad_0_3" (strip 0, pad 3)
  SurfacePoint centre;      ///< pad centre
  double orientation = 0.0; ///< rad: direction of the first edge in the (u, v) plane
  double size = 0.005;      ///< edge length, m
};

/// The strips of the SPICEsat suite: `wall_strips` strips along the straight part at azimuths
/// wall_first_angle + k 2 pi / wall_strips (dividing the cylinder into sectors), pad j of a strip
/// centred at s = wall_axial_start + j wall_pitch; with cap_strips one strip across each head
/// through its apex along azimuth cap_angle, pad j at signed arc length (j - (n - 1)/2) cap_pitch
/// from the apex. Strips are numbered wall strips first, then lower head, then upper head.
struct PadLayout {
  int pads_per_strip = 16;
  double size = 0.005; ///< m
  int wall_strips = 6;
  double wall_first_angle = 0.0;   ///< rad
  double wall_axial_start = -0.06; ///< m, centre of pad 0 from the tank centre along +axis
  double wall_pitch = 0.008;       ///< m between pad centres
  bool cap_strips = true;
  double cap_angle = 0.0;   ///< rad, direction of the cap strips
  double cap_pitch = 0.005; ///< m of arc length between pad centres
};

/// The pads of a layout; throws std::invalid_argument (naming the strip and what is allowed) when
/// a pad leaves its wall part (the straight section, or the head within its meridian length).
std::vector<PadPatch> make_pad_layout(const mesher::Tank& tank, const PadLayout& layout);

/// Which wall cells a pad averages over.
struct PadFootprint {
  std::vector<std::size_t> cells;                   ///< cell indices of the wall patches used
  std::vector<double> weights;                      ///< their wall areas / the total (sum 1)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); ///< pad centre on the surface, m
  Eigen::Vector3d sampled_centroid = Eigen::Vector3d::Zero(); ///< area-weighted wall centroid
  bool nearest_cell = false; ///< true: no centroid in the patch, the nearest wall cell is used
};

/// Samples the pads of a tank on its cut-cell grid. Built once; cheap to evaluate.
class PadSampler {
 public:
  /// Throws std::invalid_argument when the grid has no cut wall cells or a pad is malformed.
  PadSampler(const mesher::CutCellGrid& grid, const mesher::Tank& tank, std::vector<PadPatch> pads);

  /// Mean wall pressure of each pad, Pa, in the order of pads(). `motion` is the frame motion the
  /// state's pressure belongs to (for the wall extrapolation).
  std::vector<double> mean_pressures(const FluidState& state, const Fluids& fluids,
                                     const FrameMotion& motion) const;

  const std::vector<PadPatch>& pads() const { return pads_; }
  const std::vector<PadFootprint>& footprints() const { return footprints_; }

 private:
  struct WallCell {
    Eigen::Vector3d centre;
    Eigen::Vector3d wall_centroid;
  };
  std::vector<PadPatch> pads_;
  std::vector<PadFootprint> footprints_;
  std::vector<std::vector<WallCell>> cell_geometry_; ///< per pad, per footprint cell
};

} // namespace sloshkit::vof
