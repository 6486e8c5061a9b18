#pragma once
// Advection phase of the flow step (internal): the three split VOF sweeps of c (Weymouth & Yue
// 2010; vof_advection.hpp) and, with the same mass fluxes, the mass-momentum consistent transport
// of the face momentum (Arrufat et al. 2021; momentum_transport.hpp).

#include "mac_geometry.hpp"
#include "momentum_transport.hpp"

#include "sloshkit/vof_solver/fluid_state.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <array>
#include <vector>

namespace sloshkit::vof::detail {

/// Work arrays of the phase, kept across steps to avoid reallocation.
struct AdvectionWork {
  std::vector<double> liquid_flux;
  std::vector<double> mass_flux;
  std::vector<double> cell_mass;
  FaceArray mass_after;
  FaceArray scratch;
};

struct AdvectionResult {
  WallExchange wall_exchange;    ///< momentum handed to the walls' half cells over the sweeps
  double vof_seconds = 0.0;      ///< PLIC reconstruction and c sweeps
  double momentum_seconds = 0.0; ///< mass fluxes, masses and momentum transport
};

/// Advances c (c^n in, c^{n+1} out; `indicator` its cell-centred indicator, `merging` updated
/// with it) and the face velocity (u^n in `velocity` and in
/// `velocity_step_start`, u~ out) through the sweeps in `order`; `face_mass` holds M^n on entry and
/// M^{n+1} on return, `cell_mass` of `work` the cell masses of c^{n+1}. Throws
/// std::invalid_argument when a sweep is rejected (Courant number above 0.5, flow into closed
/// cells or through the domain boundary).
AdvectionResult advect_fluid(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const SweepMerging& merging, const std::vector<double>& indicator,
                             const Fluids& fluids, const std::array<int, 3>& order, double dt,
                             const FaceArray& velocity_step_start, std::vector<double>& c,
                             FaceArray& velocity, FaceArray& face_mass, AdvectionWork& work);

} // namespace sloshkit::vof::detail
