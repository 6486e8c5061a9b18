#pragma once
// Cut-cell domains for the Poisson tests and benchmark.
// make_sampled_grid: FAVOR fractions by sampling an inside test (open-volume fraction = fraction of
// s^3 sample points inside the cell, open-area fraction = fraction of s^2 points inside the face;
// convex domains only: a cell or face whose 4^3 (4^2) lattice of points including the corners is
// inside is fully open, all outside is closed), good to O(1/s^2) per cell; used for the
// manufactured-solution sphere. make_spicesat_tank_grid: the SPICEsat tank (docs/equations.md
// "Reference tank", docs/benchmarks.md sec. 6) from the mesher's exact cut-cell builder.

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/tank.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

namespace sloshkit::test {

using InsideTest = std::function<bool(const Eigen::Vector3d&)>;

inline mesher::CutCellGrid make_sampled_grid(const Eigen::Vector3i& cells, double spacing,
                                             const Eigen::Vector3d& origin,
                                             const InsideTest& inside, int samples) {
  mesher::CutCellGrid grid = mesher::make_box_grid(cells, spacing, origin);
  const double h = spacing;
  auto corner = [&](int i, int j, int k) {
    return Eigen::Vector3d(origin + h * Eigen::Vector3d(i, j, k));
  };
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        // A 4 x 4 x 4 lattice including the corners: all inside means fully open (convexity), all
        // outside means closed (a sliver thinner than h/3 is ignored).
        int lattice_inside = 0;
        for (int a = 0; a < 4; ++a) {
          for (int b = 0; b < 4; ++b) {
            for (int c = 0; c < 4; ++c) {
              lattice_inside +=
                  inside(corner(i, j, k) + h / 3.0 * Eigen::Vector3d(a, b, c)) ? 1 : 0;
            }
          }
        }
        const bool all_inside = lattice_inside == 64;
        double fraction = all_inside ? 1.0 : 0.0;
        if (!all_inside && lattice_inside > 0) {
          int count = 0;
          for (int a = 0; a < samples; ++a) {
            for (int b = 0; b < samples; ++b) {
              for (int c = 0; c < samples; ++c) {
                const Eigen::Vector3d point =
                    corner(i, j, k) + h / samples * Eigen::Vector3d(a + 0.5, b + 0.5, c + 0.5);
                count += inside(point) ? 1 : 0;
              }
            }
          }
          fraction = static_cast<double>(count) / (samples * samples * samples);
        }
        grid.open_volume_fraction[grid.cell_index(i, j, k)] = fraction;
      }
    }
  }
  for (int d = 0; d < 3; ++d) {
    const int u = (d + 1) % 3;
    const int v = (d + 2) % 3;
    const Eigen::Vector3i extent = grid.face_extent(d);
    auto& aperture = grid.open_area_fraction[static_cast<std::size_t>(d)];
    for (int k = 0; k < extent.z(); ++k) {
      for (int j = 0; j < extent.y(); ++j) {
        for (int i = 0; i < extent.x(); ++i) {
          const std::size_t f = grid.face_index(d, i, j, k);
          if (aperture[f] == 0.0) {
            continue; // domain boundary
          }
          const Eigen::Vector3d base = corner(i, j, k);
          const Eigen::Vector3d du = h * Eigen::Vector3d::Unit(u);
          const Eigen::Vector3d dv = h * Eigen::Vector3d::Unit(v);
          int lattice_inside = 0;
          for (int a = 0; a < 4; ++a) {
            for (int b = 0; b < 4; ++b) {
              lattice_inside += inside(base + a / 3.0 * du + b / 3.0 * dv) ? 1 : 0;
            }
          }
          if (lattice_inside == 16) {
            continue;
          }
          if (lattice_inside == 0) {
            aperture[f] = 0.0;
            continue;
          }
          int count = 0;
          for (int a = 0; a < samples; ++a) {
            for (int b = 0; b < samples; ++b) {
              count += inside(base + (a + 0.5) / samples * du + (b + 0.5) / samples * dv) ? 1 : 0;
            }
          }
          aperture[f] = static_cast<double>(count) / (samples * samples);
        }
      }
    }
  }
  return grid;
}

/// The SPICEsat tank (D = 90 mm, straight length 129.5 mm, ASME F&D heads), axis along z, centred
/// at the origin, on the mesher's exact cut-cell grid with cubic cells of edge `spacing` (3 mm: 32
/// x 32 x 56 cells including one closed layer on every side).
inline mesher::CutCellGrid make_spicesat_tank_grid(double spacing) {
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.1295;
  spec.axis = mesher::TankAxis::z;
  return mesher::build_cut_cell_grid(mesher::Tank(spec), spacing);
}

/// 1/rho on every face for a flat liquid layer below height `level` along axis `up`: cell liquid
/// fractions from the level, face density the mean of the two cell densities (what a VOF solver
/// does), beta = 1 / rho_face.
inline std::array<std::vector<double>, 3> layered_face_beta(const mesher::CutCellGrid& grid, int up,
                                                            double level, double liquid_density,
                                                            double gas_density) {
  auto density = [&](int i, int j, int k) {
    const Eigen::Vector3i n = grid.cells;
    const Eigen::Vector3i ijk(std::clamp(i, 0, n.x() - 1), std::clamp(j, 0, n.y() - 1),
                              std::clamp(k, 0, n.z() - 1));
    const double lower = grid.origin[up] + grid.spacing * ijk[up];
    const double liquid = std::clamp((level - lower) / grid.spacing, 0.0, 1.0);
    return liquid * liquid_density + (1.0 - liquid) * gas_density;
  };
  std::array<std::vector<double>, 3> beta;
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3i extent = grid.face_extent(d);
    auto& values = beta[static_cast<std::size_t>(d)];
    values.assign(grid.face_count(d), 0.0);
    for (int k = 0; k < extent.z(); ++k) {
      for (int j = 0; j < extent.y(); ++j) {
        for (int i = 0; i < extent.x(); ++i) {
          const Eigen::Vector3i below = Eigen::Vector3i(i, j, k) - Eigen::Vector3i::Unit(d);
          const double rho = 0.5 * (density(i, j, k) + density(below.x(), below.y(), below.z()));
          values[grid.face_index(d, i, j, k)] = 1.0 / rho;
        }
      }
    }
  }
  return beta;
}

/// Random right-hand side on the open cells (uniform in [-1, 1] times `scale`), fixed seed.
inline std::vector<double> random_rhs(const mesher::CutCellGrid& grid, unsigned seed,
                                      double scale = 1.0) {
  std::mt19937_64 engine(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> rhs(grid.cell_count(), 0.0);
  for (std::size_t c = 0; c < rhs.size(); ++c) {
    const double value = scale * uniform(engine);
    rhs[c] = grid.open_volume_fraction[c] > 0.0 ? value : 0.0;
  }
  return rhs;
}

} // namespace sloshkit::test
