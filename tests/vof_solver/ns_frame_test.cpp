// The body-frame accelerations in balanced-force form: a closed box full of water, offset from the
// frame origin O, in a frame that spins (w), spins up (w') and accelerates (a_O), under gravity.
// a(r) = g - a_O - w' x r - w x (w x r) evaluated on the faces: its centripetal part is a discrete
// gradient, so with w' = 0 the liquid stays at rest, and the wall load must be the inertial load of
// the frozen liquid, F = sum_c m_c a(x_c), M_O = sum_c x_c x m_c a(x_c) (docs/equations.md, the
// rigid part of F_s and Gamma_s). With w' != 0 the Euler term is not a gradient and drives the
// liquid: then the momentum balance still closes (wall load vs momentum-balance estimate).

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cstdio>

namespace sloshkit::vof {
namespace {

Eigen::Vector3d frame_acceleration(const FrameMotion& f, const Eigen::Vector3d& r) {
  return f.gravity - f.origin_acceleration - f.angular_acceleration.cross(r) -
         f.angular_velocity.cross(f.angular_velocity.cross(r));
}

TEST(NsFrame, FullBoxInASpinningAcceleratingFrameCarriesTheRigidLoad) {
  const mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i(8, 6, 10), 0.005, Eigen::Vector3d(0.01, 0.13, -0.02));
  FlowSolver solver(grid, Fluids{});
  FluidState state = solver.make_state(std::vector<double>(grid.cell_count(), 1.0));
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  frame.origin_acceleration = Eigen::Vector3d(0.3, -0.2, 0.1);
  frame.angular_velocity = Eigen::Vector3d(0.2, -0.4, 1.5);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const double mass = Fluids{}.liquid_density * grid.cell_volume();
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const Eigen::Vector3d x = grid.cell_centre(i, j, k);
        force += mass * frame_acceleration(frame, x);
        moment += x.cross(mass * frame_acceleration(frame, x));
      }
    }
  }
  double max_velocity = 0.0;
  double force_error = 0.0;
  double moment_error = 0.0;
  for (int n = 0; n < 200; ++n) {
    const StepReport report = solver.step(state, frame, 0.005);
    max_velocity = std::max(max_velocity, report.max_velocity);
    force_error = std::max(force_error, (report.wall_loads.force - force).norm() / force.norm());
    moment_error = std::max(moment_error, (report.wall_loads.moment_about_origin - moment).norm() /
                                              moment.norm());
  }
  std::printf("spinning full box, 200 steps: max|u| measured %.3e m/s, tolerance 1e-8\n",
              max_velocity);
  std::printf("spinning full box: wall force vs sum m a(x) measured %.3e, tolerance 1e-9\n",
              force_error);
  std::printf("spinning full box: wall moment about O vs sum x x m a(x) measured %.3e, "
              "tolerance 1e-9\n",
              moment_error);
  EXPECT_LT(max_velocity, 1e-8);
  EXPECT_LT(force_error, 1e-9);
  EXPECT_LT(moment_error, 1e-9);

  // Spin-up: the Euler acceleration is not a gradient and sets the liquid moving.
  frame.angular_acceleration = Eigen::Vector3d(0.0, 0.0, 2.0);
  double mismatch = 0.0;
  double moved = 0.0;
  for (int n = 0; n < 50; ++n) {
    const StepReport report = solver.step(state, frame, 0.005);
    mismatch = std::max(mismatch, (report.momentum_balance_force - report.wall_loads.force).norm() /
                                      report.wall_loads.force.norm());
    moved = std::max(moved, report.max_velocity);
  }
  std::printf("spin-up (w' = 2 rad/s^2): max|u| %.3e m/s; wall load vs momentum balance measured "
              "%.3e, tolerance 1e-9\n",
              moved, mismatch);
  EXPECT_GT(moved, 1e-4);
  EXPECT_LT(mismatch, 1e-9);
}

} // namespace
} // namespace sloshkit::vof
