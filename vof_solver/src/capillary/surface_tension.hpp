#pragma once
// Balanced-force surface tension on the MAC faces (internal).
//
//   a_f = sigma kappa_f (c_R - c_L) / h * beta_f,   beta_f = 1 / rho_f
//
// (Brackbill et al. 1992 CSF force sigma kappa grad c; balanced-force discretisation of Francois
// et al. 2006, JCP 213:141, eq. 17-19, and Popinet 2009, JCP 228:5838, sec. 2.2.) The face gradient
// of c uses the same two-cell stencil and the same beta_f as the pressure correction
// u -= dt beta_f (p_R - p_L) / h in the projection, so a pressure p = sigma kappa c + const
// balances the capillary force exactly: with a uniform curvature the discrete equilibrium is at
// rest up to the Poisson tolerance. kappa_f is the mean of the curvatures of the two adjacent cells
// that are interfacial (the one that is, if only one is; 0 if neither), kappa = div n with n out of
// the liquid, so a liquid sphere of radius R has kappa = 2/R and the pressure inside is 2 sigma / R
// higher.

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/height_function.hpp"

#include <vector>

namespace sloshkit::vof::detail {

/// Capillary acceleration sigma kappa_f (grad c)_f beta_f, m/s^2, on every open face (0 on closed
/// faces); `beta` the projection's face coefficients 1/rho_f, `curvature` from vof::curvature(c).
void compute_surface_tension_acceleration(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                          const std::vector<double>& c,
                                          const CurvatureField& curvature, double surface_tension,
                                          const FaceArray& beta, FaceArray& acceleration);

} // namespace sloshkit::vof::detail
