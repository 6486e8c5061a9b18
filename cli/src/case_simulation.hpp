#pragma once
// The coupled simulation of a case, as `slosh run` steps it (docs/coupling.md, "`slosh run
// <case>`"). The tank is meshed once: its cut-cell grid and initial liquid fraction give the CFD
// plant (plant.kind = "cfd") or, for the model plants, the frozen liquid (m_l, r_c0, J_l0 about O).
// The dry body follows from [spacecraft]: with inertia_includes_liquid the given inertia is I_sat
// and I_d = I_sat - J_l0; without dry_com_offset the dry centre of mass is placed so that O is the
// wet centre of mass (m_d r_d + m_l r_c0 = 0). The CFD plant solves the case's grid from the
// initial liquid fraction with the fluids of [fluid]; its frozen part is the whole fluid (liquid
// and gas) and replaces the liquid above; run.cfl is the flow solver's advective Courant limit,
// run.dt_max the coupling step (the flow solver sub-cycles within it). The controller runs at the
// gyro rate on the gyro's latest sample.

#include "case_controller.hpp"

#include "sloshkit/cli/case.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sloshkit::cli {

/// What build_simulation makes of a case.
struct CaseSimulation {
  /// The liquid frozen at rest that I_sat counts: the case's initial liquid for the model plants,
  /// the CFD plant's whole fluid for plant.kind = "cfd".
  coupling::FrozenLiquid liquid;
  /// The controller's sample period: the gyro period, at least one coupling step, s.
  double controller_period = 0.0;
  /// The CFD plant's pressure pads in the plant's order (empty without pads).
  std::vector<std::string> pad_names;
  std::unique_ptr<coupling::CoupledSimulation> simulation;
};

/// Builds the case's coupled simulation at its start time (InputError for a model file, table or
/// parameter that the plant or controller rejects). `read_table` reads the CSV tables the case
/// names (excitation.table_file).
CaseSimulation build_simulation(const Case& the_case, const TableReader& read_table);

/// What build_simulation checks, without building the CFD plant's flow solver:
/// the mesh, the dry body (I_sat - J_l0 positive definite with inertia_includes_liquid), the pad
/// layout, the model plant and its file, the tables the case names (read with `read_table`) and
/// the controller. The same InputError as build_simulation for a case it refuses.
void check_simulation(const Case& the_case, const TableReader& read_table);

/// I_sat: the spacecraft about O with the liquid frozen at rest that the loop counts in it
/// (`spacecraft.inertia` itself with inertia_includes_liquid; else plus J_l0 of that liquid, from
/// the case's grid), kg m^2.
Eigen::Matrix3d spacecraft_inertia_of_case(const Case& the_case);

/// The case's initial liquid frozen at rest on its cut-cell grid: the liquid of each cell as a
/// point mass at the cell centre (coupling::frozen_fluid).
coupling::FrozenLiquid frozen_liquid_of_case(const Case& the_case, const mesher::CutCellGrid& grid,
                                             const std::vector<double>& liquid_fraction);

} // namespace sloshkit::cli
