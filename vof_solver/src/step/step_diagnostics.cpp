// Blow-up check, momentum, body force and kinetic energy of the flow step; the definitions are in
// step_diagnostics.hpp.

#include "step_diagnostics.hpp"

#include "body_acceleration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace sloshkit::vof::detail {

Eigen::Vector3d total_momentum(const mesher::CutCellGrid& grid, const FaceArray& face_mass,
                               const FaceArray& velocity) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    std::vector<double> slab(static_cast<std::size_t>(n.z()), 0.0);
    const std::size_t per_slab = static_cast<std::size_t>(n.x()) * static_cast<std::size_t>(n.y());
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n.z(); ++k) {
      double sum = 0.0;
      const std::size_t begin = per_slab * static_cast<std::size_t>(k);
      for (std::size_t f = begin; f < begin + per_slab; ++f) {
        sum += face_mass[ue][f] * velocity[ue][f];
      }
      slab[static_cast<std::size_t>(k)] = sum;
    }
    total[e] = ordered_sum(slab, 0.0);
  }
  return total;
}

namespace {

// 1.0 where a value is bad (not finite, or out of range), else 0.0: the scans add these up, which
// vectorises (NaN fails every comparison, |x| < infinity is std::isfinite, and the counts are
// exact).
constexpr double infinity = std::numeric_limits<double>::infinity();

double bad_velocity(double u, double max_velocity) {
  const double speed = std::abs(u);
  return speed <= max_velocity && speed < infinity ? 0.0 : 1.0;
}

double bad_cell(double c, double p) {
  const bool good = (c >= -1e-9) & (c <= 1.0 + 1e-9) & (std::abs(p) < infinity);
  return good ? 0.0 : 1.0;
}

} // namespace

std::string find_bad_value(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                           const FaceArray& velocity, const std::vector<double>& pressure,
                           double max_velocity) {
  // A parallel test first; the ordered search for the first bad value (the message) only on a
  // blow-up.
  double bad_count = 0.0;
  for (const std::vector<double>& u : velocity) {
    const double* speed = u.data();
    const auto count = static_cast<std::ptrdiff_t>(u.size());
#pragma omp parallel for schedule(static) reduction(+ : bad_count)
    for (std::ptrdiff_t f = 0; f < count; ++f) {
      bad_count += bad_velocity(speed[f], max_velocity);
    }
  }
  const double* fraction = c.data();
  const double* p = pressure.data();
  const auto cells = static_cast<std::ptrdiff_t>(grid.cell_count());
#pragma omp parallel for schedule(static) reduction(+ : bad_count)
  for (std::ptrdiff_t n = 0; n < cells; ++n) {
    bad_count += bad_cell(fraction[n], p[n]);
  }
  if (bad_count == 0.0) {
    return {};
  }
  std::ostringstream message;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& u = velocity[static_cast<std::size_t>(d)];
    for (std::size_t f = 0; f < u.size(); ++f) {
      if (bad_velocity(u[f], max_velocity) != 0.0) {
        message << "face velocity " << u[f] << " m/s on face " << f << " normal to axis " << d
                << " (limit " << max_velocity << " m/s)";
        return message.str();
      }
    }
  }
  for (std::size_t n = 0; n < grid.cell_count(); ++n) {
    if (bad_cell(c[n], pressure[n]) == 0.0) {
      continue;
    }
    if (std::isfinite(pressure[n])) {
      message << "volume fraction " << c[n] << " in cell " << n;
    } else {
      message << "pressure " << pressure[n] << " in cell " << n;
    }
    return message.str();
  }
  return {};
}

Eigen::Vector3d total_body_force(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                 const FrameMotion& frame, const std::vector<double>& cell_mass,
                                 const FaceArray& face_mass, const FaceArray& acceleration,
                                 const FaceArray& position_part) {
  Eigen::Vector3d body_force = Eigen::Vector3d::Zero();
  const Eigen::Vector3i& cells = grid.cells;
  if (frame.angular_velocity.squaredNorm() == 0.0 &&
      frame.angular_acceleration.squaredNorm() == 0.0) {
    // Uniform acceleration: the total mass times it (no Coriolis part).
    const double mass = blocked_sum(
        cell_mass.size(), [&](std::size_t c) { return cell_mass[c] > 0.0 ? cell_mass[c] : 0.0; });
    return mass * (frame.gravity - frame.origin_acceleration);
  }
  // Per-slab partial sums added in slab order: the same bits with any thread count.
  std::vector<Eigen::Vector3d> slab(static_cast<std::size_t>(cells.z()), Eigen::Vector3d::Zero());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cells.z(); ++k) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (cell_mass[c] > 0.0) {
          sum += cell_mass[c] * position_acceleration(frame, grid.cell_centre(i, j, k));
        }
      }
    }
    slab[static_cast<std::size_t>(k)] = sum;
  }
  body_force = ordered_sum(slab, body_force);
  if (frame.angular_velocity.squaredNorm() > 0.0) {
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      std::vector<double> face_slab(static_cast<std::size_t>(grid.face_extent(e).z()), 0.0);
      for_each_open_face(grid, mac, e, [&](const OpenFace& face) {
        const double coriolis = acceleration[ue][face.index] - position_part[ue][face.index];
        face_slab[static_cast<std::size_t>(face.k)] += face_mass[ue][face.index] * coriolis;
      });
      body_force[e] = ordered_sum(face_slab, body_force[e]);
    }
  }
  return body_force;
}

ForceAndMoment face_resultant(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                              const FaceArray& face_mass, const FaceArray& acceleration) {
  ForceAndMoment total;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    if (acceleration[ue].size() != face_mass[ue].size()) {
      continue; // a field not computed this step (e.g. no capillary term)
    }
    std::vector<ForceAndMoment> slab(static_cast<std::size_t>(grid.face_extent(e).z()));
    for_each_open_face(grid, mac, e, [&](const OpenFace& face) {
      const double f = face_mass[ue][face.index] * acceleration[ue][face.index];
      if (f == 0.0) {
        return;
      }
      const Eigen::Vector3d force = f * Eigen::Vector3d::Unit(e);
      ForceAndMoment& part = slab[static_cast<std::size_t>(face.k)];
      part.force += force;
      part.moment += face_centre(grid, e, face.i, face.j, face.k).cross(force);
    });
    for (const ForceAndMoment& part : slab) {
      total.force += part.force;
      total.moment += part.moment;
    }
  }
  return total;
}

KineticSummary kinetic_summary(const FaceArray& face_mass, const FaceArray& velocity) {
  KineticSummary summary;
  for (std::size_t e = 0; e < 3; ++e) {
    const std::vector<double>& u = velocity[e];
    const std::vector<double>& m = face_mass[e];
    summary.kinetic_energy +=
        blocked_sum(u.size(), [&](std::size_t f) { return 0.5 * m[f] * u[f] * u[f]; });
  }
  summary.max_velocity = max_abs(velocity);
  return summary;
}

double face_power(const FaceArray* weight, const FaceArray& force, const FaceArray& velocity) {
  double power = 0.0;
  for (std::size_t e = 0; e < 3; ++e) {
    if (force[e].size() != velocity[e].size()) {
      continue; // a force not computed this step (e.g. no capillary term)
    }
    const std::vector<double>& u = velocity[e];
    const std::vector<double>& a = force[e];
    if (weight != nullptr) {
      const std::vector<double>& w = (*weight)[e];
      power += blocked_sum(u.size(), [&](std::size_t f) { return w[f] * a[f] * u[f]; });
    } else {
      power += blocked_sum(u.size(), [&](std::size_t f) { return a[f] * u[f]; });
    }
  }
  return power;
}

} // namespace sloshkit::vof::detail
