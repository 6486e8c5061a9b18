#pragma once
// The benchmarks' initial liquid: volume fractions below a level z, the level bisected (40
// halvings) to the fill ratio of the grid's open volume.

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <Eigen/Core>

#include <vector>

namespace sloshkit::bench {

inline mesher::CutCellGrid spicesat_bench_grid(double spacing) {
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.1295;
  spec.axis = mesher::TankAxis::x;
  const mesher::Tank tank(spec);
  mesher::CutCellGrid grid = mesher::build_cut_cell_grid(tank, spacing);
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

} // namespace sloshkit::bench
