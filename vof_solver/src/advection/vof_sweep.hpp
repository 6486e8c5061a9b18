#pragma once
// The split VOF sweep without its Courant-number check, for the flow solver's step: the time step
// is chosen from max_sweep_courant_number of the same step-start velocity (time_step_control.cpp),
// which bounds every sweep's Courant number by the advective CFL (<= 0.5) and rejects flow through
// the domain boundary or into closed cells; checking it again in each of the three sweeps cost
// about 3 % of a step.

#include "sloshkit/vof_solver/vof_advection.hpp"

namespace sloshkit::vof::detail {

/// vof::advect_sweep for a velocity and dt whose per-sweep Courant number the caller has already
/// bounded by 0.5 with max_sweep_courant_number (same merging). Same result as advect_sweep.
void advect_sweep_within_courant_limit(const mesher::CutCellGrid& grid, int direction,
                                       const std::vector<double>& face_velocity_d, double dt,
                                       const std::vector<double>& c_cell_centred_indicator,
                                       std::vector<double>& c,
                                       std::vector<double>& liquid_volume_flux_d,
                                       const SweepMerging* merging);

} // namespace sloshkit::vof::detail
