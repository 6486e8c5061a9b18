// Gravity and the rotating-frame accelerations on the MAC faces; the Coriolis operator and its
// Cayley step are stated in body_acceleration.hpp.

#include "body_acceleration.hpp"

#include "parallel_copy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sloshkit::vof::detail {
namespace {

// Index distance from a cell's lower to its upper face normal to d, and from a cell to its
// neighbour along d (the layouts of CutCellGrid::face_index and cell_index).
struct Strides {
  std::size_t face[3];
  std::size_t cell[3];
  explicit Strides(const mesher::CutCellGrid& grid) {
    const auto nx = static_cast<std::size_t>(grid.cells.x());
    const auto ny = static_cast<std::size_t>(grid.cells.y());
    face[0] = 1;
    face[1] = nx;
    face[2] = nx * ny;
    cell[0] = 1;
    cell[1] = nx;
    cell[2] = nx * ny;
  }
};

// One pass of the Cayley iteration m <- u + tau C m: (C m)_f = -(2 w x (m_L U_L + m_R U_R))_e /
// (m_L + m_R) on open faces, U_c the cell means of m (closed faces carry 0), and the update of m
// in the same loop over the faces (the faces read only the cell momenta of the pass start, so m
// can be overwritten there). Returns max_f |m_new - m_old| (a max: the same with any thread
// count).
double cayley_pass(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                   const Eigen::Vector3d& two_w, double tau, const std::vector<double>& cell_mass,
                   const Strides& strides, const FaceArray& velocity,
                   std::vector<Eigen::Vector3d>& cell_momentum, FaceArray& midpoint) {
  const Eigen::Vector3i& cells = grid.cells;
  cell_momentum.resize(grid.cell_count());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[c] > 0.0)) {
          continue; // no open face reads a closed cell
        }
        Eigen::Vector3d u = Eigen::Vector3d::Zero();
        for (int d = 0; d < 3; ++d) {
          const auto ud = static_cast<std::size_t>(d);
          const std::size_t lower = grid.face_index(d, i, j, k);
          u[d] = 0.5 * (midpoint[ud][lower] + midpoint[ud][lower + strides.face[ud]]);
        }
        cell_momentum[c] = cell_mass[c] * u; // m_c U_c
      }
    }
  }
  double change = 0.0;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    std::vector<double>& m = midpoint[ue];
    const std::vector<double>& u = velocity[ue];
#pragma omp parallel for schedule(static) reduction(max : change)
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const std::size_t f = grid.face_index(e, i, j, k);
          double next = 0.0;
          if (mac.open[ue][f]) {
            const std::size_t right = grid.cell_index(i, j, k);
            const std::size_t left = right - strides.cell[ue];
            const Eigen::Vector3d momentum = cell_momentum[left] + cell_momentum[right];
            const double coriolis =
                -two_w.cross(momentum)[e] / (cell_mass[left] + cell_mass[right]);
            next = u[f] + tau * coriolis;
          }
          change = std::max(change, std::abs(next - m[f]));
          m[f] = next;
        }
      }
    }
  }
  return change;
}

} // namespace

void compute_face_body_acceleration(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                    const FrameMotion& frame, const FaceArray& velocity,
                                    const std::vector<double>& cell_mass, double dt,
                                    FaceArray& acceleration, FaceArray* position_part) {
  // Without rotation a(x) is the uniform g - a_O (the same bits as position_acceleration).
  const bool uniform = frame.angular_velocity.squaredNorm() == 0.0 &&
                       frame.angular_acceleration.squaredNorm() == 0.0;
  const Eigen::Vector3d uniform_acceleration = frame.gravity - frame.origin_acceleration;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    std::vector<double>& out = acceleration[ue];
    out.resize(grid.face_count(e)); // every entry written below (0 on walls)
    auto closed = [&](std::size_t f) { out[f] = 0.0; };
    if (uniform) {
      const double a = uniform_acceleration[e];
      for_each_face(
          grid, mac, e, [&](const OpenFace& face) { out[face.index] = a; }, closed);
      continue;
    }
    for_each_face(
        grid, mac, e,
        [&](const OpenFace& face) {
          out[face.index] =
              position_acceleration(frame, face_centre(grid, e, face.i, face.j, face.k))[e];
        },
        closed);
  }
  if (position_part != nullptr) {
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      parallel_copy(acceleration[ue], (*position_part)[ue]);
    }
  }
  const double spin = frame.angular_velocity.norm();
  if (!(spin > 0.0)) {
    return;
  }
  const double scale = max_abs(velocity);
  if (!(scale > 0.0)) {
    return;
  }
  if (!(spin * dt < 0.5)) {
    throw std::invalid_argument("Coriolis step: |w| dt = " + std::to_string(spin * dt) +
                                " rad; the frame may turn by at most 0.5 rad per flow step");
  }
  // Midpoint m of the Cayley step: m = u + tau C m, iterated from m = u; the error contracts by
  // tan(|w| dt) per pass, stop at round-off of the velocity scale.
  const double tau = std::tan(spin * dt) / (2.0 * spin);
  const Eigen::Vector3d two_w = 2.0 * frame.angular_velocity;
  const Strides strides(grid);
  std::vector<Eigen::Vector3d> cell_momentum;
  FaceArray midpoint = velocity;
  constexpr int max_passes = 100;
  for (int pass = 0;; ++pass) {
    const double change =
        cayley_pass(grid, mac, two_w, tau, cell_mass, strides, velocity, cell_momentum, midpoint);
    if (change <= 4e-16 * scale) {
      break;
    }
    if (pass == max_passes) {
      throw std::runtime_error("Coriolis step: the Cayley iteration did not converge in " +
                               std::to_string(max_passes) + " passes (last change " +
                               std::to_string(change) +
                               " m/s, |w| dt = " + std::to_string(spin * dt) + ")");
    }
  }
  // u^+ - u^n = 2 (m - u^n).
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const auto count = static_cast<std::ptrdiff_t>(acceleration[ue].size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t m = 0; m < count; ++m) {
      const auto f = static_cast<std::size_t>(m);
      if (mac.open[ue][f]) {
        acceleration[ue][f] += 2.0 * (midpoint[ue][f] - velocity[ue][f]) / dt;
      }
    }
  }
}

double max_position_acceleration(const mesher::CutCellGrid& grid, const FrameMotion& frame) {
  double largest = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    Eigen::Vector3d r = grid.origin;
    for (int d = 0; d < 3; ++d) {
      if ((corner >> d) & 1) {
        r[d] += grid.spacing * grid.cells[d];
      }
    }
    largest = std::max(largest, position_acceleration(frame, r).norm());
  }
  return largest;
}

} // namespace sloshkit::vof::detail
