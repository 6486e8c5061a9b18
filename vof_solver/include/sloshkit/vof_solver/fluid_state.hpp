#pragma once
// The two-phase fluid state on the MAC cut-cell grid, the fluid properties and the solver options.
// Mixture rules per cell (docs/equations.md): rho = c rho_l + (1 - c) rho_g, mu = c mu_l +
// (1 - c) mu_g.

#include "sloshkit/vof_solver/pressure_poisson.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sloshkit::vof {

/// Material properties of the liquid and the gas, SI units.
struct Fluids {
  double liquid_density = 998.0;      ///< rho_l, kg/m^3 (water at 20 C)
  double gas_density = 1.204;         ///< rho_g, kg/m^3 (air at 20 C)
  double liquid_viscosity = 1.002e-3; ///< mu_l, Pa s
  double gas_viscosity = 1.82e-5;     ///< mu_g, Pa s
  double surface_tension = 0.0;       ///< sigma, N/m (capillary force and contact angle; 0 = none)
  double contact_angle = 1.5707963267948966; ///< static angle measured in the liquid, rad
};

/// What the walls do to the tangential velocity.
enum class WallCondition {
  no_slip,  ///< u = 0 on the wall (the physical condition)
  free_slip ///< zero wall shear stress (for potential-flow validation)
};

/// The projection's pressure-solver options: the Poisson library defaults with a relative
/// tolerance of 1e-11. The step solves for the pressure increment p^{n+1} - p^n, so the tolerance
/// bounds the change, and 1e-11 is what keeps a tank at rest below 1e-8 m/s over 1000 steps and the
/// liquid volume within 1e-12 (measured in ns_hydrostatic_test and ns_conservation_test).
inline PoissonOptions default_projection_poisson_options() {
  PoissonOptions options;
  options.relative_tolerance = 1e-11;
  return options;
}

/// Numerical parameters of the time step; the defaults are the validated ones.
struct SolverOptions {
  WallCondition wall = WallCondition::no_slip;
  double advective_cfl =
      0.3; ///< dt <= cfl h / max|u_face|; <= 0.5 keeps the split VOF sweeps bounded
  /// dt <= safety 2 / max_f R_f, R_f >= the spectral radius of the explicit viscous operator
  /// per face mass: 24 mu / (rho h^2) inside one fluid, so dt <= safety rho h^2 / (12 mu) there.
  double viscous_safety = 0.8;
  double body_force_safety =
      0.5; ///< dt <= safety sqrt(h / max|a|) (grid-scale gravity-wave stability)
  /// Cells with a smaller open-volume fraction are merged with a neighbour in each VOF sweep
  /// (vof::SweepMerging), so they no longer cap the advective dt; in [0, 1), 0 = no merging.
  double small_cell_merge_fraction = 0.0;
  PoissonOptions poisson = default_projection_poisson_options(); ///< pressure solver
  double max_velocity = 100.0; ///< m/s; a larger face velocity is reported as blow-up
};

/// The fluid state: a copyable value; a rejected trial step is undone by keeping a copy.
struct FluidState {
  std::vector<double> volume_fraction; ///< c per cell (liquid / open volume), in [0, 1]
  std::array<std::vector<double>, 3>
      face_velocity;            ///< normal velocity per face, m/s (0 on closed faces)
  std::vector<double> pressure; ///< per cell, Pa
  double time = 0.0;            ///< s
  std::int64_t step_index = 0;  ///< completed steps (sets the VOF sweep order)
};

} // namespace sloshkit::vof
