#pragma once
// The fluid's mass properties and momenta as the flow solver holds the fluid (docs/equations.md,
// "The fluid's mass properties on the grid"): each cell's mass
//   m_c = (rho_g + (rho_l - rho_g) c) a_v h^3
// (the solver's, mac_geometry.hpp) is a point mass at the cell centre x_c, so that
//   m = sum m_c,   r_c = sum m_c x_c / m,   J_O = sum m_c (|x_c|^2 I - x_c x_c^T)   (about O).
// J_O leaves out each cell's own inertia about its centre (m_c h^2 / 6 per axis for a full cell)
// on purpose: the solver's body forces act on these point masses and its momentum lives on the
// faces, so a fluid that the solver moves rigidly with the tank has the angular momentum J_O w
// exactly on box grids (FluidMomenta below), and J_O is the inertia of that fluid. The continuum
// inertia of the cells' fluid is J_O + sum m_c h^2/6 I for full cells; the difference is the
// midpoint rule's O(h^2) error in the second moments.

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <Eigen/Core>

#include <vector>

namespace sloshkit::vof {

/// m, r_c and J_O of a fluid given by its cell masses (see above).
struct FluidMassProperties {
  double mass = 0.0;                                 ///< kg
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< centre of mass, m from O
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< about O, kg m^2
};

/// m_c per cell of `grid`, kg, from the volume fraction c per cell (gas_density = 0 gives the
/// liquid alone).
std::vector<double> cell_masses(const mesher::CutCellGrid& grid, double liquid_density,
                                double gas_density, const std::vector<double>& volume_fraction);

/// The sums above over the cells of `grid` in (k, j, i) order.
FluidMassProperties fluid_mass_properties(const mesher::CutCellGrid& grid,
                                          const std::vector<double>& cell_mass);

/// The fluid's momentum in B about O (FlowSolver::momenta), the motion relative to B as the
/// solver carries it plus the rigid rotation with the tank as the point masses above have it:
///   P = sum_f M_f u_f e_d + m w x r_c,   L_O = sum_f x_f x M_f u_f e_d + J_O w,
/// on each open face (normal to e_d, between cells L and R) with the face mass M_f = (m_L + m_R)/2.
/// The rigid part is the frozen fluid's own, so the slosh loads (the total less the frozen fluid's)
/// of a fluid at rest in B are zero on any grid. Summed over the faces instead, the rigid part
/// falls short of m w x r_c and J_O w on a cut-cell grid by the wall cells' mass that no face
/// holds (2.6e-2 of J w about x at 6 mm on the SPICEsat tank, first order in h); with the tank
/// 0.15 m off the axis, the liquid's centre-of-mass kinematics then gave 1.15 (3 mm) to 1.18
/// (6 mm) times the radial slosh force of the loads (docs/equations.md).
struct FluidMomenta {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();  ///< P, kg m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero(); ///< L_O, N m s
  double kinetic_energy = 0.0; ///< of the velocity relative to B, sum M_f u_f^2 / 2, J
  /// m, r_c and J_O of the point masses, whose rigid rotation P and L_O hold
  FluidMassProperties mass_properties;
};

} // namespace sloshkit::vof
