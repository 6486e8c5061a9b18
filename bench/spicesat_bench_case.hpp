#pragma once
// The benchmarks' SPICEsat tank (axis x, ASME F&D heads, D = 90 mm, straight length 129.5 mm,
// cells with open fraction < 0.1 closed) and initial liquid: settled below a level z (the level
// bisected, 40 halvings, to the fill ratio of the grid's open volume) or the "both ends" state.

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/fill.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <Eigen/Core>

#include <vector>

namespace sloshkit::bench {

inline mesher::Tank spicesat_bench_tank() {
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.1295;
  spec.axis = mesher::TankAxis::x;
  return mesher::Tank(spec);
}

inline mesher::CutCellGrid spicesat_bench_grid(double spacing) {
  mesher::CutCellGrid grid = mesher::build_cut_cell_grid(spicesat_bench_tank(), spacing);
  mesher::close_small_cells(grid, 0.1);
  return grid;
}

inline std::vector<double> settled_fill(const mesher::CutCellGrid& grid, double fill_ratio) {
  double open = 0.0;
  for (double v : grid.open_volume_fraction) {
    open += v * grid.cell_volume();
  }
  double low = grid.origin.z();
  double high = grid.origin.z() + grid.spacing * grid.cells.z();
  std::vector<double> c;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double level = 0.5 * (low + high);
    c = vof::volume_fraction_from_level_set(
        grid, [level](const Eigen::Vector3d& x) { return x.z() - level; }, 2);
    (vof::liquid_volume(grid, c) < fill_ratio * open ? low : high) = level;
  }
  return c;
}

/// The orbit case's "both ends" state: liquid at both heads, the gas a slab across the middle.
inline std::vector<double> both_ends_fill(const mesher::CutCellGrid& grid, double fill_ratio) {
  const mesher::Tank tank = spicesat_bench_tank();
  return mesher::initial_liquid_fraction(tank, grid, mesher::both_ends_liquid(tank, fill_ratio));
}

} // namespace sloshkit::bench
