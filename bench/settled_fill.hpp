#pragma once
// The benchmarks' initial liquid: volume fractions below a level z, the level bisected (40
// halvings) to the fill ratio of the grid's open volume.

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <Eigen/Core>

#include <vector>

namespace sloshkit::bench {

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
