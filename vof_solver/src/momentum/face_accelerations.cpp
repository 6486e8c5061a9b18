// The predictor velocity; the equation is in face_accelerations.hpp.

#include "face_accelerations.hpp"

namespace sloshkit::vof::detail {

void predict_velocity(const mesher::CutCellGrid& grid, const MacGeometry& mac, double dt,
                      const FaceArray& viscous_force, const FaceArray& face_mass,
                      const FaceArray& body_acceleration, const FaceArray* capillary,
                      FaceArray& velocity) {
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const std::vector<unsigned char>& open = mac.open[ue];
    const auto faces = static_cast<std::ptrdiff_t>(grid.face_count(e));
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t n = 0; n < faces; ++n) {
      const auto f = static_cast<std::size_t>(n);
      if (open[f]) {
        const double capillary_acceleration = capillary != nullptr ? (*capillary)[ue][f] : 0.0;
        velocity[ue][f] += dt * (viscous_force[ue][f] / face_mass[ue][f] +
                                 body_acceleration[ue][f] + capillary_acceleration);
      }
    }
  }
}

} // namespace sloshkit::vof::detail
