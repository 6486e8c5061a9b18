#pragma once
// Body acceleration of the fluid in the body frame B, evaluated on the MAC faces (internal).
//
//   a(r, u) = g - [a_O + w' x r + w x (w x r)] - 2 w x u        (docs/equations.md)
//
// r is the position from the origin O of B (the grid lives in B coordinates, so r = x). The
// position-dependent part is evaluated at each face centre and enters the momentum equation as
// rho_f a_f next to the pressure gradient (1/rho_f) grad p on the same face with the same rho_f:
// the balanced-force form, in which a hydrostatic (or steadily rotating) state is an exact
// discrete equilibrium whenever rho_f a_f is a discrete gradient.
//
// Coriolis term (docs/vof_solver.md, "Coriolis term"): a linear operator C on the face velocities,
// built through the cells so that it does no work for any density field and any cut geometry,
//   U_c = (u_lower + u_upper) / 2 per axis (cell velocity),  F_c = -m_c 2 w x U_c (cell force),
//   F_f = (F_L,e + F_R,e) / 2 on face f normal to e,        (C u)_f = F_f / M_f,
// so sum_f M_f v_f (C u)_f = -sum_c m_c V_c . (2 w x U_c) is antisymmetric in (u, v). It is
// integrated over the step by the Cayley transform
//   u^+ = (I - tau C)^{-1} (I + tau C) u^n,   tau = tan(|w| dt) / (2 |w|),
// which is an exact rotation in the mass-weighted norm (kinetic energy conserved to round-off)
// and, for a uniform velocity (C u = -2 w x u), turns it about w by exactly 2 |w| dt: the inertial
// oscillation without phase or amplitude error. The Cayley system is solved by the fixed-point
// iteration of its midpoint m = u^n + tau C m (contraction factor <= tan(|w| dt)); the face
// acceleration returned is (u^+ - u^n) / dt, applied with the other explicit terms.

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/frame_motion.hpp"

namespace sloshkit::vof::detail {

/// g - a_O - w' x r - w x (w x r): the acceleration of a fluid particle at rest in B, m/s^2.
/// Inline: it is evaluated per cell and per face in the step's diagnostics and wall loads.
inline Eigen::Vector3d position_acceleration(const FrameMotion& frame, const Eigen::Vector3d& r) {
  const Eigen::Vector3d& w = frame.angular_velocity;
  const Eigen::Vector3d centripetal = w.cross(w.cross(r));
  const Eigen::Vector3d euler = frame.angular_acceleration.cross(r);
  return frame.gravity - frame.origin_acceleration - euler - centripetal;
}

/// Normal component on every open face (0 on wall faces), m/s^2, of the position part of a at the
/// face centre plus the Coriolis increment (u^+ - u^n) / dt of the Cayley step above, from the
/// step-start velocity `velocity` and cell masses `cell_mass` (kg). Throws std::invalid_argument
/// for |w| dt >= 0.5 (a rotation of the frame by more than half a radian per step). With
/// `position_part`, that holds the position part alone afterwards (the loads take the Coriolis
/// part as the difference, without evaluating a(r) on every face again).
void compute_face_body_acceleration(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                    const FrameMotion& frame, const FaceArray& velocity,
                                    const std::vector<double>& cell_mass, double dt,
                                    FaceArray& acceleration, FaceArray* position_part = nullptr);

/// max over the grid's bounding box of |g - a_O - w' x r - w x (w x r)|, m/s^2 (corners bound it).
double max_position_acceleration(const mesher::CutCellGrid& grid, const FrameMotion& frame);

} // namespace sloshkit::vof::detail
