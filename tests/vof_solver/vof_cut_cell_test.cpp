// Advection through cut cells: liquid carried along the wall of a closed cylinder that
// cuts the Cartesian grid. The cylinder (axis z through (0.5, 0.5), radius R) is built by hand on
// a make_box_grid: per cell the open volume fraction is the area of disc n square (prismatic
// cells), per x/y face the open length of its segment, per z face the same area as its cells.
//
// Velocity: u = curl (0, 0, f(z) psi(x, y)), psi = U Y (1 - r^2/R^2) (X = x - 0.5, Y = y - 0.5),
// f = 1 + 0.5 sin(2 pi z / L). psi = 0 on the wall, so the volume flux through the open part of a
// face is f-integral times the difference of psi between the ends of its open segment, with
// psi = 0 exactly at ends clipped by the wall. Around a cut cell these differences telescope:
// the FAVOR divergence sum a_f u_f h^2 vanishes to round-off. The flow forms two counter-rotating
// cells; the bottom one carries a liquid layer along the wall and back through the middle.
//
// The field is steady, so the exact solution at any time comes from the characteristics: a point
// holds liquid at t if its departure point (the ODE dx/dt = u(x) integrated back over t, classical
// Runge-Kutta) lay in the initial layer. The forward/back test compares with it at the turning
// time, where the layer has been carried round the wall: the L1 error within A h / 4 (A the
// interface area: the interface on average within a quarter cell of its exact place) and the
// liquid centroid within h / 10 of the exact one (the same fractions of a cell as the box tests in
// vof_translation_rotation_test.cpp, set by what the scheme must resolve, not by its error).

#include "vof_test_fields.hpp"

#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace {

using namespace sloshkit;

constexpr double pi = 3.14159265358979323846;

struct Cylinder {
  double radius;
  double centre = 0.5;
  /// Open part [lo, hi] of the segment [a, b] on the line at transverse offset `offset` from the
  /// axis.
  bool open_segment(double offset, double a, double b, double& lo, double& hi) const {
    const double half_chord_sq = radius * radius - offset * offset;
    if (half_chord_sq <= 0.0) {
      return false;
    }
    const double half_chord = std::sqrt(half_chord_sq);
    lo = std::max(a, centre - half_chord);
    hi = std::min(b, centre + half_chord);
    return hi > lo;
  }
  /// Area of the disc inside [x0, x1] x [y0, y1] (Gauss-Legendre over x between the kinks).
  double area(double x0, double x1, double y0, double y1) const {
    static const double node[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                   0.5384693101056831, 0.9061798459386640};
    static const double weight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                     0.4786286704993665, 0.2369268850561891};
    std::vector<double> cuts{x0, x1, centre - radius, centre + radius};
    for (const double y : {y0, y1}) {
      const double s = radius * radius - (y - centre) * (y - centre);
      if (s > 0.0) {
        cuts.push_back(centre - std::sqrt(s));
        cuts.push_back(centre + std::sqrt(s));
      }
    }
    std::sort(cuts.begin(), cuts.end());
    double sum = 0.0;
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
      const double a = std::max(cuts[p], x0), b = std::min(cuts[p + 1], x1);
      if (b <= a) {
        continue;
      }
      const int pieces = 16; // the piece next to x = centre +- R has a square-root end point
      for (int q = 0; q < pieces; ++q) {
        const double qa = a + (b - a) * q / pieces, qb = a + (b - a) * (q + 1) / pieces;
        for (int g = 0; g < 5; ++g) {
          const double x = 0.5 * (qa + qb) + 0.5 * (qb - qa) * node[g];
          double lo = 0.0, hi = 0.0;
          if (open_segment(x - centre, y0, y1, lo, hi)) {
            sum += 0.5 * (qb - qa) * weight[g] * (hi - lo);
          }
        }
      }
    }
    return sum;
  }
};

mesher::CutCellGrid cylinder_grid(int n, int nz, const Cylinder& cylinder) {
  const double h = 1.0 / n;
  mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(n, n, nz), h);
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        double fraction = cylinder.area(i * h, (i + 1) * h, j * h, (j + 1) * h) / (h * h);
        if (fraction > 1.0 - 1e-12) {
          fraction = 1.0; // quadrature round-off in cells entirely inside
        }
        grid.open_volume_fraction[grid.cell_index(i, j, k)] = fraction;
        if (k > 0) {
          grid.open_area_fraction[2][grid.face_index(2, i, j, k)] = fraction;
        }
      }
    }
  }
  for (int d = 0; d < 2; ++d) {
    const Eigen::Vector3i faces = grid.face_extent(d);
    for (int k = 0; k < faces.z(); ++k) {
      for (int j = 0; j < faces.y(); ++j) {
        for (int i = 0; i < faces.x(); ++i) {
          const Eigen::Vector3i f(i, j, k);
          const double line = f[d] * h;             // the face's plane x_d = line
          const double a = f[1 - d] * h, b = a + h; // its extent in the other horizontal direction
          double lo = 0.0, hi = 0.0;
          const double open =
              cylinder.open_segment(line - cylinder.centre, a, b, lo, hi) ? (hi - lo) / h : 0.0;
          grid.open_area_fraction[static_cast<std::size_t>(d)][grid.face_index(d, i, j, k)] = open;
        }
      }
    }
  }
  return grid;
}

std::array<std::vector<double>, 3> wall_following_velocity(const mesher::CutCellGrid& grid,
                                                           const Cylinder& cylinder, double speed) {
  const double h = grid.spacing;
  const double length = grid.cells.z() * h;
  auto psi = [&](double x, double y) {
    const double X = x - cylinder.centre, Y = y - cylinder.centre;
    return speed * Y * (1.0 - (X * X + Y * Y) / (cylinder.radius * cylinder.radius));
  };
  auto f_integral = [&](int k) { // integral of 1 + 0.5 sin(2 pi z / L) over [k h, (k+1) h]
    const double z0 = k * h, z1 = z0 + h;
    return h + 0.5 * length / (2 * pi) *
                   (std::cos(2 * pi * z0 / length) - std::cos(2 * pi * z1 / length));
  };
  std::array<std::vector<double>, 3> u;
  u[2].assign(grid.face_count(2), 0.0);
  for (int d = 0; d < 2; ++d) {
    const Eigen::Vector3i faces = grid.face_extent(d);
    std::vector<double>& ud = u[static_cast<std::size_t>(d)];
    ud.assign(grid.face_count(d), 0.0);
    for (int k = 0; k < faces.z(); ++k) {
      for (int j = 0; j < faces.y(); ++j) {
        for (int i = 0; i < faces.x(); ++i) {
          const Eigen::Vector3i f(i, j, k);
          const double line = f[d] * h, a = f[1 - d] * h, b = a + h;
          double lo = 0.0, hi = 0.0;
          const std::size_t index = grid.face_index(d, i, j, k);
          const double aperture = grid.open_area_fraction[static_cast<std::size_t>(d)][index];
          if (aperture <= 0.0 || !cylinder.open_segment(line - cylinder.centre, a, b, lo, hi)) {
            continue;
          }
          // psi at the segment ends, exactly 0 where the wall clips them.
          const double psi_lo = lo > a ? 0.0 : (d == 0 ? psi(line, lo) : psi(lo, line));
          const double psi_hi = hi < b ? 0.0 : (d == 0 ? psi(line, hi) : psi(hi, line));
          // x faces: flux = int u dy = psi(hi) - psi(lo); y faces: int v dx = -(psi(hi) - psi(lo)).
          const double flux = (d == 0 ? 1.0 : -1.0) * (psi_hi - psi_lo) * f_integral(k);
          ud[index] = flux / (aperture * h * h);
        }
      }
    }
  }
  return u;
}

// The continuum field of wall_following_velocity: u = f(z) (d psi / dy, -d psi / dx, 0).
Eigen::Vector3d wall_following_point_velocity(const Eigen::Vector3d& x, const Cylinder& cylinder,
                                              double length, double speed) {
  const double X = x.x() - cylinder.centre, Y = x.y() - cylinder.centre;
  const double r2 = cylinder.radius * cylinder.radius;
  const double f = 1.0 + 0.5 * std::sin(2 * pi * x.z() / length);
  return f * speed * Eigen::Vector3d(1.0 - (X * X + 3.0 * Y * Y) / r2, 2.0 * X * Y / r2, 0.0);
}

// Exact c at time t of the liquid that started in y < layer_top: per open cell the share of
// sample points inside the cylinder whose departure point lay below layer_top; 4 x 4 x 2 points
// first, 16 x 16 x 4 where those disagree (a partly filled cell).
std::vector<double> exact_layer(const mesher::CutCellGrid& grid, const Cylinder& cylinder,
                                double speed, double layer_top, double t) {
  const double h = grid.spacing, length = grid.cells.z() * h;
  const int rk_steps = 40;
  auto departed_in_layer = [&](Eigen::Vector3d x) {
    const double dt = -t / rk_steps;
    auto u = [&](const Eigen::Vector3d& p) {
      return wall_following_point_velocity(p, cylinder, length, speed);
    };
    for (int s = 0; s < rk_steps; ++s) {
      const Eigen::Vector3d k1 = u(x), k2 = u(x + 0.5 * dt * k1), k3 = u(x + 0.5 * dt * k2),
                            k4 = u(x + dt * k3);
      x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return x.y() < layer_top;
  };
  auto share = [&](int i, int j, int k, int n, int nz) {
    int inside = 0, liquid = 0;
    for (int c = 0; c < nz; ++c) {
      for (int b = 0; b < n; ++b) {
        for (int a = 0; a < n; ++a) {
          const Eigen::Vector3d x =
              grid.origin +
              h * Eigen::Vector3d(i + (a + 0.5) / n, j + (b + 0.5) / n, k + (c + 0.5) / nz);
          const double X = x.x() - cylinder.centre, Y = x.y() - cylinder.centre;
          if (X * X + Y * Y >= cylinder.radius * cylinder.radius) {
            continue;
          }
          ++inside;
          liquid += departed_in_layer(x) ? 1 : 0;
        }
      }
    }
    return inside > 0 ? static_cast<double>(liquid) / inside : -1.0;
  };
  std::vector<double> c(grid.cell_count(), 0.0);
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t index = grid.cell_index(i, j, k);
        if (!(grid.open_volume_fraction[index] > 0.0)) {
          continue;
        }
        const double coarse = share(i, j, k, 4, 2);
        const double value = (coarse == 0.0 || coarse == 1.0) ? coarse : share(i, j, k, 16, 4);
        c[index] = std::max(value, 0.0);
      }
    }
  }
  return c;
}

// c at the turning time t against the exact layer: L1 within A h / 4, centroid within h / 10.
void expect_exact_at_turn(const mesher::CutCellGrid& grid, const Cylinder& cylinder,
                          const std::vector<double>& c, const std::vector<double>& c0, double t) {
  const std::vector<double> c_exact = exact_layer(grid, cylinder, 1.0, 0.25, t);
  const double h = grid.spacing;
  const double l1 = vof::test::l1_error(grid, c, c_exact);
  const double l1_tolerance = 0.25 * h * vof::test::interface_area(grid, c_exact);
  const Eigen::Vector3d start = vof::test::liquid_centroid(grid, c0);
  const Eigen::Vector3d exact = vof::test::liquid_centroid(grid, c_exact);
  const Eigen::Vector3d centroid = vof::test::liquid_centroid(grid, c);
  std::cout << "cut-cell advection at the turn (t = " << t
            << " s): L1 error against the exact layer measured " << l1 << " m^3 ("
            << l1 / vof::liquid_volume(grid, c0)
            << " of the liquid), tolerance A h / 4 = " << l1_tolerance << " m^3; centroid moved "
            << (centroid - start).norm() / h << " h (exact " << (exact - start).norm() / h
            << " h), error measured " << (centroid - exact).norm() / h << " h, tolerance 0.1 h\n";
  EXPECT_LT(l1, l1_tolerance);
  EXPECT_LT((centroid - exact).norm(), 0.1 * h);
}

TEST(VofCutCell, LiquidCarriedAlongACylinderWallKeepsVolumeAndBounds) {
  const int n = 24, nz = 12;
  const Cylinder cylinder{0.4375}; // 10.5 cells: no cut cell below 1e-2 of a cell
  const mesher::CutCellGrid grid = cylinder_grid(n, nz, cylinder);
  double smallest = 1.0, disc = 0.0;
  std::size_t cut_cells = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) {
    const double a = grid.open_volume_fraction[c];
    disc += a * grid.cell_volume();
    if (a > 0.0 && a < 1.0) {
      smallest = std::min(smallest, a);
      ++cut_cells;
    }
  }
  const double exact = pi * cylinder.radius * cylinder.radius * nz * grid.spacing;
  std::cout << "cylinder grid: " << cut_cells << " cut cells, smallest open fraction " << smallest
            << ", open volume relative error measured " << std::abs(disc - exact) / exact
            << ", tolerance 1e-8\n";
  ASSERT_LT(std::abs(disc - exact) / exact, 1e-8);

  // Divergence check of the constructed field.
  const std::array<std::vector<double>, 3> u = wall_following_velocity(grid, cylinder, 1.0);
  double worst_divergence = 0.0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        double sum = 0.0;
        for (int d = 0; d < 3; ++d) {
          Eigen::Vector3i up(i, j, k);
          up[d] += 1;
          const auto& a = grid.open_area_fraction[static_cast<std::size_t>(d)];
          const auto& ud = u[static_cast<std::size_t>(d)];
          const std::size_t lo = grid.face_index(d, i, j, k),
                            hi = grid.face_index(d, up.x(), up.y(), up.z());
          sum += a[hi] * ud[hi] - a[lo] * ud[lo];
        }
        worst_divergence = std::max(worst_divergence, std::abs(sum));
      }
    }
  }
  std::cout << "FAVOR divergence of the wall-following field: measured max " << worst_divergence
            << " m/s (U = 1 m/s), tolerance 1e-13\n";
  ASSERT_LT(worst_divergence, 1e-13);

  // Liquid: the layer y < 0.25 of the cylinder, c = liquid / open volume per cell.
  std::vector<double> c(grid.cell_count(), 0.0);
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const std::size_t index = grid.cell_index(i, j, k);
        const double h = grid.spacing;
        const double open = grid.open_volume_fraction[index] * h * h;
        if (open > 0.0 && j * h < 0.25) {
          const double liquid =
              cylinder.area(i * h, (i + 1) * h, j * h, std::min((j + 1) * h, 0.25));
          c[index] = std::clamp(liquid / open, 0.0, 1.0);
        }
      }
    }
  }
  const std::vector<double> c0 = c;
  const double volume0 = vof::liquid_volume(grid, c);
  const double dt_limit = 0.5 * 0.01 / vof::max_sweep_courant_number(grid, u, 0.01);
  const int steps = static_cast<int>(std::ceil(0.4 / dt_limit));
  const double dt = 0.4 / steps;
  const std::array<std::vector<double>, 3> u_back = vof::test::scaled(u, -1.0);
  double c_min = 1.0, c_max = 0.0, worst_drift = 0.0;
  std::size_t wet_cut_cells_max = 0;
  for (int step = 0; step < 2 * steps; ++step) {
    if (step == steps) {
      expect_exact_at_turn(grid, cylinder, c, c0, 0.4);
    }
    vof::advect_volume_fraction(grid, step < steps ? u : u_back, dt, step, c, nullptr);
    const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    c_min = std::min(c_min, *lo);
    c_max = std::max(c_max, *hi);
    worst_drift = std::max(worst_drift, std::abs(vof::liquid_volume(grid, c) - volume0) / volume0);
    std::size_t wet_cut = 0;
    for (std::size_t index = 0; index < c.size(); ++index) {
      const double a = grid.open_volume_fraction[index];
      wet_cut += (a > 0.0 && a < 1.0 && c[index] > 1e-3) ? 1 : 0;
    }
    wet_cut_cells_max = std::max(wet_cut_cells_max, wet_cut);
  }
  const double l1 = vof::test::l1_error(grid, c, c0);
  std::cout << "cut-cell advection (" << 2 * steps
            << " steps, forward and back): volume drift measured " << worst_drift
            << ", tolerance 1e-12; c range measured [" << c_min << ", " << c_max
            << "], tolerance [-1e-12, 1 + 1e-12]; wet cut cells up to " << wet_cut_cells_max
            << " (tolerance >= 50); return L1 error measured " << l1 / volume0
            << " of the liquid volume, tolerance 0.05\n";
  EXPECT_LE(worst_drift, 1e-12);
  EXPECT_GE(c_min, -1e-12);
  EXPECT_LE(c_max, 1.0 + 1e-12);
  EXPECT_GE(wet_cut_cells_max, 50u);
  EXPECT_LT(l1 / volume0, 0.05);
}

// The same flow with small-cell merging (vof::SweepMerging, cells below half open): dt from the
// merged Courant number, re-evaluated every step, forward for 0.4 s and back. Conservation and
// bounds must hold as without merging. The return error is larger (a group shares one c in each
// sweep: 0.074 of the liquid against 0.014); it is held to A h / 4 of the initial layer (A its
// interface area, 0.079 of the liquid volume here: on average the interface back within a quarter
// cell of where it started). On this grid cut cells down to 0.006 of a cell have no non-small
// neighbour and keep setting dt, so the step count is printed; the larger step itself is asserted
// on the grid of the next test.
TEST(VofCutCell, MergingSmallCellsKeepsVolumeAndBoundsWithALargerStep) {
  const int n = 24, nz = 8;
  const Cylinder cylinder{0.4375};
  const mesher::CutCellGrid grid = cylinder_grid(n, nz, cylinder);
  const std::array<std::vector<double>, 3> u = wall_following_velocity(grid, cylinder, 1.0);
  const std::array<std::vector<double>, 3> u_back = vof::test::scaled(u, -1.0);
  std::vector<double> c(grid.cell_count(), 0.0);
  const double h = grid.spacing;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const std::size_t index = grid.cell_index(i, j, k);
        const double open = grid.open_volume_fraction[index] * h * h;
        if (open > 0.0 && j * h < 0.25) {
          const double liquid =
              cylinder.area(i * h, (i + 1) * h, j * h, std::min((j + 1) * h, 0.25));
          c[index] = std::clamp(liquid / open, 0.0, 1.0);
        }
      }
    }
  }
  const std::vector<double> c0 = c;
  const double volume0 = vof::liquid_volume(grid, c);
  // The layer's top y = 0.25 is a grid plane (no interfacial cell): its area is the chord times L.
  const double chord = 2.0 * std::sqrt(cylinder.radius * cylinder.radius - 0.25 * 0.25);
  const double l1_tolerance = 0.25 * h * chord * nz * h;
  const int unmerged_steps =
      2 * static_cast<int>(
              std::ceil(0.4 / (0.5 * 0.01 / vof::max_sweep_courant_number(grid, u, 0.01))));
  vof::SweepMerging merging = vof::make_sweep_merging(grid, 0.5);
  double c_min = 1.0, c_max = 0.0, worst_drift = 0.0;
  int steps = 0;
  for (int leg = 0; leg < 2; ++leg) {
    const std::array<std::vector<double>, 3>& velocity = leg == 0 ? u : u_back;
    double time = 0.0;
    while (time < 0.4 * (1.0 - 1e-12)) {
      std::vector<double> indicator = vof::cell_centred_indicator(c);
      vof::update_sweep_merging(grid, indicator, merging);
      const double limit =
          0.5 * 0.01 / vof::max_sweep_courant_number(grid, velocity, 0.01, &merging);
      const double dt = std::min(limit, 0.4 - time);
      vof::advect_volume_fraction(grid, velocity, dt, steps, c, nullptr, &merging);
      time += dt;
      ++steps;
      const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
      c_min = std::min(c_min, *lo);
      c_max = std::max(c_max, *hi);
      worst_drift =
          std::max(worst_drift, std::abs(vof::liquid_volume(grid, c) - volume0) / volume0);
    }
  }
  const double l1 = vof::test::l1_error(grid, c, c0);
  std::cout << "merged cut-cell advection: " << steps << " steps (without merging "
            << unmerged_steps << "); volume drift measured " << worst_drift
            << ", tolerance 1e-12; c range measured [" << c_min << ", " << c_max
            << "], tolerance [-1e-12, 1 + 1e-12]; return L1 error measured " << l1 / volume0
            << " of the liquid volume, tolerance A h / 4 = " << l1_tolerance / volume0 << "\n";
  EXPECT_LE(worst_drift, 1e-12);
  EXPECT_GE(c_min, -1e-12);
  EXPECT_LE(c_max, 1.0 + 1e-12);
  EXPECT_LT(l1, l1_tolerance);
}

// The larger step of the merging: with every small cell (open fraction < 1/2) in a group, no group
// is smaller than half a cell, and a group's end faces carry at most |u| h^2 dt each, so the merged
// Courant number is at most twice the uncut-cell one, max |u_f| dt / h; unmerged, a cell of open
// fraction a reaches up to 1 / a times it. On this cylinder (R = 9.84 h) every small cell has a
// non-small neighbour across an open face.
TEST(VofCutCell, MergingLimitsTheCourantNumberToTwiceTheUncutCellOne) {
  const int n = 24, nz = 8;
  const Cylinder cylinder{0.41};
  const mesher::CutCellGrid grid = cylinder_grid(n, nz, cylinder);
  const std::array<std::vector<double>, 3> u = wall_following_velocity(grid, cylinder, 1.0);
  const double dt = 0.01;
  double uncut = 0.0, smallest = 1.0;
  for (int d = 0; d < 3; ++d) {
    for (std::size_t f = 0; f < u[static_cast<std::size_t>(d)].size(); ++f) {
      if (grid.open_area_fraction[static_cast<std::size_t>(d)][f] > 0.0) {
        uncut = std::max(uncut, std::abs(u[static_cast<std::size_t>(d)][f]) * dt / grid.spacing);
      }
    }
  }
  for (const double a : grid.open_volume_fraction) {
    smallest = a > 0.0 ? std::min(smallest, a) : smallest;
  }
  vof::SweepMerging merging = vof::make_sweep_merging(grid, 0.5);
  std::vector<double> indicator(grid.cell_count(), 0.0); // all gas: one phase, every group forms
  vof::update_sweep_merging(grid, indicator, merging);
  std::size_t orphans = 0; // small cells with an open face along d but no group along d
  for (int d = 0; d < 3; ++d) {
    for (const vof::SweepMerging::SmallCell& small :
         merging.small_cells[static_cast<std::size_t>(d)]) {
      const bool open = small.aperture_low > 0.0 || small.aperture_high > 0.0;
      orphans += open && merging.group_of_cell[static_cast<std::size_t>(d)][small.cell] < 0 ? 1 : 0;
    }
  }
  ASSERT_EQ(orphans, 0u);
  const double merged = vof::max_sweep_courant_number(grid, u, dt, &merging);
  const double unmerged = vof::max_sweep_courant_number(grid, u, dt);
  std::cout << "R = 9.84 h cylinder, smallest open fraction " << smallest
            << ": uncut-cell Courant number " << uncut << ", unmerged " << unmerged
            << ", merged measured " << merged << " (step " << unmerged / merged
            << " times larger), tolerance <= 2 x uncut = " << 2.0 * uncut << "\n";
  EXPECT_GT(unmerged, 2.0 * uncut); // the grid has cells that need the merging
  EXPECT_LE(merged, 2.0 * uncut);
}

} // namespace
