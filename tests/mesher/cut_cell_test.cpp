// Cut-cell grid of the SPICEsat tank: the sum of open volumes against the analytic volume, the
// closed-surface identity per cell, wall areas against closed forms, per-cell volumes against an
// independent integration order, determinism across thread counts, the tiny-cell policy.

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/mesher/unresolved_geometry.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

using namespace sloshkit::mesher;

namespace {

constexpr double mm = 1e-3;
constexpr double pi = 3.14159265358979323846;

TankSpec spicesat_spec(TankAxis axis = TankAxis::x) {
  TankSpec spec;
  spec.inside_diameter = 90 * mm;
  spec.straight_length = 129.5 * mm;
  spec.axis = axis;
  spec.centre = Eigen::Vector3d(0.15, 0.0, 0.0);
  return spec;
}

// Adaptive Simpson, used only by the test as an integrator independent of the library's.
double simpson(const std::function<double(double)>& f, double a, double b, double tolerance,
               int depth = 30) {
  const double m = 0.5 * (a + b);
  const double fa = f(a), fm = f(m), fb = f(b);
  const std::function<double(double, double, double, double, double, double, double, int)> step =
      [&](double x0, double x1, double f0, double f1, double fmid, double whole, double tol,
          int level) {
        const double xm = 0.5 * (x0 + x1);
        const double fl = f(0.5 * (x0 + xm));
        const double fr = f(0.5 * (xm + x1));
        const double left = (xm - x0) / 6.0 * (f0 + 4.0 * fl + fmid);
        const double right = (x1 - xm) / 6.0 * (fmid + 4.0 * fr + f1);
        if (level <= 0 || std::abs(left + right - whole) <= 15.0 * tol) {
          return left + right + (left + right - whole) / 15.0;
        }
        return step(x0, xm, f0, fmid, fl, left, 0.5 * tol, level - 1) +
               step(xm, x1, fmid, f1, fr, right, 0.5 * tol, level - 1);
      };
  return step(a, b, fa, fb, fm, (b - a) / 6.0 * (fa + 4.0 * fm + fb), tolerance, depth);
}

} // namespace

TEST(MesherCutCellGrid, OpenVolumeSumMatchesAnalyticVolume) {
  const Tank tank(spicesat_spec());
  for (const double spacing : {3 * mm, 1.5 * mm}) {
    const auto start = std::chrono::steady_clock::now();
    const CutCellGrid grid = build_cut_cell_grid(tank, spacing);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double error = std::abs(open_volume(grid) / tank.volume() - 1.0);
    std::printf("spacing %.2f mm: %d x %d x %d cells, %zu cut, open volume %.6f mm^3, analytic "
                "%.6f mm^3, measured relative error %.3g, tolerance 1e-11 (build %.2f s)\n",
                spacing / mm, grid.cells.x(), grid.cells.y(), grid.cells.z(), cut_cell_count(grid),
                open_volume(grid) / (mm * mm * mm), tank.volume() / (mm * mm * mm), error, seconds);
    EXPECT_LE(error, 1e-11);
  }
}

TEST(MesherCutCellGrid, OtherTanksAxesAndCentres) {
  struct Case {
    const char* name;
    TankSpec spec;
  };
  std::vector<Case> cases;
  for (const TankAxis axis : {TankAxis::y, TankAxis::z}) {
    TankSpec spec = spicesat_spec(axis);
    spec.centre = Eigen::Vector3d(0.0123, -0.0071, 0.15);
    spec.lower_head = korbbogen_head();
    spec.upper_head = ellipsoidal_2_to_1_head();
    cases.push_back(
        {axis == TankAxis::y ? "Korbbogen/2:1, axis y" : "Korbbogen/2:1, axis z", spec});
  }
  TankSpec flat = spicesat_spec(TankAxis::x);
  flat.lower_head = flat_head();
  flat.centre = Eigen::Vector3d::Zero();
  flat.upper_head = hemispherical_head();
  flat.straight_length = 0.128; // the plate at s = -64 mm lies on a plane of the 4 mm grid
  cases.push_back({"flat/hemisphere, plate on a grid plane", flat});
  cases.push_back({"sphere", sphere_tank_spec(0.09, Eigen::Vector3d(0.001, 0.002, 0.003))});
  for (const Case& c : cases) {
    const Tank tank(c.spec);
    const CutCellGrid grid = build_cut_cell_grid(tank, 4 * mm);
    const double error = std::abs(open_volume(grid) / tank.volume() - 1.0);
    std::printf("%s: open volume relative error measured %.3g, tolerance 1e-11\n", c.name, error);
    EXPECT_LE(error, 1e-11) << c.name;
    // Closed-surface identity: the apertures' area vector and the wall integral agree.
    double worst = 0.0;
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          const std::size_t cell = grid.cell_index(i, j, k);
          const Eigen::Vector3d from_faces = wall_area_vector(grid, i, j, k);
          if (grid.open_volume_fraction[cell] <= 0.0) {
            continue;
          }
          const Eigen::Vector3d& n = grid.wall_normal[cell];
          const Eigen::Vector3d across = from_faces - from_faces.dot(n) * n;
          worst = std::max(worst, across.norm() / (grid.spacing * grid.spacing));
          EXPECT_LE(from_faces.norm(),
                    grid.wall_area[cell] * (1.0 + 1e-9) + 1e-12 * grid.spacing * grid.spacing);
        }
      }
    }
    std::printf("%s: closed-surface identity, worst |faces x n| / h^2 measured %.3g, tolerance "
                "1e-9\n",
                c.name, worst);
    EXPECT_LE(worst, 1e-9) << c.name;
  }
}

TEST(MesherCutCellGrid, CylinderWallPatchesMatchClosedForm) {
  const Tank tank(spicesat_spec());
  const CutCellGrid grid = build_cut_cell_grid(tank, 3 * mm);
  const double h = grid.spacing;
  const double big_r = tank.radius();
  double worst_area = 0.0;
  double worst_vector = 0.0;
  int checked = 0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t cell = grid.cell_index(i, j, k);
        const Eigen::Vector3d lower =
            grid.origin + h * Eigen::Vector3d(i, j, k) - tank.spec().centre;
        // Cells wholly in the straight part (axis x), cut by the cylinder.
        if (lower.x() < -0.06 || lower.x() + h > 0.06 || grid.wall_area[cell] <= 0.0) {
          continue;
        }
        // Arcs of the circle inside the transverse square, found independently of the library's
        // arc routine: sample the inside test, then bisect every change to round-off.
        const auto inside = [&](double theta) {
          const double y = big_r * std::cos(theta);
          const double z = big_r * std::sin(theta);
          return y >= lower.y() && y <= lower.y() + h && z >= lower.z() && z <= lower.z() + h;
        };
        const int samples = 3600;
        double angle = 0.0;
        Eigen::Vector2d vector = Eigen::Vector2d::Zero();
        double start = inside(0.0) ? 0.0 : -1.0;
        for (int m = 1; m <= samples; ++m) {
          double a = 2.0 * pi * (m - 1) / samples;
          double b = 2.0 * pi * m / samples;
          const bool was = inside(a);
          if (was == inside(b)) {
            continue;
          }
          for (int it = 0; it < 100; ++it) {
            const double mid = 0.5 * (a + b);
            (inside(mid) == was ? a : b) = mid;
          }
          const double edge = 0.5 * (a + b);
          if (was) {
            angle += edge - start;
            vector +=
                Eigen::Vector2d(std::sin(edge) - std::sin(start), std::cos(start) - std::cos(edge));
          } else {
            start = edge;
          }
        }
        if (inside(2.0 * pi)) {
          angle += 2.0 * pi - start;
          vector += Eigen::Vector2d(-std::sin(start), std::cos(start) - 1.0);
        }
        worst_area =
            std::max(worst_area, std::abs(grid.wall_area[cell] - big_r * h * angle) / (h * h));
        const Eigen::Vector3d from_faces = wall_area_vector(grid, i, j, k);
        worst_vector =
            std::max(worst_vector,
                     (Eigen::Vector2d(from_faces.y(), from_faces.z()) - big_r * h * vector).norm() /
                         (h * h));
        ++checked;
        if (checked >= 40) {
          break;
        }
      }
    }
  }
  std::printf("cylinder patches (%d): wall area vs R h dtheta measured %.3g h^2, area vector vs "
              "R h int n dtheta measured %.3g h^2, tolerance 1e-10 h^2\n",
              checked, worst_area, worst_vector);
  EXPECT_GE(checked, 40);
  EXPECT_LE(worst_area, 1e-10);
  EXPECT_LE(worst_vector, 1e-10);
}

TEST(MesherCutCellGrid, HeadCellVolumesMatchTransverseIntegration) {
  // Independent order of integration: V = int int |[s0, s1] ∩ [s_lo(rho), s_hi(rho)]| dp dq, the
  // axial interval from the inverse head profile, by nested adaptive Simpson.
  const Tank tank(spicesat_spec());
  const CutCellGrid grid = build_cut_cell_grid(tank, 3 * mm);
  const double h = grid.spacing;
  const double half = 0.5 * tank.spec().straight_length;
  const HeadGeometry& head = tank.head(TankEnd::upper);
  double worst = 0.0;
  int checked = 0;
  for (int k = grid.cells.z() / 2; k < grid.cells.z() && checked < 12; ++k) {
    for (int i = 0; i < grid.cells.x() && checked < 12; ++i) {
      const int j = grid.cells.y() / 2 + (k + i) % 5;
      const std::size_t cell = grid.cell_index(i, j, k);
      const Eigen::Vector3d lower = grid.origin + h * Eigen::Vector3d(i, j, k) - tank.spec().centre;
      const double f = grid.open_volume_fraction[cell];
      if (lower.x() < half + 1e-3 || f <= 0.0 || f >= 1.0) {
        continue;
      }
      const auto length = [&](double p, double q) {
        const double rho = std::hypot(p, q);
        if (rho >= tank.radius()) {
          return 0.0;
        }
        const double top = half + head_height_at_radius(head, tank.radius(), rho);
        return std::max(0.0, std::min(lower.x() + h, top) - lower.x());
      };
      const auto row = [&](double p) {
        return simpson([&](double q) { return length(p, q); }, lower.z(), lower.z() + h,
                       1e-14 * h * h, 40);
      };
      const double independent = simpson(row, lower.y(), lower.y() + h, 1e-13 * h * h * h, 40);
      worst = std::max(worst, std::abs(independent - f * grid.cell_volume()) / grid.cell_volume());
      ++checked;
    }
  }
  std::printf("head cut cells (%d): |V_grid - V_transverse| / h^3 measured %.3g, tolerance 1e-9\n",
              checked, worst);
  EXPECT_GE(checked, 12);
  EXPECT_LE(worst, 1e-9);
}

TEST(MesherCutCellGrid, IdenticalWithOneAndTwoThreads) {
  const Tank tank(spicesat_spec());
  omp_set_num_threads(1);
  const CutCellGrid one = build_cut_cell_grid(tank, 4 * mm);
  omp_set_num_threads(2);
  const CutCellGrid two = build_cut_cell_grid(tank, 4 * mm);
  EXPECT_EQ(one.open_volume_fraction, two.open_volume_fraction);
  EXPECT_EQ(one.wall_area, two.wall_area);
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(one.open_area_fraction[d], two.open_area_fraction[d]);
  }
  for (std::size_t c = 0; c < one.cell_count(); ++c) {
    ASSERT_EQ(one.wall_normal[c], two.wall_normal[c]);
    ASSERT_EQ(one.wall_centroid[c], two.wall_centroid[c]);
  }
}

TEST(MesherCutCellGrid, SmallCellPolicyRemovesReportedVolumeAndKeepsIdentity) {
  const Tank tank(spicesat_spec());
  CutCellGrid grid = build_cut_cell_grid(tank, 3 * mm);
  const double before = open_volume(grid);
  const SmallCellReport report = close_small_cells(grid, 0.05);
  const double after = open_volume(grid);
  std::printf("closing cells below 5%%: %zu cells, %.4f mm^3 (%.3g of the tank) removed; "
              "bookkeeping error measured %.3g mm^3, tolerance 1e-13 of the tank\n",
              report.cells_closed, report.volume_removed / (mm * mm * mm),
              report.volume_removed / before,
              std::abs(before - after - report.volume_removed) / (mm * mm * mm));
  EXPECT_GT(report.cells_closed, 0u);
  EXPECT_LT(report.largest_fraction_closed, 0.05);
  EXPECT_NEAR(before - after, report.volume_removed, 1e-13 * before);
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t cell = grid.cell_index(i, j, k);
        const double f = grid.open_volume_fraction[cell];
        ASSERT_TRUE(f == 0.0 || f >= 0.05);
        if (f > 0.0) {
          const Eigen::Vector3d v = wall_area_vector(grid, i, j, k);
          const Eigen::Vector3d& n = grid.wall_normal[cell];
          ASSERT_LE((v - v.dot(n) * n).norm(), 1e-9 * grid.spacing * grid.spacing);
        } else {
          for (int d = 0; d < 3; ++d) {
            Eigen::Vector3i upper(i, j, k);
            upper[d] += 1;
            ASSERT_EQ(grid.open_area_fraction[d][grid.face_index(d, i, j, k)], 0.0);
            ASSERT_EQ(
                grid.open_area_fraction[d][grid.face_index(d, upper.x(), upper.y(), upper.z())],
                0.0);
          }
        }
      }
    }
  }
  EXPECT_THROW(close_small_cells(grid, 1.0), std::invalid_argument);
}

TEST(MesherCutCellGrid, RejectsBadSpacing) {
  const Tank tank(spicesat_spec());
  EXPECT_THROW(build_cut_cell_grid(tank, 0.0), std::invalid_argument);
  EXPECT_THROW(build_cut_cell_grid(tank, std::nan("")), std::invalid_argument);
  EXPECT_THROW(build_cut_cell_grid(tank, 0.012), std::invalid_argument); // 7.5 cells across D
  EXPECT_THROW(build_cut_cell_grid(tank, 1e-3, 1000), std::invalid_argument);
  try {
    build_cut_cell_grid(tank, 0.02);
  } catch (const std::invalid_argument& error) {
    std::printf("message: %s\n", error.what());
  }
}

// A head 4.5 um deep on a 6 mm grid, and a crown of radius 90 km: their integrals cannot reach the
// tolerance, and bisecting without a bound never finished. The evaluation budget ends the build
// with UnresolvedGeometryError, carried out of the OpenMP loop; 5 s is 25 times the measured
// 0.2 s and far below an unbounded bisection.
TEST(MesherCutCellGrid, UnresolvableHeadsEndInAnErrorWithinSeconds) {
  HeadSpec shallow = ellipsoidal_2_to_1_head();
  shallow.depth_factor = 1e-4 * 0.5;
  HeadSpec flat_crown = torispherical_head(1e6, 0.06);
  for (const HeadSpec& head : {shallow, flat_crown}) {
    TankSpec spec = spicesat_spec();
    spec.lower_head = head;
    spec.upper_head = head;
    const Tank tank(spec);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_THROW(build_cut_cell_grid(tank, 6 * mm), UnresolvedGeometryError);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("head kind %d: UnresolvedGeometryError after %.3f s\n", static_cast<int>(head.kind),
                seconds);
    EXPECT_LT(seconds, 5.0);
  }
}
