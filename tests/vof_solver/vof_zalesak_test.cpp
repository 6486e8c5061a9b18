// Zalesak's slotted sphere in 3-D (Enright, Fedkiw, Ferziger & Mitchell 2002, JCP 183:83,
// sec. 6.2), scaled to the unit cube: sphere R = 0.15 at (0.5, 0.75, 0.5), slot |x - 0.5| <= 0.025
// from the bottom of the sphere up to y = 0.725 through all z, one revolution about the axis
// through (0.5, 0.5) along z. At 50^3 (R = 7.5 h, slot 2.5 h wide, Enright's 100^3 halved) the
// sharp slot corners are what a PLIC scheme smears; the test checks conservation, boundedness and
// the L1 error after one revolution, and at half a revolution, where the body is on the other side
// of the axis (its centroid 0.5 m = 25 h away), the L1 error against the exactly rotated body and
// the centroid against the rotated initial centroid.
//
// Tolerances at half a revolution, set from what an interface-capturing scheme must resolve rather
// than from this scheme's error: L1 <= A h / 4 (A the interface area of the exact body: on average
// the interface within a quarter cell of its exact place, normal to itself; a body shifted rigidly
// by d has L1 ~ A d / 2, so this also holds the phase error to h / 2), and the centroid within
// h / 10 of the exact one (a centroid-preserving scheme moves it with the flow; smearing of the
// slot corners is symmetric about the slot and barely moves it). A scheme that does not move the
// body has L1 = 2 V and a centroid error of 25 h; a velocity 10 % slow leaves it 3.9 h behind.

#include "vof_test_fields.hpp"

#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace {

using namespace sloshkit;

// Half a revolution about the z axis through (0.5, 0.5): x -> (1 - x, 1 - y, z), its own inverse.
Eigen::Vector3d half_turn(const Eigen::Vector3d& x) {
  return {1.0 - x.x(), 1.0 - x.y(), x.z()};
}

template <typename Body>
void expect_half_turn_exact(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                            const std::vector<double>& c0, const Body& body) {
  const std::vector<double> c_exact = vof::volume_fraction_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return body(half_turn(x)); }, 4);
  const double h = grid.spacing;
  const double l1 = vof::test::l1_error(grid, c, c_exact);
  const double l1_tolerance = 0.25 * h * vof::test::interface_area(grid, c_exact);
  const Eigen::Vector3d start = vof::test::liquid_centroid(grid, c0);
  const Eigen::Vector3d centroid = vof::test::liquid_centroid(grid, c);
  const Eigen::Vector3d exact = half_turn(start);
  const double centroid_error = (centroid - exact).norm();
  std::cout << "Zalesak sphere 50^3, half a revolution: L1 error against the rotated body measured "
            << l1 << " m^3 (" << l1 / vof::liquid_volume(grid, c0)
            << " of the body volume), tolerance A h / 4 = " << l1_tolerance
            << " m^3; centroid moved " << (centroid - start).norm() << " m (exact "
            << (exact - start).norm() << " m), error measured " << centroid_error / h
            << " h, tolerance 0.1 h\n";
  EXPECT_LT(l1, l1_tolerance);
  EXPECT_LT(centroid_error, 0.1 * h);
}

TEST(VofZalesak, SlottedSphereOneRevolutionAt50Cubed) {
  constexpr double pi = 3.14159265358979323846;
  const int n = 50;
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(n), 1.0 / n);
  const Eigen::Vector3d centre(0.5, 0.75, 0.5);
  auto slotted_sphere = [&](const Eigen::Vector3d& x) {
    const double sphere = (x - centre).norm() - 0.15;
    // Signed distance to the slot box |x - 0.5| <= 0.025, y <= 0.725 (unbounded below and in z).
    const double qx = std::abs(x.x() - 0.5) - 0.025, qy = x.y() - 0.725;
    const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
    const double slot = outside + std::min(std::max(qx, qy), 0.0);
    return std::max(sphere, -slot); // sphere minus slot
  };
  const std::vector<double> c0 = vof::volume_fraction_from_level_set(grid, slotted_sphere, 4);
  const Eigen::Vector3d omega(0.0, 0.0, 2.0 * pi); // one revolution per second
  const Eigen::Vector3d axis_point(0.5, 0.5, 0.0);
  const vof::test::VectorPotential potential = [&](const Eigen::Vector3d& x) {
    Eigen::Vector3d r = x - axis_point;
    r.z() = 0.0;
    return Eigen::Vector3d(-0.5 * r.squaredNorm() * omega); // curl = omega x r
  };
  const std::array<std::vector<double>, 3> u =
      vof::test::face_velocity_from_potential(grid, potential);
  const double dt_limit = 0.5 * 0.01 / vof::max_sweep_courant_number(grid, u, 0.01);
  const int steps = 2 * static_cast<int>(std::ceil(0.5 / dt_limit)); // even: half a turn exists
  const double dt = 1.0 / steps;
  std::vector<double> c = c0;
  const double volume0 = vof::liquid_volume(grid, c);
  double c_min = 1.0, c_max = 0.0;
  for (int step = 0; step < steps; ++step) {
    if (step == steps / 2) {
      expect_half_turn_exact(grid, c, c0, slotted_sphere);
    }
    vof::advect_volume_fraction(grid, u, dt, step, c, nullptr);
    const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    c_min = std::min(c_min, *lo);
    c_max = std::max(c_max, *hi);
  }
  const double l1 = vof::test::l1_error(grid, c, c0);
  const double volume_change = std::abs(vof::liquid_volume(grid, c) - volume0) / volume0;
  const double tolerance = 0.12;
  std::cout << "Zalesak sphere 50^3, one revolution (" << steps << " steps): L1 error measured "
            << l1 / volume0 << " of the body volume (" << l1 << " m^3), tolerance " << tolerance
            << "; volume change measured " << volume_change
            << ", tolerance 1e-12; c range measured [" << c_min << ", " << c_max
            << "], tolerance [-1e-12, 1 + 1e-12]\n";
  EXPECT_LT(l1 / volume0, tolerance);
  EXPECT_LE(volume_change, 1e-12);
  EXPECT_GE(c_min, -1e-12);
  EXPECT_LE(c_max, 1.0 + 1e-12);
}

} // namespace
