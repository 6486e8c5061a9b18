// Wall loads that close with surface tension: a zero-g meniscus at rest in a closed upright
// cylinder (R = 45 mm, flat bottom and top, water under air, sigma = 0.0728 N/m, theta = 40 deg
// through the liquid). The equilibrium interface is the spherical cap of radius R / cos(theta),
// the gas pressure exceeds the liquid's by 2 sigma cos(theta) / R, so the walls alone carry
//
//   F_p,z = (p_gas - p_liquid) pi R^2 = 2 pi R sigma cos(theta) = 15.8 mN
//
// (the top wall is wetted by gas, the bottom by liquid, the side-wall pressures cancel). The
// contact line pulls the wall by as much the other way, so the true net force on the tank is zero:
// in zero g nothing else acts on the fluid. The test checks both halves against the closed form,
// the independent reference, and the net wall load, pressure plus contact line, against zero and
// against the fluid's momentum balance (the other code path for the same load).

#include "ns_test_grids.hpp"

#include "sloshkit/vof_solver/flow_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(NsContactLineLoad, WallLoadsOfAZeroGMeniscusAtRestCloseWithTheContactLine) {
  const double radius = 0.045;
  const double theta = 40.0 * pi / 180.0;
  const double sigma = 0.0728;
  const mesher::CutCellGrid grid = test::make_upright_cylinder_grid(radius, 1.5 * radius, 12);
  Fluids fluids; // water and air at 20 C
  fluids.surface_tension = sigma;
  fluids.contact_angle = theta;
  FlowSolver solver(grid, fluids, test::test_options());
  // The exact cap with its contact line at z = R.
  const double meniscus_radius = radius / std::cos(theta);
  const double depth = meniscus_radius * (1.0 - std::sin(theta));
  const Eigen::Vector3d sphere_centre(0.0, 0.0, radius - depth + meniscus_radius);
  FluidState state =
      solver.make_state(test::liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) {
        return meniscus_radius - (x - sphere_centre).norm();
      }));

  // 1 s, about half the lowest capillary period of the meniscus. The discrete cap is not the
  // discrete equilibrium (the contact cells' curvature is a few per cent off), so parasitic
  // currents of a few cm/s in the gas make the fluid's momentum, and so the net load, fluctuate by
  // about 2 % of 2 pi R sigma cos(theta) about zero: the time means are compared.
  const double end_time = 1.0;
  const FrameMotion zero_g;
  WallLoads mean;
  Eigen::Vector3d balance_mean = Eigen::Vector3d::Zero();
  double largest_difference = 0.0; // max over steps of |wall + cut-face excess - balance|, N
  double largest_excess = 0.0;     // max over steps of |cut-face pressure excess|, N
  while (state.time < end_time * (1.0 - 1e-12)) {
    const StepReport report = solver.step(state, zero_g, end_time - state.time);
    const double weight = report.dt / end_time;
    mean.pressure_force += weight * report.wall_loads.pressure_force;
    mean.contact_line_force += weight * report.wall_loads.contact_line_force;
    mean.force += weight * report.wall_loads.force;
    balance_mean += weight * report.momentum_balance_force;
    largest_difference =
        std::max(largest_difference, (report.wall_loads.force + report.cut_face_pressure_excess -
                                      report.momentum_balance_force)
                                         .norm());
    largest_excess = std::max(largest_excess, report.cut_face_pressure_excess.norm());
  }
  const double closed_form = 2.0 * pi * radius * sigma * std::cos(theta);
  std::printf("2 pi R sigma cos(theta) %.6e N; means: pressure %.6e, contact line %.6e, net %.3e "
              "(%.2f %%), momentum balance %.3e N; max |wall + cut-face excess - balance| %.3e N "
              "(the excess itself up to %.3e N)\n",
              closed_form, mean.pressure_force.z(), mean.contact_line_force.z(), mean.force.z(),
              100.0 * mean.force.z() / closed_form, balance_mean.z(), largest_difference,
              largest_excess);

  // Pressure on the walls and the contact-line pull, each against the closed form: 5 % covers the
  // height-function curvature of the cap at R/h = 12 (its contact cells are a few per cent off,
  // docs/contact_angle.md); a wall integral that lost the top or the bottom, a wrong jump or a
  // contact-line term of the wrong sign is off by 100 % or more.
  EXPECT_NEAR(mean.pressure_force.z(), closed_form, 0.05 * closed_form);
  EXPECT_NEAR(mean.contact_line_force.z(), -closed_form, 0.05 * closed_form);
  // Together they cancel: the net force on the tank is below 1 % of 2 pi R sigma cos(theta)
  // (100 % without the contact line), across the axis too.
  EXPECT_LT(std::abs(mean.force.z()), 0.01 * closed_form);
  EXPECT_LT(mean.force.head<2>().norm(), 0.01 * closed_form);
  // Step by step the wall loads plus the cut-face pressure excess equal the momentum balance: in
  // zero g without rotation no half cell carries a body force, so the two sum the same face forces
  // in different orders (the excess is the pressure the projection puts on cut faces beyond their
  // area, docs/vof_solver.md) and agree to round-off of the 15.8 mN terms, 1e-9 of it. Without the
  // excess the difference reaches 1.3e-10 N (8e-9) once the interface crosses cut faces (with the
  // step held at 4 ms).
  EXPECT_LT(largest_difference, 1e-9 * closed_form);
}

} // namespace
} // namespace sloshkit::vof
