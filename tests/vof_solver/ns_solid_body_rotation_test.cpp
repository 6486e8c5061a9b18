// Solid-body rotation (docs/benchmarks.md section 4): a closed upright cylinder, partly filled,
// spun at constant w about its axis with gravity along the axis. Started with a flat surface at
// rest in the rotating frame (solid-body rotation with the tank), the liquid adjusts
// (inertia-gravity waves, viscous spin-down through the Ekman layers, time scale H / sqrt(nu w))
// and comes to rest in the rotating frame with the paraboloid surface
//   z_s(r) = z0 + w^2 r^2 / (2 g),   z0 from the liquid volume,
// (the centrifugal potential -w^2 r^2 / 2 plus g z constant on the free surface). Measured: the
// surface height of every column of full cells (the liquid depth sum_k c_k h of the column) against
// z_s at the column's centre radius at 6 s, the change of those heights from 4.5 s to 6 s (steady
// by then: the kinetic energy is constant to 1e-3 from 4 s on) and the largest velocity in the
// liquid. A viscous liquid (50 mPa s) keeps the adjustment short; the final state does not depend
// on the viscosity. What remains in motion is a steady circulation of the air and, weaker, of the
// liquid next to the surface (measured 1.4e-2 m/s, 2 % of w R, in the liquid): the centrifugal
// force on the staircase density jump is not an exact discrete gradient, so the balanced-force
// equilibrium is not exact as it is for gravity alone.

#include "ns_test_grids.hpp"

#include "sloshkit/vof_solver/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace sloshkit::vof {
namespace {

TEST(NsSolidBodyRotation, SurfaceBecomesTheParaboloid) {
  const double radius = 0.045;
  const double height = 0.09;
  const int cells_per_radius = 6; // h = 7.5 mm
  const mesher::CutCellGrid grid =
      test::make_upright_cylinder_grid(radius, height, cells_per_radius);
  const double h = grid.spacing;
  const double g = 9.81;
  const double depth = 0.045;
  const double rise = 2.5 * h; // w^2 R^2 / (2 g): the paraboloid spans 2.5 cells
  const double w = std::sqrt(2.0 * g * rise) / radius;
  Fluids fluids;
  fluids.liquid_viscosity = 0.05;
  FlowSolver solver(grid, fluids, test::test_options());
  FluidState state = solver.make_state(
      test::liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) { return x.z() - depth; }));
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -g);
  frame.angular_velocity = Eigen::Vector3d(0.0, 0.0, w);
  auto column_surfaces = [&]() {
    std::vector<double> surface(static_cast<std::size_t>(grid.cells.x() * grid.cells.y()), 0.0);
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          surface[static_cast<std::size_t>(i + grid.cells.x() * j)] +=
              state.volume_fraction[grid.cell_index(i, j, k)] * h;
        }
      }
    }
    return surface;
  };
  const double settled_time = 4.5;
  const double end_time = 6.0;
  std::vector<double> settled;
  while (state.time < end_time - 1e-9) {
    const double target = state.time < settled_time - 1e-9 ? settled_time : end_time;
    solver.step(state, frame, std::min(0.01, target - state.time));
    if (settled.empty() && state.time >= settled_time - 1e-9) {
      settled = column_surfaces();
    }
  }
  const std::vector<double> final_surface = column_surfaces();
  double surface_change = 0.0;
  for (std::size_t n = 0; n < final_surface.size(); ++n) {
    surface_change = std::max(surface_change, std::abs(final_surface[n] - settled[n]));
  }
  // Largest velocity in the liquid (faces between two cells with c > 0.99; the air above the
  // surface keeps a weak circulation where the centrifugal force meets the density jump).
  double max_velocity = 0.0;
  test::for_each_interior_face(grid, [&](int e, const Eigen::Vector3i& /*right*/,
                                         const Eigen::Vector3i& /*left*/, std::size_t f,
                                         std::size_t l, std::size_t r) {
    if (state.volume_fraction[r] > 0.99 && state.volume_fraction[l] > 0.99) {
      max_velocity =
          std::max(max_velocity, std::abs(state.face_velocity[static_cast<std::size_t>(e)][f]));
    }
  });
  // z0 from the volume over the columns' open areas.
  const double volume = solver.liquid_volume(state);
  double area = 0.0;
  double paraboloid = 0.0;
  for (int j = 0; j < grid.cells.y(); ++j) {
    for (int i = 0; i < grid.cells.x(); ++i) {
      const double a = grid.open_volume_fraction[grid.cell_index(i, j, 0)] * h * h;
      const Eigen::Vector3d x = grid.cell_centre(i, j, 0);
      area += a;
      paraboloid += a * w * w * (x.x() * x.x() + x.y() * x.y()) / (2.0 * g);
    }
  }
  const double z0 = (volume - paraboloid) / area;
  double surface_error = 0.0;
  double centre_height = 0.0;
  double centre_radius = 1.0;
  double rim_height = 0.0;
  double rim_radius = 0.0;
  int columns = 0;
  for (int j = 0; j < grid.cells.y(); ++j) {
    for (int i = 0; i < grid.cells.x(); ++i) {
      if (grid.open_volume_fraction[grid.cell_index(i, j, 0)] < 1.0) {
        continue; // cut columns: the depth sum needs the full cross-section
      }
      const double surface = final_surface[static_cast<std::size_t>(i + grid.cells.x() * j)];
      const Eigen::Vector3d x = grid.cell_centre(i, j, 0);
      const double r = std::hypot(x.x(), x.y());
      const double exact = z0 + w * w * r * r / (2.0 * g);
      surface_error = std::max(surface_error, std::abs(surface - exact));
      if (r < centre_radius) {
        centre_radius = r;
        centre_height = surface;
      }
      if (r > rim_radius) {
        rim_radius = r;
        rim_height = surface;
      }
      ++columns;
    }
  }
  std::printf("solid-body rotation, w = %.3f rad/s, h = %.2f mm, %d full columns, t = %.1f s: "
              "surface rise from r = %.4f m to r = %.4f m measured %.5f m (paraboloid %.5f m)\n",
              w, 1e3 * h, columns, end_time, centre_radius, rim_radius, rim_height - centre_height,
              w * w * (rim_radius * rim_radius - centre_radius * centre_radius) / (2.0 * g));
  std::printf("solid-body rotation: max |z_s - (z0 + w^2 r^2 / 2g)| over the columns measured "
              "%.3e m, tolerance %.3e m (half a cell)\n",
              surface_error, 0.5 * h);
  std::printf("solid-body rotation: max change of the column surfaces from %.1f s to %.1f s "
              "measured %.3e m, tolerance %.3e m (h / 50, at rest)\n",
              settled_time, end_time, surface_change, 0.02 * h);
  std::printf("solid-body rotation: max |u| in the liquid relative to the tank at the end "
              "measured %.3e m/s, tolerance %.3e m/s (5 %% of w R; the steady spurious current)\n",
              max_velocity, 0.05 * w * radius);
  EXPECT_LT(surface_error, 0.5 * h);
  EXPECT_LT(surface_change, 0.02 * h);
  EXPECT_LT(max_velocity, 0.05 * w * radius);
  EXPECT_GT(rim_height - centre_height, 1.0 * h); // the surface did rise at the rim
}

} // namespace
} // namespace sloshkit::vof
