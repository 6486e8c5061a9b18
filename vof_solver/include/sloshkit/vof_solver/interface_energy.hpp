#pragma once
// Capillary free energy of a two-phase state in a walled container,
//
//   E_sigma = sigma A_lg - sigma cos(theta) A_wet                                          (1)
//
// (A_lg the liquid-gas interface area, A_wet the wall area wetted by the liquid, theta the static
// contact angle measured in the liquid; Young's relation sigma_sg - sigma_sl = sigma cos(theta)
// makes (1) the surface free energy up to a constant, de Gennes, Brochard-Wyart & Quere 2004,
// "Capillarity and Wetting Phenomena", ch. 1). With the kinetic energy K, the total E = K +
// E_sigma of an isothermal viscous flow with a static contact angle does not increase:
// dE/dt = -(viscous dissipation) <= 0. A discrete solution whose E grows is being driven by
// numerical (parasitic) forces; that is the diagnostic this measures.
//
// Discrete areas: A_lg sums the PLIC polygons (contact planes in contact cells,
// contact_angle.hpp), each clipped to the fluid side of the cell's cut-wall plane; A_wet sums,
// per open cell, the cut-wall patch (grid.wall_area) times the fraction of the patch plane inside
// the cube that lies on the liquid side of the cell's plane, and the faces towards closed cells
// or the domain boundary (aperture times h^2) times their liquid fraction. Pure cells count their
// walls as wholly wet or dry. The areas are first-order accurate near walls (a planar patch per cut
// cell); what matters for the diagnostic is that they are continuous functions of c.

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <vector>

namespace sloshkit::vof {

struct InterfaceEnergy {
  double interface_area = 0.0;   ///< A_lg, m^2
  double wetted_wall_area = 0.0; ///< A_wet, m^2
  double total_wall_area = 0.0;  ///< wall area of all open cells, m^2
  double surface_energy = 0.0;   ///< sigma (A_lg - cos(theta) A_wet), J
};

/// Eq. (1) for the volume fractions c on `grid`; surface_tension >= 0 (N/m), contact_angle in
/// [0, pi] (rad), else std::invalid_argument.
InterfaceEnergy interface_energy(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                 double surface_tension, double contact_angle);

} // namespace sloshkit::vof
