// Cell masses and the mass properties of the fluid on the grid; the definitions are in
// sloshkit/vof_solver/fluid_mass.hpp.

#include "sloshkit/vof_solver/fluid_mass.hpp"

#include "mac_geometry.hpp"

#include <stdexcept>

namespace sloshkit::vof {

std::vector<double> cell_masses(const mesher::CutCellGrid& grid, double liquid_density,
                                double gas_density, const std::vector<double>& volume_fraction) {
  if (volume_fraction.size() != grid.cell_count()) {
    throw std::invalid_argument("cell_masses: need one volume fraction per cell");
  }
  std::vector<double> mass;
  detail::compute_cell_masses(grid, volume_fraction, liquid_density, gas_density, mass);
  return mass;
}

FluidMassProperties fluid_mass_properties(const mesher::CutCellGrid& grid,
                                          const std::vector<double>& cell_mass) {
  FluidMassProperties p;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const double m = cell_mass[grid.cell_index(i, j, k)];
        if (m == 0.0) {
          continue; // a closed cell: its terms are zeros, which leave the sums unchanged
        }
        const Eigen::Vector3d r = grid.cell_centre(i, j, k);
        p.mass += m;
        first_moment += m * r;
        p.inertia += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
      }
    }
  }
  if (p.mass > 0.0) {
    p.centre = first_moment / p.mass;
  }
  return p;
}

} // namespace sloshkit::vof
