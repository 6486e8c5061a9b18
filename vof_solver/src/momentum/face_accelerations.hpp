#pragma once
// Predictor of the flow step (internal): the face accelerations added to the advected velocity,
//   u*_f = u~_f + dt (F_visc,f / M_f^{n+1} + a_f + beta_f sigma kappa_f (c_R - c_L) / h),
// with the projection's face coefficients beta_f = 1 / rho_f from c^{n+1} (projection.hpp) and
// the height-function curvature kappa of c^{n+1} (balanced-force form: a_f and the capillary term
// sit beside grad p / rho_f on the same face with the same rho_f; Francois et al. 2006, JCP
// 213:141, sec. 3).

#include "mac_geometry.hpp"

namespace sloshkit::vof::detail {

/// Adds dt times the viscous (F_visc,f / M_f^{n+1}, `face_mass` = M^{n+1}), body and capillary
/// accelerations to `velocity` on open faces; `capillary` is null without surface tension (its
/// acceleration, from the curvature of c^{n+1}, comes from surface_tension.hpp).
void predict_velocity(const mesher::CutCellGrid& grid, const MacGeometry& mac, double dt,
                      const FaceArray& viscous_force, const FaceArray& face_mass,
                      const FaceArray& body_acceleration, const FaceArray* capillary,
                      FaceArray& velocity);

} // namespace sloshkit::vof::detail
