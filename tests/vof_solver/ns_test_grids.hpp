#pragma once
// Grids and initial fields for the Navier-Stokes validation tests: an upright circular cylinder
// built by hand as a FAVOR cut-cell grid (vertical walls, so every cut cell is a vertical prism and
// its z-face apertures equal its open-volume fraction), and level-set initial volume fractions.

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>

namespace sloshkit::vof::test {

/// The SPICEsat tank (D = 90 mm, straight 129.5 mm, ASME F&D heads, axis x) on the mesher's
/// cut-cell grid with cells of edge `spacing`, cells below 10 % open closed (as in the cases).
inline mesher::CutCellGrid make_spicesat_flow_grid(double spacing) {
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.1295;
  spec.axis = mesher::TankAxis::x;
  mesher::CutCellGrid grid = mesher::build_cut_cell_grid(mesher::Tank(spec), spacing);
  mesher::close_small_cells(grid, 0.1);
  return grid;
}

// Length of [lo, hi] inside [-half, half].
inline double overlap(double lo, double hi, double half) {
  return std::max(0.0, std::min(hi, half) - std::max(lo, -half));
}

// Area of the square [x0,x1]x[y0,y1] inside the disc of radius r about the origin (composite
// Simpson rule over x on the chord length; the square's corners against the circle make it
// accurate to ~1e-9 of h^2 with 2000 panels).
inline double square_in_disc(double x0, double x1, double y0, double y1, double r) {
  const int panels = 2000;
  const double dx = (x1 - x0) / panels;
  auto chord = [&](double x) {
    const double half = x * x < r * r ? std::sqrt(r * r - x * x) : 0.0;
    return overlap(y0, y1, half);
  };
  double sum = chord(x0) + chord(x1);
  for (int p = 1; p < panels; ++p) {
    sum += (p % 2 == 1 ? 4.0 : 2.0) * chord(x0 + p * dx);
  }
  return sum * dx / 3.0;
}

/// Upright cylinder of radius `radius` and height `height` (bottom at z = 0, axis x = y = 0), with
/// `cells_per_radius` cells across the radius and one closed ring of cells around it. Cut cells
/// with an open fraction below `min_open_fraction` are closed (the usual small-cell treatment).
inline mesher::CutCellGrid make_upright_cylinder_grid(double radius, double height,
                                                      int cells_per_radius,
                                                      double min_open_fraction = 0.1) {
  mesher::CutCellGrid grid;
  const double h = radius / cells_per_radius;
  const int nxy = 2 * cells_per_radius + 2;
  const int nz = static_cast<int>(std::lround(height / h));
  grid.cells = Eigen::Vector3i(nxy, nxy, nz);
  grid.spacing = h;
  grid.origin = Eigen::Vector3d(-0.5 * nxy * h, -0.5 * nxy * h, 0.0);
  const std::size_t count = grid.cell_count();
  grid.open_volume_fraction.assign(count, 0.0);
  grid.wall_area.assign(count, 0.0);
  grid.wall_normal.assign(count, Eigen::Vector3d::Zero());
  grid.wall_centroid.assign(count, Eigen::Vector3d::Zero());
  for (int d = 0; d < 3; ++d) {
    grid.open_area_fraction[static_cast<std::size_t>(d)].assign(grid.face_count(d), 0.0);
  }
  // Horizontal section: open fraction per column.
  std::vector<double> column(static_cast<std::size_t>(nxy * nxy), 0.0);
  for (int j = 0; j < nxy; ++j) {
    for (int i = 0; i < nxy; ++i) {
      const double x0 = grid.origin.x() + i * h;
      const double y0 = grid.origin.y() + j * h;
      double fraction = square_in_disc(x0, x0 + h, y0, y0 + h, radius) / (h * h);
      if (fraction < min_open_fraction) {
        fraction = 0.0;
      }
      if (fraction > 1.0 - 1e-12) {
        fraction = 1.0;
      }
      column[static_cast<std::size_t>(i + nxy * j)] = fraction;
    }
  }
  auto open_column = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nxy && j < nxy &&
           column[static_cast<std::size_t>(i + nxy * j)] > 0.0;
  };
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < nxy; ++j) {
      for (int i = 0; i < nxy; ++i) {
        grid.open_volume_fraction[grid.cell_index(i, j, k)] =
            column[static_cast<std::size_t>(i + nxy * j)];
      }
    }
  }
  // Vertical faces: the length of the face's horizontal edge inside the circle (a vertical face
  // is a rectangle of full height), 0 next to a closed column.
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < nxy; ++j) {
      for (int i = 0; i <= nxy; ++i) {
        if (i < nxy && j < nxy && open_column(i - 1, j) && open_column(i, j)) {
          const double x = grid.origin.x() + i * h;
          const double half = x * x < radius * radius ? std::sqrt(radius * radius - x * x) : 0.0;
          const double y0 = grid.origin.y() + j * h;
          grid.open_area_fraction[0][grid.face_index(0, i, j, k)] =
              std::min(1.0, overlap(y0, y0 + h, half) / h);
        }
      }
    }
    for (int j = 0; j <= nxy; ++j) {
      for (int i = 0; i < nxy; ++i) {
        if (j < nxy && open_column(i, j - 1) && open_column(i, j)) {
          const double y = grid.origin.y() + j * h;
          const double half = y * y < radius * radius ? std::sqrt(radius * radius - y * y) : 0.0;
          const double x0 = grid.origin.x() + i * h;
          grid.open_area_fraction[1][grid.face_index(1, i, j, k)] =
              std::min(1.0, overlap(x0, x0 + h, half) / h);
        }
      }
    }
  }
  for (int k = 1; k < nz; ++k) {
    for (int j = 0; j < nxy; ++j) {
      for (int i = 0; i < nxy; ++i) {
        grid.open_area_fraction[2][grid.face_index(2, i, j, k)] =
            column[static_cast<std::size_t>(i + nxy * j)];
      }
    }
  }
  // Side-wall patches from the closure of each cut cell (sum of a_f n_f h^2 + A n = 0), so the
  // patches and the apertures describe the same surface; bottom and top are the closed domain
  // faces.
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < nxy; ++j) {
      for (int i = 0; i < nxy; ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[c] > 0.0)) {
          continue;
        }
        const Eigen::Vector3d open_area_vector =
            h * h *
            Eigen::Vector3d(grid.open_area_fraction[0][grid.face_index(0, i + 1, j, k)] -
                                grid.open_area_fraction[0][grid.face_index(0, i, j, k)],
                            grid.open_area_fraction[1][grid.face_index(1, i, j + 1, k)] -
                                grid.open_area_fraction[1][grid.face_index(1, i, j, k)],
                            0.0);
        const double area = open_area_vector.norm();
        if (area > 1e-12 * h * h) {
          grid.wall_area[c] = area;
          grid.wall_normal[c] = -open_area_vector / area;
          const Eigen::Vector3d centre = grid.cell_centre(i, j, k);
          const Eigen::Vector3d radial(centre.x(), centre.y(), 0.0);
          grid.wall_centroid[c] = radius * radial.normalized() + Eigen::Vector3d(0, 0, centre.z());
        }
      }
    }
  }
  return grid;
}

/// Volume fractions of the liquid {signed_distance < 0} (exact for planes in prism cut cells).
inline std::vector<double>
liquid_from_level_set(const mesher::CutCellGrid& grid,
                      const std::function<double(const Eigen::Vector3d&)>& signed_distance) {
  return volume_fraction_from_level_set(grid, signed_distance, 3);
}

/// Calls visit(e, right, left, f, l, r) for every face normal to e between two cells of the grid
/// (right the cell above the face, left the one below; f, l, r their indices).
template <class Visit> void for_each_interior_face(const mesher::CutCellGrid& grid, Visit&& visit) {
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector3i n = grid.face_extent(e);
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const Eigen::Vector3i right(i, j, k);
          const Eigen::Vector3i left = right - Eigen::Vector3i::Unit(e);
          if (right[e] >= grid.cells[e] || left[e] < 0) {
            continue;
          }
          visit(e, right, left, grid.face_index(e, i, j, k),
                grid.cell_index(left.x(), left.y(), left.z()), grid.cell_index(i, j, k));
        }
      }
    }
  }
}

} // namespace sloshkit::vof::test

#include "sloshkit/vof_solver/fluid_state.hpp"

#include <cstdlib>
#include <string>

namespace sloshkit::vof::test {

/// Solver options of the tests; NS_POISSON=cholmod|jacobi|ic|mg selects the pressure method (for
/// measurements of the Poisson alternatives; default: the library default).
inline SolverOptions test_options(WallCondition wall = WallCondition::no_slip) {
  SolverOptions options;
  options.wall = wall;
  const char* method = std::getenv("NS_POISSON");
  const std::string name = method != nullptr ? method : "";
  if (name == "cholmod") {
    options.poisson.method = PoissonMethod::cholmod_direct;
  } else if (name == "jacobi") {
    options.poisson.method = PoissonMethod::jacobi_cg;
    options.poisson.max_iterations = 5000;
  } else if (name == "ic") {
    options.poisson.method = PoissonMethod::incomplete_cholesky_cg;
    options.poisson.max_iterations = 2000;
  }
  if (const char* tolerance = std::getenv("NS_POISSON_TOL")) {
    options.poisson.relative_tolerance = std::atof(tolerance);
  }
  return options;
}

} // namespace sloshkit::vof::test
