// Pressure pads on the tank wall: surface coordinates on the exact tank surface, the SPICEsat pad
// layout and the area-weighted wall-pressure mean per pad (definitions in pad_pressures.hpp).
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include "body_acceleration.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace sloshkit::vof {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Angle wrapped into (-pi, pi].
double wrapped(double angle) {
  double a = std::fmod(angle + kPi, 2.0 * kPi);
  if (a <= 0.0) {
    a += 2.0 * kPi;
  }
  return a - kPi;
}

/// Meridian geometry of one head in the head's (rho, z) half plane, z above the tangent plane.
struct Meridian {
  mesher::HeadKind kind = mesher::HeadKind::flat;
  double crown = 0.0;     ///< L
  double knuckle = 0.0;   ///< r
  double a = 0.0;         ///< knuckle centre radius
  double c = 0.0;         ///< crown centre below the tangent plane
  double tangency = 0.0;  ///< beta_t: crown angle from the axis at the knuckle tangency
  double crown_arc = 0.0; ///< L beta_t
  double length = 0.0;    ///< apex to tangent line
};

Meridian meridian_of(const mesher::Tank& tank, mesher::TankEnd end) {
  const mesher::HeadGeometry& head = tank.head(end);
  Meridian m;
  m.kind = head.kind;
  switch (head.kind) {
  case mesher::HeadKind::flat:
    m.length = tank.radius();
    return m;
  case mesher::HeadKind::hemispherical:
    m.crown = head.crown_radius;
    m.tangency = 0.5 * kPi;
    m.crown_arc = m.crown * m.tangency;
    m.length = m.crown_arc;
    return m;
  case mesher::HeadKind::torispherical:
    m.crown = head.crown_radius;
    m.knuckle = head.knuckle_radius;
    m.a = head.knuckle_centre_radius;
    m.c = head.crown_centre_offset;
    m.tangency = std::atan2(m.a, m.c);
    m.crown_arc = m.crown * m.tangency;
    m.length = m.crown_arc + m.knuckle * (0.5 * kPi - m.tangency);
    return m;
  case mesher::HeadKind::ellipsoidal:
    break;
  }
  throw std::invalid_argument("pad pressures: pads on an ellipsoidal head are not available "
                              "(allowed head kinds: torispherical, hemispherical, flat)");
}

/// Arc length from the apex of the wall point nearest to (rho, z).
double arc_from_apex(const Meridian& m, double rho, double z) {
  if (m.kind == mesher::HeadKind::flat) {
    return rho;
  }
  const double beta = std::atan2(rho, z + m.c);
  if (beta <= m.tangency || m.knuckle == 0.0) {
    return m.crown * beta;
  }
  const double psi = std::atan2(rho - m.a, z);
  return m.crown_arc + m.knuckle * (std::min(psi, 0.5 * kPi) - m.tangency);
}

/// (rho, z) of the wall point at arc length sigma from the apex.
Eigen::Vector2d meridian_point(const Meridian& m, double sigma) {
  if (m.kind == mesher::HeadKind::flat) {
    return {sigma, 0.0};
  }
  if (sigma <= m.crown_arc) {
    const double beta = sigma / m.crown;
    return {m.crown * std::sin(beta), m.crown * std::cos(beta) - m.c};
  }
  const double psi = m.tangency + (sigma - m.crown_arc) / m.knuckle;
  return {m.a + m.knuckle * std::sin(psi), m.knuckle * std::cos(psi)};
}

/// Offset of a surface point from a pad centre in the pad's edge directions.
Eigen::Vector2d pad_offset(const mesher::Tank& tank, const PadPatch& pad, const SurfacePoint& p) {
  Eigen::Vector2d d = p.coordinates - pad.centre.coordinates;
  if (pad.centre.part == WallPart::cylinder) {
    const double big_r = tank.radius();
    d.y() = big_r * wrapped(p.coordinates.y() / big_r - pad.centre.coordinates.y() / big_r);
  }
  const Eigen::Vector2d e1(std::cos(pad.orientation), std::sin(pad.orientation));
  const Eigen::Vector2d e2(-e1.y(), e1.x());
  return {e1.dot(d), e2.dot(d)};
}

} // namespace

SurfacePoint surface_coordinates(const mesher::Tank& tank, const Eigen::Vector3d& point) {
  const Eigen::Vector3d local = tank.to_local(point);
  const double s = local.x();
  const double rho = std::hypot(local.y(), local.z());
  const double phi = std::atan2(local.z(), local.y());
  const double half = 0.5 * tank.spec().straight_length;
  SurfacePoint p;
  if (std::abs(s) <= half) {
    p.part = WallPart::cylinder;
    p.coordinates = {s, tank.radius() * phi};
    return p;
  }
  const mesher::TankEnd end = s > 0.0 ? mesher::TankEnd::upper : mesher::TankEnd::lower;
  p.part = s > 0.0 ? WallPart::upper_head : WallPart::lower_head;
  const double sigma = arc_from_apex(meridian_of(tank, end), rho, std::abs(s) - half);
  p.coordinates = {sigma * std::cos(phi), sigma * std::sin(phi)};
  return p;
}

Eigen::Vector3d surface_position(const mesher::Tank& tank, const SurfacePoint& point) {
  const double half = 0.5 * tank.spec().straight_length;
  if (point.part == WallPart::cylinder) {
    const double phi = point.coordinates.y() / tank.radius();
    return tank.to_body(Eigen::Vector3d(point.coordinates.x(), tank.radius() * std::cos(phi),
                                        tank.radius() * std::sin(phi)));
  }
  const bool upper = point.part == WallPart::upper_head;
  const Meridian m = meridian_of(tank, upper ? mesher::TankEnd::upper : mesher::TankEnd::lower);
  const double sigma = point.coordinates.norm();
  const double phi = std::atan2(point.coordinates.y(), point.coordinates.x());
  const Eigen::Vector2d rz = meridian_point(m, sigma);
  const double s = (upper ? 1.0 : -1.0) * (half + rz.y());
  return tank.to_body(Eigen::Vector3d(s, rz.x() * std::cos(phi), rz.x() * std::sin(phi)));
}

double head_meridian_length(const mesher::Tank& tank, mesher::TankEnd end) {
  return meridian_of(tank, end).length;
}

std::vector<PadPatch> make_pad_layout(const mesher::Tank& tank, const PadLayout& layout) {
  if (layout.pads_per_strip < 1 || !(layout.size > 0.0) || layout.wall_strips < 0 ||
      !(layout.wall_pitch > 0.0) || !(layout.cap_pitch > 0.0)) {
    throw std::invalid_argument("pad layout: pads_per_strip >= 1, wall_strips >= 0 and size, "
                                "wall_pitch, cap_pitch > 0 are required");
  }
  const int n = layout.pads_per_strip;
  const double half_size = 0.5 * layout.size;
  std::vector<PadPatch> pads;
  const double half = 0.5 * tank.spec().straight_length;
  const double first = layout.wall_axial_start;
  const double last = first + (n - 1) * layout.wall_pitch;
  if (layout.wall_strips > 0 && (first - half_size < -half || last + half_size > half)) {
    throw std::invalid_argument(
        "pad layout: the wall strips span s = " + std::to_string(first - half_size) + " to " +
        std::to_string(last + half_size) + " m; allowed: within the straight part, +-" +
        std::to_string(half) + " m from the tank centre");
  }
  for (int strip = 0; strip < layout.wall_strips; ++strip) {
    const double phi = wrapped(layout.wall_first_angle + 2.0 * kPi * strip / layout.wall_strips);
    for (int j = 0; j < n; ++j) {
      PadPatch pad;
      pad.name = "pad_" + std::to_string(strip) + "_" + std::to_string(j);
      pad.centre.part = WallPart::cylinder;
      pad.centre.coordinates = {first + j * layout.wall_pitch, tank.radius() * phi};
      pad.size = layout.size;
      pads.push_back(pad);
    }
  }
  if (layout.cap_strips) {
    const double reach = 0.5 * (n - 1) * layout.cap_pitch + half_size;
    const mesher::TankEnd ends[] = {mesher::TankEnd::lower, mesher::TankEnd::upper};
    for (int e = 0; e < 2; ++e) {
      const double length = head_meridian_length(tank, ends[e]);
      if (reach > length) {
        throw std::invalid_argument("pad layout: a cap strip reaches " + std::to_string(reach) +
                                    " m of arc from the apex; allowed: up to the head's meridian "
                                    "length " +
                                    std::to_string(length) + " m");
      }
      const int strip = layout.wall_strips + e;
      for (int j = 0; j < n; ++j) {
        const double t = (j - 0.5 * (n - 1)) * layout.cap_pitch;
        PadPatch pad;
        pad.name = "pad_" + std::to_string(strip) + "_" + std::to_string(j);
        pad.centre.part = e == 0 ? WallPart::lower_head : WallPart::upper_head;
        pad.centre.coordinates = {t * std::cos(layout.cap_angle), t * std::sin(layout.cap_angle)};
        pad.orientation = layout.cap_angle;
        pad.size = layout.size;
        pads.push_back(pad);
      }
    }
  }
  return pads;
}

PadSampler::PadSampler(const mesher::CutCellGrid& grid, const mesher::Tank& tank,
                       std::vector<PadPatch> pads)
    : pads_(std::move(pads)) {
  struct Candidate {
    std::size_t cell;
    SurfacePoint surface;
    double area;
    WallCell geometry;
  };
  std::vector<Candidate> wall;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (!(grid.wall_area[c] > 0.0) || !(grid.open_volume_fraction[c] > 0.0)) {
          continue;
        }
        wall.push_back({c,
                        surface_coordinates(tank, grid.wall_centroid[c]),
                        grid.wall_area[c],
                        {grid.cell_centre(i, j, k), grid.wall_centroid[c]}});
      }
    }
  }
  if (wall.empty()) {
    throw std::invalid_argument("pad pressures: the grid has no cut wall cells (pads need the "
                                "tank's cut-cell grid)");
  }
  for (const PadPatch& pad : pads_) {
    if (!(pad.size > 0.0)) {
      throw std::invalid_argument("pad pressures: pad '" + pad.name + "' has size <= 0");
    }
    PadFootprint footprint;
    footprint.centre = surface_position(tank, pad.centre);
    std::vector<WallCell> geometry;
    double total = 0.0;
    for (const Candidate& w : wall) {
      if (w.surface.part != pad.centre.part) {
        continue;
      }
      const Eigen::Vector2d d = pad_offset(tank, pad, w.surface);
      if (std::abs(d.x()) <= 0.5 * pad.size && std::abs(d.y()) <= 0.5 * pad.size) {
        footprint.cells.push_back(w.cell);
        footprint.weights.push_back(w.area);
        geometry.push_back(w.geometry);
        total += w.area;
      }
    }
    if (footprint.cells.empty()) {
      // Grid coarser than the pad: the wall cell nearest to the pad centre stands for it.
      double best = std::numeric_limits<double>::infinity();
      const Candidate* nearest = nullptr;
      for (const Candidate& w : wall) {
        const double distance = (w.geometry.wall_centroid - footprint.centre).squaredNorm();
        if (distance < best) {
          best = distance;
          nearest = &w;
        }
      }
      footprint.cells.push_back(nearest->cell);
      footprint.weights.push_back(nearest->area);
      geometry.push_back(nearest->geometry);
      total = nearest->area;
      footprint.nearest_cell = true;
    }
    for (std::size_t n = 0; n < footprint.weights.size(); ++n) {
      footprint.weights[n] /= total;
      footprint.sampled_centroid += footprint.weights[n] * geometry[n].wall_centroid;
    }
    footprints_.push_back(std::move(footprint));
    cell_geometry_.push_back(std::move(geometry));
  }
}

std::vector<double> PadSampler::mean_pressures(const FluidState& state, const Fluids& fluids,
                                               const FrameMotion& motion) const {
  std::vector<double> mean(pads_.size(), 0.0);
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    const PadFootprint& footprint = footprints_[p];
    double sum = 0.0;
    for (std::size_t n = 0; n < footprint.cells.size(); ++n) {
      const std::size_t c = footprint.cells[n];
      if (c >= state.pressure.size() || c >= state.volume_fraction.size()) {
        throw std::invalid_argument("pad pressures: the state does not belong to the sampler's "
                                    "grid");
      }
      const WallCell& cell = cell_geometry_[p][n];
      const double density = fluids.gas_density + (fluids.liquid_density - fluids.gas_density) *
                                                      state.volume_fraction[c];
      const double wall_pressure =
          state.pressure[c] + density * detail::position_acceleration(motion, cell.centre)
                                            .dot(cell.wall_centroid - cell.centre);
      sum += footprint.weights[n] * wall_pressure;
    }
    mean[p] = sum;
  }
  return mean;
}

} // namespace sloshkit::vof
