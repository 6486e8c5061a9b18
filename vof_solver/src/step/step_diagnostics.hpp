#pragma once
// Checks and diagnostics of the flow step (internal): blow-up detection, the fluid's momentum
// P = sum_f M_f u_f, its kinetic energy sum_f M_f u_f^2 / 2, and the body force on the fluid,
//   F_body = sum_c m_c a(x_c) + sum_f M_f (a_f - a(x_f) . e_f) e_f,
// the position-dependent acceleration on the cell masses plus the Coriolis part on the face
// unknowns, for the momentum balance F_body - (P^{n+1} - P^n) / dt (body_acceleration.hpp).

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/frame_motion.hpp"

#include <string>
#include <vector>

namespace sloshkit::vof::detail {

/// sum_f M_f u_f per axis, kg m/s, summed per slab in slab order (the same bits with any thread
/// count).
Eigen::Vector3d total_momentum(const mesher::CutCellGrid& grid, const FaceArray& face_mass,
                               const FaceArray& velocity);

/// The first non-finite or runaway value (|u| > max_velocity, c outside [0, 1] by more than 1e-9,
/// non-finite p), described for the error message; empty if none.
std::string find_bad_value(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                           const FaceArray& velocity, const std::vector<double>& pressure,
                           double max_velocity);

/// F_body as above, N: `cell_mass` and `face_mass` of c^{n+1}, `acceleration` the face body
/// accelerations of the step and `position_part` their position part
/// (compute_face_body_acceleration), whose difference is the Coriolis part.
Eigen::Vector3d total_body_force(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                 const FrameMotion& frame, const std::vector<double>& cell_mass,
                                 const FaceArray& face_mass, const FaceArray& acceleration,
                                 const FaceArray& position_part);

struct KineticSummary {
  double kinetic_energy = 0.0; ///< J
  double max_velocity = 0.0;   ///< max |u_f|, m/s
};
/// Sums in fixed blocks (blocked_sum): the same bits with any thread count.
KineticSummary kinetic_summary(const FaceArray& face_mass, const FaceArray& velocity);

/// Resultant of a face acceleration field on the face masses: F = sum_f M_f a_f e_f, N, and its
/// moment about the body origin, sum_f x_f x (M_f a_f e_f), N m (x_f the face centre), summed per
/// slab in slab order (the same bits with any thread count).
struct ForceAndMoment {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};
ForceAndMoment face_resultant(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                              const FaceArray& face_mass, const FaceArray& acceleration);

/// sum_f weight_f force_f velocity_f over all faces (weight: face masses for an acceleration,
/// empty for a force), summed in fixed blocks: the power of a face force field, W.
double face_power(const FaceArray* weight, const FaceArray& force, const FaceArray& velocity);

} // namespace sloshkit::vof::detail
