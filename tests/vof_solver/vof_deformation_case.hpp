#pragma once
// LeVeque's 3-D deformation test (LeVeque 1996, SINUM 33:627; Enright et al. 2002): unit cube,
// sphere R = 0.15 at (0.35, 0.35, 0.35),
//   u = 2 sin^2(pi x) sin(2 pi y) sin(2 pi z) g(t), v = -sin(2 pi x) sin^2(pi y) sin(2 pi z) g(t),
//   w = -sin(2 pi x) sin(2 pi y) sin^2(pi z) g(t),  g(t) = cos(pi t / T),  T = 3,
// which returns the sphere to its initial place at t = T. u = curl A with
//   A = (0, -sin^2(pi x) sin^2(pi z) sin(2 pi y) / pi, sin^2(pi x) sin^2(pi y) sin(2 pi z) / pi)
//   g(t)
// (check: dA_z/dy = sin^2(pi x) sin(2 pi y) sin(2 pi z) and -dA_y/dz = the same, summing to u).
//
// At t = T / 2 (the largest stretch, no closed-form shape) the liquid centroid is checked against
// its path: by Reynolds transport d/dt int x dV = int u dV over the liquid, so the centroid must
// have moved by the time integral of the liquid-averaged analytic velocity (evaluated on the
// computed c at every step, trapezoidal in time). That integral samples the analytic field, a code
// path independent of the geometric face fluxes; it fails a scheme that does not move the liquid
// or moves it at the wrong speed.

#include "vof_test_fields.hpp"

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sloshkit::vof::test {

struct DeformationResult {
  double l1_error = 0.0;           ///< sum |c(T) - c_exact(0)| h^3, m^3
  double volume_change = 0.0;      ///< |V(T) - V(0)| / V(0)
  double c_min = 1.0, c_max = 0.0; ///< over all cells and steps
  int flotsam = 0; ///< cells > 3 h from the exact surface with c off its pure value by > 1e-6
  double misplaced_far = 0.0; ///< volume of liquid (gas) in those cells outside (inside), m^3
  double sphere_volume = 0.0; ///< initial liquid volume, m^3
  int steps = 0;
  double seconds = 0.0;
  double centroid_moved = 0.0;      ///< |x_c(T/2) - x_c(0)|, m
  double centroid_path_error = 0.0; ///< |x_c(T/2) - x_c(0) - int_0^{T/2} <u> dt|, m
};

inline DeformationResult run_leveque_deformation(int cells_per_side, double courant,
                                                 double period = 3.0) {
  constexpr double pi = 3.14159265358979323846;
  constexpr double radius = 0.15;
  const Eigen::Vector3d centre(0.35, 0.35, 0.35);
  const double h = 1.0 / cells_per_side;
  const mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i::Constant(cells_per_side), h);
  auto distance = [&](const Eigen::Vector3d& x) { return (x - centre).norm() - radius; };
  const std::vector<double> c_exact = volume_fraction_from_level_set(grid, distance, 4);
  const VectorPotential potential = [&](const Eigen::Vector3d& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    return Eigen::Vector3d(0.0, -sx * sx * sz * sz * std::sin(2 * pi * x.y()) / pi,
                           sx * sx * sy * sy * std::sin(2 * pi * x.z()) / pi);
  };
  const std::array<std::vector<double>, 3> u_peak = face_velocity_from_potential(grid, potential);
  // dt from the per-sweep Courant number at g = 1 (the largest), and T / dt an integer.
  const double trial_dt = h;
  const double dt_limit = courant * trial_dt / max_sweep_courant_number(grid, u_peak, trial_dt);
  const int steps = 2 * static_cast<int>(std::ceil(0.5 * period / dt_limit)); // T/2 a step end
  const double dt = period / steps;

  std::vector<double> c = c_exact;
  const double volume0 = liquid_volume(grid, c);
  DeformationResult result;
  result.steps = steps;
  result.sphere_volume = volume0;
  const PointField peak_velocity = [&](const Eigen::Vector3d& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    const double s2x = std::sin(2 * pi * x.x()), s2y = std::sin(2 * pi * x.y()),
                 s2z = std::sin(2 * pi * x.z());
    return Eigen::Vector3d(2.0 * sx * sx * s2y * s2z, -s2x * sy * sy * s2z, -s2x * s2y * sz * sz);
  };
  const Eigen::Vector3d centroid0 = liquid_centroid(grid, c);
  Eigen::Vector3d path = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = liquid_average(grid, c, peak_velocity); // at g(0) = 1
  const auto start = std::chrono::steady_clock::now();
  for (int step = 0; step < steps; ++step) {
    const double g = std::cos(pi * (step + 0.5) * dt / period);
    advect_volume_fraction(grid, scaled(u_peak, g), dt, step, c, nullptr);
    if (step < steps / 2) {
      const Eigen::Vector3d next =
          std::cos(pi * (step + 1) * dt / period) * liquid_average(grid, c, peak_velocity);
      path += 0.5 * dt * (rate + next);
      rate = next;
      if (step + 1 == steps / 2) {
        const Eigen::Vector3d moved = liquid_centroid(grid, c) - centroid0;
        result.centroid_moved = moved.norm();
        result.centroid_path_error = (moved - path).norm();
      }
    }
    const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    result.c_min = std::min(result.c_min, *lo);
    result.c_max = std::max(result.c_max, *hi);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.l1_error = l1_error(grid, c, c_exact);
  result.volume_change = std::abs(liquid_volume(grid, c) - volume0) / volume0;
  for (int k = 0; k < cells_per_side; ++k) {
    for (int j = 0; j < cells_per_side; ++j) {
      for (int i = 0; i < cells_per_side; ++i) {
        const double phi = distance(grid.cell_centre(i, j, k));
        const double value = c[grid.cell_index(i, j, k)];
        const double off = phi > 3 * h ? value : (phi < -3 * h ? 1.0 - value : 0.0);
        if (off > 1e-6) {
          ++result.flotsam;
        }
        result.misplaced_far += std::max(off, 0.0) * grid.cell_volume();
      }
    }
  }
  return result;
}

} // namespace sloshkit::vof::test
