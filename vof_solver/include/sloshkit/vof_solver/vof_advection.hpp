#pragma once
// Conservative, bounded, direction-split geometric VOF advection on the cut-cell grid.
//
// Weymouth & Yue 2010 (JCP 229:2853, eq. 11): one sweep along direction d updates
//   c^{s+1} V_open = c^s V_open - (F_{+} - F_{-}) + c_c (Q_{+} - Q_{-}),
// with F the liquid volume crossing a face during dt (geometric, from the donor cell's PLIC plane),
// Q = a_f h^2 u_f dt the volume crossing it (a_f the open-area fraction), V_open = a_v h^3 the
// cell's open volume and c_c = 1 if c > 1/2 at the start of the step (else 0) the cell-centred
// indicator. Summed over the three sweeps the dilation terms give c_c * (discrete divergence) = 0,
// so the liquid volume is conserved to round-off; with the per-sweep CFL limit below c stays in [0,
// 1] without any clipping. The sweep order alternates x y z / z y x (see sweep_order).
//
// CFL limit (per sweep, per cell): max(Q_in, Q_out) <= 0.5 V_open, where Q_in and Q_out are the
// volumes entering and leaving the cell through its two faces normal to d. For an uncut cell this
// is |u| dt / h <= 0.5. advect_sweep throws std::invalid_argument when it is exceeded.

#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sloshkit::vof {

/// Per-face liquid volume fluxes of one step, by sweep direction:
/// liquid_volume[d][grid.face_index(d, i,j,k)] is the liquid volume (m^3) that crossed that face
/// during dt, positive along +d. Together with the volume fluxes a_f h^2 u_f dt they give the mass
/// fluxes that the momentum transport must use for mass-momentum consistency (Rudman 1998; Arrufat
/// et al. 2021).
struct VofFluxes {
  std::array<std::vector<double>, 3> liquid_volume;
};

/// Small-cell merging along the sweep direction: the cell merging of Kirkpatrick, Armfield & Kent
/// 2003 (JCP 184:1) applied in each 1-D sweep, for the small-cell time-step problem of cut cells
/// (Colella, Graves, Keen & Modiano 2006, JCP 211:347). For sweep d, an open cell with open-volume
/// fraction below `min_open_fraction` ("small") joins the neighbour along d across the open d face
/// with the larger aperture, if that neighbour is not small and has the same cell-centred
/// indicator c_c this step (so that a group is transported like one cell of one phase); a master
/// cell takes at most one small cell on each side. In a sweep a group acts as one cell of volume
/// V_G = sum V_i: its donor limit and its Courant number max(Q_in, Q_out) / V_G use only the
/// group's two end faces, and after the update the fluxes through its inner faces are set so that
/// every member ends with c_G = sum c_i V_i / V_G. The correction is a flux, so the liquid volume
/// and the mass-momentum consistency (momentum_transport.hpp) hold exactly. A small cell without
/// an open d face has no d flux, hence no limit, in that sweep; one that finds no master keeps its
/// own Courant number.
struct SweepMerging {
  struct Group {
    std::size_t first = 0;      ///< cell index of the lowest member along d
    std::size_t lower_face = 0; ///< index of its lower d face (the group's lower end face)
    int count = 0;              ///< members first + m * stride_d, m < count (2 or 3)
    double open_volume = 0.0;   ///< V_G, m^3
  };
  /// A small cell and its two candidate masters along d (aperture 0: none on that side).
  struct SmallCell {
    std::size_t cell = 0;
    std::size_t lower_face = 0;
    double aperture_low = 0.0;
    double aperture_high = 0.0;
  };
  double min_open_fraction = 0.0;
  std::array<std::vector<SmallCell>, 3> small_cells; ///< fixed by the grid
  /// Each small cell with the non-small neighbour across its largest open face (fixed by the grid):
  /// the small cell takes that neighbour's indicator (see update_sweep_merging).
  std::vector<std::array<std::size_t, 2>> preferred_master;
  std::array<std::vector<Group>, 3> groups; ///< of the current step
  /// Per direction, per cell: index into groups[d], -1 if the cell is not merged along d (empty
  /// without merging).
  std::array<std::vector<std::int32_t>, 3> group_of_cell;
};

/// The small cells of every direction; min_open_fraction in [0, 1) (0: no merging).
SweepMerging make_sweep_merging(const mesher::CutCellGrid& grid, double min_open_fraction);

/// Forms this step's groups from the cell-centred indicator (cell_centred_indicator of c^n). A
/// small cell first takes the indicator of its preferred master: c_c only has to be fixed over the
/// three sweeps for conservation, and a small cell is transported as part of its master's group,
/// whose phase is the master's.
void update_sweep_merging(const mesher::CutCellGrid& grid,
                          std::vector<double>& c_cell_centred_indicator, SweepMerging& merging);

/// The cell-centred indicator c_c of Weymouth & Yue: 1 where c > 1/2, else 0. Compute it once from
/// c at the start of a step and pass it unchanged to the three sweeps.
std::vector<double> cell_centred_indicator(const std::vector<double>& c);
/// The same into `indicator`, in parallel, keeping its allocation (the flow step's form).
void cell_centred_indicator(const std::vector<double>& c, std::vector<double>& indicator);

/// Largest per-sweep Courant number max(Q_in, Q_out) / V_open over all open cells and directions
/// (see the CFL limit above) for the given face velocities and dt. The advection needs it <= 0.5.
/// With `merging`, groups count as one cell (see SweepMerging) and every open face also needs
/// |u_f| dt / h <= the same bound (the donor slab of a face stays inside one cell width).
double max_sweep_courant_number(const mesher::CutCellGrid& grid,
                                const std::array<std::vector<double>, 3>& face_velocity, double dt,
                                const SweepMerging* merging = nullptr);

/// One split sweep along `direction` (0, 1, 2): reconstructs the interface (PLIC) from c, computes
/// the geometric liquid flux through every face normal to `direction` and updates c in place.
/// `face_velocity_d` is the normal velocity (m/s) on the faces normal to `direction`, indexed by
/// grid.face_index(direction, ...). `liquid_volume_flux_d` is resized and receives the liquid
/// volume (m^3) crossing each of these faces during dt, + along +direction. Closed cells (open
/// volume 0) keep c = 0. Throws std::invalid_argument on mismatched sizes, bad direction, dt <= 0
/// or a Courant number above 0.5.
void advect_sweep(const mesher::CutCellGrid& grid, int direction,
                  const std::vector<double>& face_velocity_d, double dt,
                  const std::vector<double>& c_cell_centred_indicator, std::vector<double>& c,
                  std::vector<double>& liquid_volume_flux_d, const SweepMerging* merging = nullptr);

/// The sweep order used at a given step (step_index >= 0): even steps x y z, odd steps z y x, so
/// each pair of steps is symmetric (Strang-like).
std::array<int, 3> sweep_order(int step_index);

/// A whole advection step: c_c from c, then three sweeps in sweep_order(step_index) (with
/// `merging`: its groups updated from c_c first). The face
/// velocity must be discretely divergence free (sum over a cell's faces of a_f u_f = 0) for the
/// liquid volume to be conserved. If `fluxes_out` is not null it receives the per-face liquid
/// volume fluxes of each sweep.
void advect_volume_fraction(const mesher::CutCellGrid& grid,
                            const std::array<std::vector<double>, 3>& face_velocity, double dt,
                            int step_index, std::vector<double>& c, VofFluxes* fluxes_out,
                            SweepMerging* merging = nullptr);

/// Liquid volume sum c a_v h^3 (m^3), summed in a fixed order (independent of the thread count).
double liquid_volume(const mesher::CutCellGrid& grid, const std::vector<double>& c);

} // namespace sloshkit::vof
