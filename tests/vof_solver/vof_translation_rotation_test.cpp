// Translation and solid-body rotation of a sphere in a closed box, and the
// thread-count independence of the advection. The box walls carry no flux (open area 0); the
// velocity is uniform/rigid inside, so only the gas-filled wall cells see a non-zero divergence,
// where c = c_c = 0 keeps c = 0 exactly.
//
// Both motions are also checked where the sphere has moved (the translated sphere; the rotation at
// half a turn, 0.4 m = 12.8 h from its start): the L1 error against the exactly moved sphere and
// the liquid centroid against the analytically moved one. Tolerances from what the scheme must
// resolve, not from its error: L1 <= A h / 4 at half a turn (A = 4 pi R^2: the interface on average
// within a quarter cell of the exact one; a rigid shift d gives L1 ~ A d / 2), the centroid within
// h / 10 (advection moves the centroid with the flow; the error of a consistent scheme is
// symmetric smearing, which does not move it). A velocity 10 % off misplaces the centroid by 1.3 h
// (rotation) and 2.2 h (translation).

#include "vof_test_fields.hpp"

#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>

namespace {

using namespace sloshkit;
using vof::test::VectorPotential;

constexpr double pi = 3.14159265358979323846;

struct Outcome {
  double l1_error, volume_change, c_min, c_max;
  int steps;
  std::vector<double> c; ///< at the end
};

// Advects c0 for `duration` with the steady field u (CFL 0.5) and compares with c_exact; with
// `halfway`, an even number of steps and c at duration / 2 stored there.
Outcome advect(const mesher::CutCellGrid& grid, const std::array<std::vector<double>, 3>& u,
               double duration, std::vector<double> c, const std::vector<double>& c_exact,
               std::vector<double>* halfway = nullptr) {
  const double dt_limit = 0.5 * grid.spacing / vof::max_sweep_courant_number(grid, u, grid.spacing);
  const int steps = halfway ? 2 * static_cast<int>(std::ceil(0.5 * duration / dt_limit))
                            : static_cast<int>(std::ceil(duration / dt_limit));
  const double dt = duration / steps;
  const double volume0 = vof::liquid_volume(grid, c);
  Outcome out{0.0, 0.0, 1.0, 0.0, steps, {}};
  for (int step = 0; step < steps; ++step) {
    if (halfway && step == steps / 2) {
      *halfway = c;
    }
    vof::advect_volume_fraction(grid, u, dt, step, c, nullptr);
    const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    out.c_min = std::min(out.c_min, *lo);
    out.c_max = std::max(out.c_max, *hi);
  }
  out.l1_error = vof::test::l1_error(grid, c, c_exact);
  out.volume_change = std::abs(vof::liquid_volume(grid, c) - volume0) / volume0;
  out.c = std::move(c);
  return out;
}

std::vector<double> sphere(const mesher::CutCellGrid& grid, const Eigen::Vector3d& centre,
                           double radius) {
  return vof::volume_fraction_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return (x - centre).norm() - radius; }, 4);
}

// The centroid of c against the exact centroid `exact` of the body that started at `start`.
void expect_centroid(const char* name, const mesher::CutCellGrid& grid,
                     const std::vector<double>& c, const Eigen::Vector3d& start,
                     const Eigen::Vector3d& exact) {
  const Eigen::Vector3d centroid = vof::test::liquid_centroid(grid, c);
  const double error = (centroid - exact).norm() / grid.spacing;
  std::cout << name << ": centroid moved " << (centroid - start).norm() << " m (exact "
            << (exact - start).norm() << " m), error measured " << error << " h, tolerance 0.1 h\n";
  EXPECT_LT(error, 0.1);
}

void print(const char* name, const Outcome& o, double l1_tolerance) {
  std::cout << name << " (" << o.steps << " steps): L1 error measured " << o.l1_error
            << " m^3, tolerance " << l1_tolerance << "; volume change measured " << o.volume_change
            << ", tolerance 1e-12; c range measured [" << o.c_min << ", " << o.c_max
            << "], tolerance [-1e-12, 1 + 1e-12]\n";
}

TEST(VofTranslation, DiagonalTranslationOfASphereAt32Cubed) {
  const int n = 32;
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(n), 1.0 / n);
  const Eigen::Vector3d velocity(1.0, 1.0, 1.0);
  std::array<std::vector<double>, 3> u;
  for (int d = 0; d < 3; ++d) {
    u[static_cast<std::size_t>(d)].assign(grid.face_count(d), velocity[d]);
  }
  const double duration = 0.4;
  const Eigen::Vector3d start(0.3, 0.3, 0.3);
  const std::vector<double> c0 = sphere(grid, start, 0.15);
  const std::vector<double> c_end = sphere(grid, start + duration * velocity, 0.15);
  const Outcome o = advect(grid, u, duration, c0, c_end);
  const double tolerance = 6e-4; // sphere volume 1.41e-2 m^3
  print("translation 32^3, R = 4.8 h, 0.4 m along (1,1,1)", o, tolerance);
  const Eigen::Vector3d centroid0 = vof::test::liquid_centroid(grid, c0);
  expect_centroid("translation 32^3", grid, o.c, centroid0, centroid0 + duration * velocity);
  EXPECT_LT(o.l1_error, tolerance);
  EXPECT_LE(o.volume_change, 1e-12);
  EXPECT_GE(o.c_min, -1e-12);
  EXPECT_LE(o.c_max, 1.0 + 1e-12);
}

TEST(VofRotation, OneRevolutionAboutTheBodyDiagonalAt32Cubed) {
  const int n = 32;
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(n), 1.0 / n);
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 1.0, 1.0).normalized();
  const Eigen::Vector3d centre = Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d omega = 2.0 * pi * axis; // one revolution per second
  // u = omega x r = curl(-|r|^2 omega / 2)
  const VectorPotential potential = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(-0.5 * (x - centre).squaredNorm() * omega);
  };
  const std::array<std::vector<double>, 3> u =
      vof::test::face_velocity_from_potential(grid, potential);
  const Eigen::Vector3d sphere_centre = centre + 0.2 * Eigen::Vector3d(1.0, -1.0, 0.0).normalized();
  const std::vector<double> c0 = sphere(grid, sphere_centre, 0.15);
  std::vector<double> c_half;
  const Outcome o = advect(grid, u, 1.0, c0, c0, &c_half);
  const double tolerance = 1.5e-3;
  print("rotation 32^3, R = 4.8 h, one turn about (1,1,1)", o, tolerance);
  // Half a turn about the axis through `centre`: r -> 2 (axis . r) axis - r.
  auto half_turn = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d r = x - centre;
    return Eigen::Vector3d(centre + 2.0 * axis.dot(r) * axis - r);
  };
  const double l1_half =
      vof::test::l1_error(grid, c_half, sphere(grid, half_turn(sphere_centre), 0.15));
  const double l1_half_tolerance = 0.25 * grid.spacing * 4.0 * pi * 0.15 * 0.15;
  std::cout << "rotation 32^3, half a turn: L1 error against the rotated sphere measured "
            << l1_half << " m^3, tolerance A h / 4 = " << l1_half_tolerance << " m^3\n";
  EXPECT_LT(l1_half, l1_half_tolerance);
  const Eigen::Vector3d centroid0 = vof::test::liquid_centroid(grid, c0);
  expect_centroid("rotation 32^3, half a turn", grid, c_half, centroid0, half_turn(centroid0));
  EXPECT_LT(o.l1_error, tolerance);
  EXPECT_LE(o.volume_change, 1e-12);
  EXPECT_GE(o.c_min, -1e-12);
  EXPECT_LE(o.c_max, 1.0 + 1e-12);
}

TEST(VofAdvection, ResultIsIdenticalWithOneAndTwoThreads) {
  const int n = 32; // above the serial threshold of the sweep
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(n), 1.0 / n);
  const VectorPotential potential = [&](const Eigen::Vector3d& x) {
    const double sx = std::sin(pi * x.x()), sy = std::sin(pi * x.y()), sz = std::sin(pi * x.z());
    return Eigen::Vector3d(0.0, -sx * sx * sz * sz * std::sin(2 * pi * x.y()) / pi,
                           sx * sx * sy * sy * std::sin(2 * pi * x.z()) / pi);
  };
  const std::array<std::vector<double>, 3> u =
      vof::test::face_velocity_from_potential(grid, potential);
  const std::vector<double> c0 = sphere(grid, Eigen::Vector3d(0.35, 0.35, 0.35), 0.15);
  std::array<std::vector<double>, 2> result;
  std::array<vof::VofFluxes, 2> fluxes;
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    std::vector<double> c = c0;
    for (int step = 0; step < 10; ++step) {
      vof::advect_volume_fraction(grid, u, 0.004, step, c,
                                  &fluxes[static_cast<std::size_t>(threads - 1)]);
    }
    result[static_cast<std::size_t>(threads - 1)] = c;
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_TRUE(result[0] == result[1]) << "c differs between 1 and 2 threads";
  for (std::size_t d = 0; d < 3; ++d) {
    EXPECT_TRUE(fluxes[0].liquid_volume[d] == fluxes[1].liquid_volume[d]);
  }
}

TEST(VofAdvection, RejectsTooLargeTimeStepsAndFlowThroughTheBoundary) {
  const mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i::Constant(4), 0.25);
  std::array<std::vector<double>, 3> u;
  for (int d = 0; d < 3; ++d) {
    u[static_cast<std::size_t>(d)].assign(grid.face_count(d), d == 0 ? 1.0 : 0.0);
  }
  std::vector<double> c(grid.cell_count(), 0.3);
  EXPECT_NEAR(vof::max_sweep_courant_number(grid, u, 0.1), 0.4, 1e-14);
  EXPECT_THROW(vof::advect_volume_fraction(grid, u, 0.2, 0, c, nullptr), std::invalid_argument);
  mesher::CutCellGrid open_grid = grid;
  open_grid.open_area_fraction[0][open_grid.face_index(0, 0, 1, 1)] = 1.0;
  EXPECT_THROW(vof::advect_volume_fraction(open_grid, u, 0.05, 0, c, nullptr),
               std::invalid_argument);
  std::vector<double> wrong_size(3, 0.0);
  EXPECT_THROW(vof::advect_volume_fraction(grid, u, 0.05, 0, wrong_size, nullptr),
               std::invalid_argument);
}

TEST(VofAdvection, SweepOrderAlternatesSymmetrically) {
  EXPECT_EQ(vof::sweep_order(0), (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(vof::sweep_order(1), (std::array<int, 3>{2, 1, 0}));
  EXPECT_EQ(vof::sweep_order(2), vof::sweep_order(0));
  EXPECT_THROW(vof::sweep_order(-1), std::invalid_argument);
}

} // namespace
