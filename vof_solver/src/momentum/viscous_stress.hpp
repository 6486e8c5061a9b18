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
// difference over h/2), free slip sets the wall shear to zero. The explicit Euler step is stable
// for dt <= viscous_safety / (2 max_f D_f), D_f the diagonal of the operator (Gershgorin bound).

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

/// F_f (N) on every open face from `velocity`; 0 on wall faces. Returns the largest diagonal of
/// the explicit operator, max_f D_f (1/s; D_f = the velocity coefficient of F_f / M_f for the face
/// masses `face_mass`), from the same pass: the step is stable for dt <= safety / (2 max_f D_f).
double compute_viscous_force(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const std::vector<double>& cell_viscosity,
                             const FaceArray& edge_viscosity, WallCondition wall,
                             const FaceArray& velocity, const FaceArray& face_mass,
                             FaceArray& force);

} // namespace sloshkit::vof::detail
