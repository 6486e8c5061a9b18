#pragma once
// Adaptive time step of the flow solver (internal):
//   dt = min(dt_max, advective CFL, viscous, body-force, capillary limits),
// each limit stated in time_step_control.cpp.

#include "mac_geometry.hpp"

#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

namespace sloshkit::vof::detail {

/// Fills report.limit_dt, report.active_limit, report.dt and report.cfl for the step-start state:
/// face velocity `velocity` and `viscous_rate`, the bound on the spectral radius of the explicit
/// viscous operator for c^n and M^n (compute_viscous_force; 0 without viscosity).
void choose_time_step(const mesher::CutCellGrid& grid, const SweepMerging& merging,
                      const Fluids& fluids, const SolverOptions& options, const FaceArray& velocity,
                      double viscous_rate, const FrameMotion& frame, double dt_max,
                      StepReport& report);

} // namespace sloshkit::vof::detail
