// Blow-up check, momentum, body force and kinetic energy of the flow step; the definitions are in
// step_diagnostics.hpp.

#include "step_diagnostics.hpp"

#include "body_acceleration.hpp"

#include <algorithm>
#include <cmath>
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

std::string find_bad_value(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                           const FaceArray& velocity, const std::vector<double>& pressure,
                           double max_velocity) {
  std::ostringstream message;
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& u = velocity[static_cast<std::size_t>(d)];
    for (std::size_t f = 0; f < u.size(); ++f) {
      if (!std::isfinite(u[f]) || std::abs(u[f]) > max_velocity) {
        message << "face velocity " << u[f] << " m/s on face " << f << " normal to axis " << d
                << " (limit " << max_velocity << " m/s)";
        return message.str();
      }
    }
  }
  for (std::size_t n = 0; n < grid.cell_count(); ++n) {
    if (!std::isfinite(c[n]) || c[n] < -1e-9 || c[n] > 1.0 + 1e-9) {
      message << "volume fraction " << c[n] << " in cell " << n;
      return message.str();
    }
    if (!std::isfinite(pressure[n])) {
      message << "pressure " << pressure[n] << " in cell " << n;
      return message.str();
    }
  }
  return {};
}

Eigen::Vector3d total_body_force(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                 const FrameMotion& frame, const std::vector<double>& cell_mass,
                                 const FaceArray& face_mass, const FaceArray& acceleration) {
  Eigen::Vector3d body_force = Eigen::Vector3d::Zero();
  const Eigen::Vector3i& cells = grid.cells;
  if (frame.angular_velocity.squaredNorm() == 0.0 &&
      frame.angular_acceleration.squaredNorm() == 0.0) {
    // Uniform acceleration: the total mass times it (no Coriolis part).
    double mass = 0.0;
    for (double m : cell_mass) {
      mass += m > 0.0 ? m : 0.0;
    }
    return mass * (frame.gravity - frame.origin_acceleration);
  }
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (cell_mass[c] > 0.0) {
          body_force += cell_mass[c] * position_acceleration(frame, grid.cell_centre(i, j, k));
        }
      }
    }
  }
  if (frame.angular_velocity.squaredNorm() > 0.0) {
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      for_each_open_face(
          grid, mac, e,
          [&](const OpenFace& face) {
            const double coriolis =
                acceleration[ue][face.index] -
                position_acceleration(frame, face_centre(grid, e, face.i, face.j, face.k))[e];
            body_force[e] += face_mass[ue][face.index] * coriolis;
          },
          false); // one sum in a fixed order
    }
  }
  return body_force;
}

KineticSummary kinetic_summary(const FaceArray& face_mass, const FaceArray& velocity) {
  KineticSummary summary;
  for (std::size_t e = 0; e < 3; ++e) {
    for (std::size_t f = 0; f < velocity[e].size(); ++f) {
      summary.kinetic_energy += 0.5 * face_mass[e][f] * velocity[e][f] * velocity[e][f];
      summary.max_velocity = std::max(summary.max_velocity, std::abs(velocity[e][f]));
    }
  }
  return summary;
}

double face_power(const FaceArray* weight, const FaceArray& force, const FaceArray& velocity) {
  double power = 0.0;
  for (std::size_t e = 0; e < 3; ++e) {
    if (force[e].size() != velocity[e].size()) {
      continue; // a force not computed this step (e.g. no capillary term)
    }
    for (std::size_t f = 0; f < velocity[e].size(); ++f) {
      const double w = weight != nullptr ? (*weight)[e][f] : 1.0;
      power += w * force[e][f] * velocity[e][f];
    }
  }
  return power;
}

} // namespace sloshkit::vof::detail
