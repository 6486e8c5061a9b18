// The 90 degree contact condition on cut walls in the plain curvature (height_function.hpp,
// add_mirror_heights), unit tests on a planar wall cutting the grid, the geometry invariant
// along y so that every volume and aperture is an exact polygon area in (x, z).
//
// 1. A vertical wall a fraction w into the cells of column 1 (column 0 closed) and a plane
//    z = z_0 + s (x - x_w) across it (it meets the wall at 90 deg + atan s). In cell units from
//    the wall column's centre, with H_0 = the plane there: its own height (the mean over its open
//    part) is replaced by the interface at its centre, H_0; the next column is H_0 + s; the closed
//    column is the mirror image across the wall at x_w = w - 1/2, H(2 x_w + 1) = H_0 + 2 w s. So
//    the wall cell has
//      kappa h = -s (1 + 2 w) / (1 + (s (1 - 2 w) / 2)^2)^(3/2),
//    the push back towards 90 deg; the box face at the far end is a mirror plane, H(1) = H(0),
//    kappa h = s / (1 + s^2 / 4)^(3/2); every other cell has kappa = 0 (column 2 reads column 1 at
//    its centre too). Derived by hand from the method; compared to round-off (1e-9 relative: the
//    quadratic fit's normal equations lose a few digits).
// 2. A wall sloped by beta from the vertical, with the plane that meets it at exactly 90 deg,
//    z = z_0 - tan(beta) x: the mirror image plus the rise 2 delta tan(beta) is the plane again,
//    so the wall cell must read it as 90 deg: its curvature below that of a beta violation.

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/height_function.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

/// A half-plane a . (x, z) <= b of the (x, z) section.
struct HalfPlane {
  Eigen::Vector2d a;
  double b;
};

using Polygon2 = std::vector<Eigen::Vector2d>;

Polygon2 clip(const Polygon2& polygon, const HalfPlane& half) {
  Polygon2 out;
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    const Eigen::Vector2d& p = polygon[v];
    const Eigen::Vector2d& q = polygon[(v + 1) % polygon.size()];
    const double sp = half.a.dot(p) - half.b, sq = half.a.dot(q) - half.b;
    if (sp <= 0.0) {
      out.push_back(p);
    }
    if ((sp < 0.0 && sq > 0.0) || (sp > 0.0 && sq < 0.0)) {
      out.push_back(p + sp / (sp - sq) * (q - p));
    }
  }
  return out;
}

double area(const Polygon2& polygon) {
  double sum = 0.0;
  for (std::size_t v = 0; v < polygon.size(); ++v) {
    const Eigen::Vector2d& p = polygon[v];
    const Eigen::Vector2d& q = polygon[(v + 1) % polygon.size()];
    sum += 0.5 * (p.x() * q.y() - p.y() * q.x());
  }
  return sum;
}

/// The grid of `cells` cubes of edge h from the origin, open where wall.a . (x, z) <= wall.b
/// (wall.a the unit wall normal in (x, z), out of the fluid), and the liquid fraction per open
/// volume of {liquid.a . (x, z) <= liquid.b}.
struct PlanarWallCase {
  mesher::CutCellGrid grid;
  std::vector<double> c;
};

PlanarWallCase planar_wall_case(const Eigen::Vector3i& cells, double h, const HalfPlane& wall,
                                const HalfPlane& liquid) {
  PlanarWallCase out{mesher::make_box_grid(cells, h), {}};
  mesher::CutCellGrid& grid = out.grid;
  auto square = [&](int i, int k) {
    const double x = i * h, z = k * h;
    return Polygon2{{x, z}, {x + h, z}, {x + h, z + h}, {x, z + h}};
  };
  // The open length fraction of a face edge from p to q (a segment in (x, z)).
  auto open_fraction = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const double sp = wall.a.dot(p) - wall.b, sq = wall.a.dot(q) - wall.b;
    if (sp <= 0.0 && sq <= 0.0) {
      return 1.0;
    }
    if (sp >= 0.0 && sq >= 0.0) {
      return 0.0;
    }
    return sp < 0.0 ? sp / (sp - sq) : sq / (sq - sp);
  };
  out.c.assign(grid.cell_count(), 0.0);
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        const Polygon2 open = clip(square(i, k), wall);
        const double open_area = open.size() >= 3 ? area(open) : 0.0;
        const double fraction = open_area / (h * h); // round-off of the clipped area: 1e-16
        grid.open_volume_fraction[n] =
            fraction > 1.0 - 1e-12 ? 1.0 : (fraction < 1e-12 ? 0.0 : fraction);
        if (open_area > 0.0) {
          const Polygon2 wet = clip(open, liquid);
          out.c[n] = wet.size() >= 3 ? std::clamp(area(wet) / open_area, 0.0, 1.0) : 0.0;
        }
      }
    }
  }
  // Apertures: x faces are edges along z, z faces edges along x, y faces the open section.
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i <= cells.x(); ++i) {
        auto& aperture = grid.open_area_fraction[0][grid.face_index(0, i, j, k)];
        if (aperture > 0.0) {
          aperture = open_fraction({i * h, k * h}, {i * h, (k + 1) * h});
        }
      }
    }
  }
  for (int k = 0; k <= cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        auto& aperture = grid.open_area_fraction[2][grid.face_index(2, i, j, k)];
        if (aperture > 0.0) {
          aperture = open_fraction({i * h, k * h}, {(i + 1) * h, k * h});
        }
      }
    }
  }
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j <= cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        auto& aperture = grid.open_area_fraction[1][grid.face_index(1, i, j, k)];
        if (aperture > 0.0) {
          aperture = grid.open_volume_fraction[grid.cell_index(i, std::min(j, cells.y() - 1), k)];
        }
      }
    }
  }
  // Wall patches: the wall segment inside each cut cell, its midpoint as the centroid.
  for (int k = 0; k < cells.z(); ++k) {
    for (int j = 0; j < cells.y(); ++j) {
      for (int i = 0; i < cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        const double open = grid.open_volume_fraction[n];
        if (!(open > 0.0 && open < 1.0)) {
          continue;
        }
        Polygon2 on_wall;
        for (const Eigen::Vector2d& p : clip(square(i, k), wall)) {
          if (std::abs(wall.a.dot(p) - wall.b) < 1e-12 * h) {
            on_wall.push_back(p);
          }
        }
        if (on_wall.size() != 2) {
          throw std::logic_error("planar_wall_case: a cut cell without one wall segment");
        }
        const Eigen::Vector2d mid = 0.5 * (on_wall[0] + on_wall[1]);
        grid.wall_area[n] = (on_wall[1] - on_wall[0]).norm() * h;
        grid.wall_normal[n] = Eigen::Vector3d(wall.a.x(), 0.0, wall.a.y());
        grid.wall_centroid[n] = Eigen::Vector3d(mid.x(), (j + 0.5) * h, mid.y());
      }
    }
  }
  return out;
}

TEST(NinetyDegreeCutWall, TiltedPlaneGetsTheMirrorCurvatureAtAVerticalWall) {
  const double h = 1e-3;
  const double w = 0.3; // the wall this fraction of a cell into column 1
  const double x_wall = (1.0 + w) * h;
  const double slope = 0.05;
  const double z0 = 4.4 * h;
  const PlanarWallCase setup =
      planar_wall_case({10, 4, 9}, h, {Eigen::Vector2d(-1.0, 0.0), -x_wall},
                       {Eigen::Vector2d(-slope, 1.0), z0 - slope * x_wall});
  const CurvatureField kappa = curvature(setup.grid, setup.c, 0.5 * pi);
  const double wall_slope = slope * (1.0 - 2.0 * w) / 2.0;
  const double expected =
      -slope * (1.0 + 2.0 * w) / std::pow(1.0 + wall_slope * wall_slope, 1.5) / h;
  // Column 9 meets the box's face at x = 10 h, a mirror plane: H(1) = H(0), so kappa h =
  // s / (1 + (s / 2)^2)^(3/2) there (the same push back, from the grid-aligned wall).
  const double expected_box = slope / std::pow(1.0 + 0.25 * slope * slope, 1.5) / h;
  double worst_wall = 0.0, worst_box = 0.0, worst_other = 0.0;
  int wall_cells = 0, box_cells = 0, other_cells = 0;
  for (int k = 0; k < 9; ++k) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 1; i < 10; ++i) {
        const std::size_t n = setup.grid.cell_index(i, j, k);
        if (setup.c[n] <= 1e-9 || setup.c[n] >= 1.0 - 1e-9) {
          continue;
        }
        if (i == 1) {
          worst_wall = std::max(worst_wall, std::abs(kappa.curvature[n] / expected - 1.0));
          ++wall_cells;
        } else if (i == 9) {
          worst_box = std::max(worst_box, std::abs(kappa.curvature[n] / expected_box - 1.0));
          ++box_cells;
        } else {
          worst_other = std::max(worst_other, std::abs(kappa.curvature[n]) * h);
          ++other_cells;
        }
      }
    }
  }
  std::printf("vertical wall at w = %.2f, plane of slope %.2f: %d cut-wall cells, kappa h %.6f "
              "expected, max relative error measured %.2e; %d box-wall cells, kappa h %.6f "
              "expected, %.2e; tolerance 1e-9; %d other cells, max |kappa| h measured %.2e, "
              "tolerance 1e-9\n",
              w, slope, wall_cells, expected * h, worst_wall, box_cells, expected_box * h,
              worst_box, other_cells, worst_other);
  EXPECT_EQ(wall_cells, 4);
  EXPECT_LT(worst_wall, 1e-9);
  EXPECT_EQ(box_cells, 4);
  EXPECT_LT(worst_box, 1e-9);
  EXPECT_GT(other_cells, 0);
  EXPECT_LT(worst_other, 1e-9);
}

TEST(NinetyDegreeCutWall, PlaneAtNinetyDegreesToASlopedWallReadsAsNinetyDegrees) {
  const double h = 1e-3;
  const double beta = 10.0 * pi / 180.0; // the wall's tilt from the vertical
  // Fluid where x >= 1.3 h + tan(beta) (z - 4.5 h): the wall leans into the fluid.
  const HalfPlane wall{Eigen::Vector2d(-std::cos(beta), std::sin(beta)),
                       -1.3 * h * std::cos(beta) + 4.5 * h * std::sin(beta)};
  // The plane through (1.3 h, 4.5 h) with normal (tan(beta), 1) / |.|: perpendicular to the wall.
  const double slope = -std::tan(beta);
  const HalfPlane liquid{Eigen::Vector2d(-slope, 1.0), 4.5 * h - slope * 1.3 * h};
  const PlanarWallCase setup = planar_wall_case({10, 4, 10}, h, wall, liquid);
  const CurvatureField kappa = curvature(setup.grid, setup.c, 0.5 * pi);
  double worst_wall = 0.0;
  int wall_cells = 0;
  for (std::size_t n = 0; n < setup.grid.cell_count(); ++n) {
    if (setup.grid.wall_area[n] > 0.0 && setup.c[n] > 1e-9 && setup.c[n] < 1.0 - 1e-9) {
      worst_wall = std::max(worst_wall, std::abs(kappa.curvature[n]) * h);
      ++wall_cells;
    }
  }
  // The bound is physical, not this scheme's error: a plane that meets a vertical wall at
  // 90 deg + beta gets |kappa| h ~ (1 + w) tan(beta) at the wall (first test), so a wall cell below
  // tan(beta) reads the plane as nearer 90 deg than a beta violation. Without the rise term the
  // wall cell gets 2.0 tan(beta), with its sign flipped 3.5 tan(beta). What remains with it
  // is the bias of heights read through cut cells whose open fraction changes along the column
  // (c is the liquid per open volume), which the footprint centroid of the mid-level section does
  // not remove.
  std::printf("wall %.0f deg from the vertical, the plane at 90 deg to it: %d cut interfacial "
              "cells, max |kappa| h measured %.4f, tolerance tan(beta) = %.4f\n",
              beta * 180.0 / pi, wall_cells, worst_wall, std::tan(beta));
  EXPECT_EQ(wall_cells, 4);
  EXPECT_LT(worst_wall, std::tan(beta));
}

} // namespace
} // namespace sloshkit::vof
