// The time-step limits of the flow step:
//   advective  dt <= cfl V / max(Q_in, Q_out) per cell and sweep, V the open volume of the cell or
//              of its merged group (vof_advection.hpp; the split sweeps stay bounded up to 0.5),
//   viscous    dt <= safety 2 / max_f R_f, R_f the row sums of the explicit viscous operator
//              scaled by the face masses, a bound on its spectral radius (viscous_stress.hpp),
//   body force dt <= safety sqrt(h / max |a|) (grid-scale gravity-wave stability),
//   capillary  dt <= sqrt((rho_l + rho_g) h^3 / (2 pi sigma)) (Brackbill, Kothe & Zemach 1992,
//              JCP 100:335).

#include "time_step_control.hpp"

#include "body_acceleration.hpp"

#include "sloshkit/vof_solver/vof_advection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sloshkit::vof::detail {

void choose_time_step(const mesher::CutCellGrid& grid, const SweepMerging& merging,
                      const Fluids& fluids, const SolverOptions& options, const FaceArray& velocity,
                      double viscous_rate, const FrameMotion& frame, double dt_max,
                      StepReport& report) {
  const double h = grid.spacing;
  constexpr double infinity = std::numeric_limits<double>::infinity();
  std::array<double, 5>& limit = report.limit_dt;
  limit.fill(infinity);
  limit[static_cast<std::size_t>(TimeStepLimit::caller_maximum)] = dt_max;
  const double courant_per_second = max_sweep_courant_number(grid, velocity, 1.0, &merging);
  if (courant_per_second > 0.0) {
    limit[static_cast<std::size_t>(TimeStepLimit::advective)] =
        options.advective_cfl / courant_per_second;
  }
  if (viscous_rate > 0.0) {
    limit[static_cast<std::size_t>(TimeStepLimit::viscous)] =
        options.viscous_safety * 2.0 / viscous_rate;
  }
  const double body = max_position_acceleration(grid, frame);
  if (body > 0.0) {
    limit[static_cast<std::size_t>(TimeStepLimit::body_force)] =
        options.body_force_safety * std::sqrt(h / body);
  }
  if (fluids.surface_tension > 0.0) {
    limit[static_cast<std::size_t>(TimeStepLimit::capillary)] =
        std::sqrt((fluids.liquid_density + fluids.gas_density) * h * h * h /
                  (2.0 * 3.14159265358979323846 * fluids.surface_tension));
  }
  const auto active =
      static_cast<std::size_t>(std::min_element(limit.begin(), limit.end()) - limit.begin());
  report.active_limit = static_cast<TimeStepLimit>(active);
  report.dt = limit[active];
  report.cfl = max_abs(velocity) * report.dt / h;
}

} // namespace sloshkit::vof::detail
