// Inertial oscillation (docs/benchmarks.md section 4): in a frame spinning at constant w, a uniform
// velocity u0 perpendicular to w obeys du/dt = -2 w x u and turns about w at 2 |w|,
//   u(t) = R(-2 w t) u0   (rotation about w by the angle -2 |w| t).
// The flow solver's domain is a closed box (no periodic boundaries), in which a uniform flow is
// not divergence-free; the centrifugal part is a gradient that the balanced-force projection
// absorbs. So the test drives the solver's Coriolis step alone (body_acceleration.hpp: the
// energy-neutral cell-based operator with its Cayley time step) on a uniform field in a box of
// water, over one period pi / |w| in 40 steps, and measures the direction error of the velocity
// far from the walls (where the walls' influence, which travels about one cell per step with
// weight ~ (|w| dt)^distance, is below round-off) at every step against the exact rotation, and
// the kinetic energy of the whole box (Cayley: conserved to round-off). An explicit Euler
// Coriolis step would lag (2 |w| dt)^3 / 3 per step, 5e-2 rad over the period, and grow the
// velocity by 64 %; the plain Cayley step (tau = dt / 2) would lag 1.3e-2 rad.

#include "body_acceleration.hpp"
#include "mac_geometry.hpp"

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/fluid_state.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

double kinetic_energy(const detail::FaceArray& mass, const detail::FaceArray& u) {
  long double sum = 0.0L; // extended precision: the sum over 10^5 faces, not the scheme, would
                          // otherwise set the measured energy error (~1e-12 in double)
  for (std::size_t e = 0; e < 3; ++e) {
    for (std::size_t f = 0; f < u[e].size(); ++f) {
      sum += 0.5L * mass[e][f] * u[e][f] * static_cast<long double>(u[e][f]);
    }
  }
  return static_cast<double>(sum);
}

TEST(NsInertialOscillation, UniformVelocityTurnsAtTwiceTheFrameRate) {
  const int n = 28;
  const double h = 0.005;
  const mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i(n, n, n), h, Eigen::Vector3d::Constant(-0.5 * n * h));
  const detail::MacGeometry mac = detail::make_mac_geometry(grid);
  std::vector<double> cell_mass;
  detail::compute_cell_masses(grid, std::vector<double>(grid.cell_count(), 1.0),
                              Fluids{}.liquid_density, Fluids{}.gas_density, cell_mass);
  detail::FaceArray face_mass;
  detail::compute_face_masses(grid, mac, cell_mass, face_mass);

  FrameMotion frame;
  frame.angular_velocity = Eigen::Vector3d(0.3, -0.5, 1.1); // not along a grid axis
  const Eigen::Vector3d axis = frame.angular_velocity.normalized();
  const Eigen::Vector3d u0 = 0.02 * axis.unitOrthogonal();
  const double spin = frame.angular_velocity.norm();
  const int steps = 40;
  const double dt = pi / spin / steps; // one period of the oscillation

  detail::FaceArray u;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    u[ue].assign(grid.face_count(e), 0.0);
    for (std::size_t f = 0; f < u[ue].size(); ++f) {
      u[ue][f] = mac.open[ue][f] ? u0[e] : 0.0;
    }
  }
  const double energy0 = kinetic_energy(face_mass, u);
  const int margin = 10; // cells between the measured faces and the walls
  double direction_error = 0.0;
  double energy_error = 0.0;
  double turned = 0.0;
  detail::FaceArray acceleration;
  for (int step = 1; step <= steps; ++step) {
    detail::compute_face_body_acceleration(grid, mac, frame, u, cell_mass, dt, acceleration);
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      const Eigen::Vector3i extent = grid.face_extent(e);
      for (int k = 0; k < extent.z(); ++k) {
        for (int j = 0; j < extent.y(); ++j) {
          for (int i = 0; i < extent.x(); ++i) {
            const std::size_t f = grid.face_index(e, i, j, k);
            if (mac.open[ue][f]) {
              // Coriolis only: the position part (centrifugal) goes into the pressure.
              const double centrifugal =
                  detail::position_acceleration(frame, detail::face_centre(grid, e, i, j, k))[e];
              u[ue][f] += dt * (acceleration[ue][f] - centrifugal);
            }
          }
        }
      }
    }
    const Eigen::Vector3d exact = Eigen::AngleAxisd(-2.0 * spin * dt * step, axis) * u0;
    turned = std::max(turned, (exact - u0).norm() / u0.norm());
    for (int e = 0; e < 3; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      for (int k = margin; k < n - margin; ++k) {
        for (int j = margin; j < n - margin; ++j) {
          for (int i = margin; i < n - margin; ++i) {
            const double value = u[ue][grid.face_index(e, i, j, k)];
            direction_error = std::max(direction_error, std::abs(value - exact[e]) / u0.norm());
          }
        }
      }
    }
    energy_error = std::max(energy_error, std::abs(kinetic_energy(face_mass, u) / energy0 - 1.0));
  }
  std::printf("inertial oscillation, one period in %d steps, |w| = %.3f rad/s: velocity turned by "
              "up to %.3f |u0|; max |u - R(-2 w t) u0| / |u0| over the steps measured %.3e, "
              "tolerance 1e-8\n",
              steps, spin, turned, direction_error);
  std::printf("inertial oscillation: max |E/E0 - 1| over the whole box measured %.3e, tolerance "
              "1e-13\n",
              energy_error);
  EXPECT_GT(turned, 1.9); // the test follows a full turn
  EXPECT_LT(direction_error, 1e-8);
  EXPECT_LT(energy_error, 1e-13);
}

} // namespace
} // namespace sloshkit::vof
