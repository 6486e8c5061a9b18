#pragma once
// Explicit viscous force on the MAC face control volumes (internal).
//
//   F_f = integral over the staggered control volume of div(mu (grad u + grad u^T))
//       = sum over its six faces of tau_e. n A,  tau_ee = 2 mu_c du_e/dx_e at cell centres,
//         tau_ed = mu_edge (du_e/dx_d + du_d/dx_e) at cell edges,
// the conservative MAC form of the variable-viscosity stress (e.g. Tryggvason, Scardovelli &
// Zaleski, "Direct Numerical Simulations of Gas-Liquid Multiphase Flows", CUP 2011, sec. 3.4).
// mu_c = c mu_l + (1-c) mu_g; mu_edge is the harmonic mean of the open cells around the edge (it
// keeps the shear stress continuous across the interface and stops a gas face from seeing liquid
// viscosity). Walls are staircased at wall faces: no-slip puts u = 0 on the wall edge (one-sided
// difference over h/2), free slip sets the wall shear to zero.
//
// Time-step bound. F = C u with C the force coefficients (N s/m), and the explicit step is
// u <- u + dt M^-1 C u, M the diagonal of face masses. With no-slip walls C is symmetric (each
// edge stress enters the two faces it couples with the same mu_edge h) and negative semi-definite
// (minus the Hessian of the discrete dissipation, the wall edges adding only to the diagonal), so
// M^-1 C is similar to the symmetric M^-1/2 C M^-1/2 and its eigenvalues are real and <= 0. The
// step is stable while dt |lambda| <= 2 for all of them, and Gershgorin's theorem on the scaled
// matrix bounds |lambda| by its largest absolute row sum
//   R_f = sum_j |C_fj| / sqrt(M_f M_j)   (j = f and every face velocity the stresses of f read),
// so dt <= 2 / max_f R_f. On the uniform grid R_f = 24 mu / (rho h^2), the exact spectral radius
// (the gradient modes). A small cut-cell face has a small M_f but neighbours of ordinary mass: its
// row is nearly C_ff / M_f, the eigenvalue it carries, so the bound follows the true step limit
// there instead of doubling it as sum_j |C_fj| / M_f would. A free-slip wall edge drops the
// shear of the face beside it but not of the face across it, which makes C non-symmetric there;
// R_f remains the Gershgorin radius of those rows but the bound is no longer a proof.

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/fluid_state.hpp"

namespace sloshkit::vof::detail {

/// Cell viscosities from c, Pa s.
void compute_cell_viscosity(const std::vector<double>& c, const Fluids& fluids,
                            std::vector<double>& viscosity);

/// Edge viscosities: edge_viscosity[a] on the cell edges parallel to axis a (extent cells + 1
/// across a, cells along a), harmonic mean of the open cells around each edge. `fluidity` is
/// work space (1 / mu per cell), kept by the caller so that it is not allocated every step.
void compute_edge_viscosity(const mesher::CutCellGrid& grid,
                            const std::vector<double>& cell_viscosity,
                            std::vector<double>& fluidity, FaceArray& edge_viscosity);

/// 1 / sqrt(M_f) of the face masses `face_mass` (0 on wall faces, M_f = 0), 1/sqrt(kg).
void compute_inverse_root_masses(const FaceArray& face_mass, FaceArray& inverse_root_mass);

/// F_f (N) on every open face from `velocity`; 0 on wall faces. Returns max_f R_f (1/s), the
/// bound above on the spectral radius of the explicit operator for the face masses whose
/// 1 / sqrt(M_f) is `inverse_root_mass`, from the same pass: the step is stable for
/// dt <= 2 / max_f R_f.
double compute_viscous_force(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const std::vector<double>& cell_viscosity,
                             const FaceArray& edge_viscosity, WallCondition wall,
                             const FaceArray& velocity, const FaceArray& inverse_root_mass,
                             FaceArray& force);

} // namespace sloshkit::vof::detail
