// Gravity and the rotating-frame accelerations on the MAC faces; see body_acceleration.hpp.

#include "body_acceleration.hpp"

#include <algorithm>

namespace sloshkit::vof::detail {

void compute_face_body_acceleration(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                    const FrameMotion& frame, const FaceArray& velocity,
                                    FaceArray& acceleration) {
  const Eigen::Vector3d two_w = 2.0 * frame.angular_velocity;
  const bool rotating = frame.angular_velocity.squaredNorm() > 0.0;
  // Without rotation a(x) is the uniform g - a_O (the same bits as position_acceleration).
  const bool uniform = !rotating && frame.angular_acceleration.squaredNorm() == 0.0;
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
          double a = position_acceleration(frame, face_centre(grid, e, face.i, face.j, face.k))[e];
          if (rotating) {
            // Velocity vector at the face: own component, the others averaged from the four d
            // faces of the two adjacent cells.
            Eigen::Vector3d u = Eigen::Vector3d::Zero();
            u[e] = velocity[ue][face.index];
            const Eigen::Vector3i right(face.i, face.j, face.k);
            const Eigen::Vector3i left = right - Eigen::Vector3i::Unit(e);
            for (int d = 0; d < 3; ++d) {
              if (d == e) {
                continue;
              }
              const auto ud = static_cast<std::size_t>(d);
              const Eigen::Vector3i step = Eigen::Vector3i::Unit(d);
              double sum = 0.0;
              for (const Eigen::Vector3i& c : {left, right}) {
                const Eigen::Vector3i up = c + step;
                sum += velocity[ud][grid.face_index(d, c.x(), c.y(), c.z())] +
                       velocity[ud][grid.face_index(d, up.x(), up.y(), up.z())];
              }
              u[d] = 0.25 * sum;
            }
            a -= two_w.cross(u)[e];
          }
          out[face.index] = a;
        },
        closed);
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
