#pragma once
// Advection phase of the flow step (internal): the split VOF sweeps of c (Weymouth & Yue 2010;
// vof_advection.hpp) in Strang's symmetric sequence, and, with the same mass fluxes, the
// mass-momentum consistent transport of the face momentum (Arrufat et al. 2021;
// momentum_transport.hpp).

#include "mac_geometry.hpp"
#include "momentum_transport.hpp"

#include "sloshkit/vof_solver/fluid_state.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <array>
#include <vector>

namespace sloshkit::vof::detail {

/// One split sweep: along `direction` over the fraction `fraction` of the step.
struct SplitSweep {
  int direction;
  double fraction;
};

/// Strang splitting (Strang 1968, SIAM J. Numer. Anal. 5:506): x and y over half the step on
/// either side of z over the whole step. The sequence is symmetric, so every step is second order
/// in its splitting error on its own; each direction's fractions sum to one, so the
/// Weymouth-Yue divergence terms still add up to div u = 0 and the liquid volume is conserved.
/// With the three sweeps x y z / z y x alternating between steps instead, second order needs the
/// steps in pairs, and an unpaired step's first-order error shows as a period-2 oscillation of the
/// fluid momentum.
inline constexpr std::array<SplitSweep, 5> strang_sweeps{
    {{0, 0.5}, {1, 0.5}, {2, 1.0}, {1, 0.5}, {0, 0.5}}};

/// Work arrays of the phase, kept across steps to avoid reallocation.
struct AdvectionWork {
  std::vector<double> liquid_flux;
  std::vector<double> mass_flux;
  FaceArray mass_after;
  FaceArray scratch;
};

struct AdvectionResult {
  WallExchange wall_exchange;    ///< momentum handed to the walls' half cells over the sweeps
  double vof_seconds = 0.0;      ///< PLIC reconstruction and c sweeps
  double momentum_seconds = 0.0; ///< mass fluxes, masses and momentum transport
};

/// Advances c (c^n in, c^{n+1} out; `indicator` its cell-centred indicator, `merging` updated
/// with it) and the face velocity (u^n in `velocity` and in `velocity_step_start`, u~ out)
/// through strang_sweeps. `face_mass_n` holds the face masses M^n; on return `face_mass_np1`
/// holds M^{n+1} and `cell_mass_np1` the cell masses of c^{n+1}. Throws
/// std::invalid_argument when a sweep is rejected (Courant number above 0.5, flow into closed
/// cells or through the domain boundary).
AdvectionResult advect_fluid(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const SweepMerging& merging, const std::vector<double>& indicator,
                             const Fluids& fluids, double dt, const FaceArray& velocity_step_start,
                             std::vector<double>& c, FaceArray& velocity,
                             const FaceArray& face_mass_n, FaceArray& face_mass_np1,
                             std::vector<double>& cell_mass_np1, AdvectionWork& work);

} // namespace sloshkit::vof::detail
