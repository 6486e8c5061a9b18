#pragma once
// The fluid's momentum and angular momentum about O as the solver carries them (internal; the
// definition is FluidMomenta in sloshkit/vof_solver/fluid_mass.hpp).

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/fluid_mass.hpp"

namespace sloshkit::vof::detail {

/// P, L_O and the kinetic energy of `velocity` (relative to B) in a frame turning at `w`, with the
/// masses `cell_mass` (m_c), summed in a fixed order whatever the thread count (the faces of each
/// direction per k slab, in parallel, the slabs in order; then the cells in (k, j, i) order).
FluidMomenta fluid_momenta(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                           const std::vector<double>& cell_mass, const FaceArray& velocity,
                           const Eigen::Vector3d& w);

} // namespace sloshkit::vof::detail
