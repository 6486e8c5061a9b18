// Split VOF sweeps with the consistent momentum transport (the statement is in
// fluid_advection.hpp). For sweep d, the mass flux through each d face is
//   Phi_f = rho_l F_f + rho_g (Q_f - F_f),   Q_f = a_f h^2 u_f dt,
// F_f the geometric liquid volume flux of the VOF sweep, so the face masses after the sweep
// (from c^{s+1}) and the momentum fluxes close the same mass balance (Arrufat et al. 2021, sec. 3).

#include "fluid_advection.hpp"
#include "scoped_timer.hpp"
#include "vof_sweep.hpp"

namespace sloshkit::vof::detail {

AdvectionResult advect_fluid(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const SweepMerging& merging, const std::vector<double>& indicator,
                             const Fluids& fluids, double dt, const FaceArray& velocity_step_start,
                             std::vector<double>& c, FaceArray& velocity,
                             const FaceArray& face_mass_n, FaceArray& face_mass_np1,
                             std::vector<double>& cell_mass_np1, AdvectionWork& work) {
  const double h = grid.spacing;
  AdvectionResult result;
  // The face masses before the sweep: M^n for the first, then those left by the previous sweep.
  const FaceArray* mass_before = &face_mass_n;
  for (const SplitSweep& sweep : strang_sweeps) {
    const int d = sweep.direction;
    const auto ud = static_cast<std::size_t>(d);
    const double sweep_dt = sweep.fraction * dt;
    {
      const ScopedTimer timer(result.vof_seconds);
      // dt came from max_sweep_courant_number of velocity_step_start (choose_time_step).
      advect_sweep_within_courant_limit(grid, d, velocity_step_start[ud], sweep_dt, indicator, c,
                                        work.liquid_flux, &merging);
    }
    const ScopedTimer timer(result.momentum_seconds);
    const std::vector<double>& aperture = grid.open_area_fraction[ud];
    const std::vector<double>& u = velocity_step_start[ud];
    const std::vector<unsigned char>& open = mac.open[ud];
    work.mass_flux.resize(work.liquid_flux.size());
    const double area_dt = h * h * sweep_dt;
    const auto faces = static_cast<std::ptrdiff_t>(work.liquid_flux.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t n = 0; n < faces; ++n) {
      const auto f = static_cast<std::size_t>(n);
      const double volume = open[f] ? aperture[f] * u[f] * area_dt : 0.0;
      work.mass_flux[f] = fluids.liquid_density * work.liquid_flux[f] +
                          fluids.gas_density * (volume - work.liquid_flux[f]);
    }
    compute_cell_masses(grid, c, fluids.liquid_density, fluids.gas_density, cell_mass_np1);
    compute_face_masses(grid, mac, cell_mass_np1, work.mass_after);
    const WallExchange exchange =
        transport_momentum_sweep(grid, mac, d, work.mass_flux, *mass_before, work.mass_after,
                                 velocity_step_start, velocity, work.scratch);
    result.wall_exchange.momentum += exchange.momentum;
    result.wall_exchange.angular_momentum += exchange.angular_momentum;
    face_mass_np1.swap(work.mass_after);
    mass_before = &face_mass_np1;
  }
  return result;
}

} // namespace sloshkit::vof::detail
