// Wall-integrated against momentum-balance loads (docs/equations.md, "Frames and equations") on a
// sloshing case: the first lateral mode of the 1-g upright cylinder of ns_slosh_case.hpp (R = 45
// mm, h/R = 1, water/air, free slip, 12 cells per radius, 1.5 periods), O on the axis at the
// bottom. The wall loads (vof::WallLoads: pressure on the cut walls, wall shear, wall-layer
// momentum) are one estimate; the other is the rate of the fluid's discrete momentum and angular
// momentum about O,
//   F = sum_c m_c g - (P^{n+1} - P^n) / dt,  M_O = sum_c r_c x m_c g - (L^{n+1} - L^n) / dt,
// with the weight of c^{n+1} (the solver applies the body force with the step-end masses),
//   P = sum_f M_f u_f e_f,  L = sum_f M_f r_f x u_f e_f   (faces with a velocity unknown),
// (the CFD plant's loads, coupling/cfd_plant.cpp, with w = 0). Measured: the lateral force F_x and
// the pitching moment M_y (the sloshing parts; the weight's moment about the axis is zero), the
// largest difference over the run against the largest wall value. The difference is first order
// in h (measured 1.04 % / 1.24 % at 8 cells/R, 0.62 % / 0.64 % at 12): the wall integral takes
// the pressure of a cut cell at its centre, not at its wall.

#include "ns_slosh_case.hpp"

#include <Eigen/Geometry>

namespace sloshkit::vof::test {
namespace {

struct Momenta {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d weight_moment = Eigen::Vector3d::Zero();
};

Momenta fluid_momenta(const mesher::CutCellGrid& grid, const Fluids& fluids,
                      const FluidState& state, const Eigen::Vector3d& g) {
  std::vector<double> mass(grid.cell_count());
  for (std::size_t c = 0; c < mass.size(); ++c) {
    mass[c] = (fluids.gas_density +
               (fluids.liquid_density - fluids.gas_density) * state.volume_fraction[c]) *
              grid.open_volume_fraction[c] * grid.cell_volume();
  }
  Momenta m;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        m.weight_moment += grid.cell_centre(i, j, k).cross(mass[grid.cell_index(i, j, k)] * g);
      }
    }
  }
  test::for_each_interior_face(grid, [&](int e, const Eigen::Vector3i& right,
                                         const Eigen::Vector3i& /*left*/, std::size_t f,
                                         std::size_t cl, std::size_t cr) {
    if (!(grid.open_area_fraction[static_cast<std::size_t>(e)][f] > 0.0 &&
          grid.open_volume_fraction[cl] > 0.0 && grid.open_volume_fraction[cr] > 0.0)) {
      return;
    }
    Eigen::Vector3d r = grid.cell_centre(right.x(), right.y(), right.z());
    r[e] -= 0.5 * grid.spacing;
    const Eigen::Vector3d p = 0.5 * (mass[cl] + mass[cr]) *
                              state.face_velocity[static_cast<std::size_t>(e)][f] *
                              Eigen::Vector3d::Unit(e);
    m.linear += p;
    m.angular += r.cross(p);
  });
  return m;
}

TEST(NsLoadsBalance, WallAndMomentumBalanceLoadsAgreeOnTheLateralSlosh) {
  const mesher::CutCellGrid grid = make_upright_cylinder_grid(radius, 1.5 * radius, 12);
  FlowSolver solver(grid, Fluids{}, test_options(WallCondition::free_slip));
  const double a0 = 0.02 * radius;
  const double j1 = std::cyl_bessel_j(1.0, xi1);
  FluidState state = solver.make_state(liquid_from_level_set(grid, [&](const Eigen::Vector3d& x) {
    const double r = std::hypot(x.x(), x.y());
    const double cos_theta = r > 0.0 ? x.x() / r : 0.0;
    return x.z() - (depth + a0 * std::cyl_bessel_j(1.0, xi1 * r / radius) / j1 * cos_theta);
  }));
  FrameMotion frame;
  frame.gravity = Eigen::Vector3d(0.0, 0.0, -gravity);
  const double period = 1.0 / 3.109;
  double force_difference = 0.0;
  double moment_difference = 0.0;
  double force_scale = 0.0;
  double moment_scale = 0.0;
  Momenta before = fluid_momenta(grid, Fluids{}, state, frame.gravity);
  while (state.time < 1.5 * period) {
    const StepReport report = solver.step(state, frame, 0.004);
    const Momenta after = fluid_momenta(grid, Fluids{}, state, frame.gravity);
    const Eigen::Vector3d force = report.body_force - (after.linear - before.linear) / report.dt;
    const Eigen::Vector3d moment =
        after.weight_moment - (after.angular - before.angular) / report.dt;
    force_difference =
        std::max(force_difference, std::abs(force.x() - report.wall_loads.force.x()));
    moment_difference = std::max(moment_difference,
                                 std::abs(moment.y() - report.wall_loads.moment_about_origin.y()));
    force_scale = std::max(force_scale, std::abs(report.wall_loads.force.x()));
    moment_scale = std::max(moment_scale, std::abs(report.wall_loads.moment_about_origin.y()));
    before = after;
  }
  std::printf("lateral slosh, 12 cells/R, 1.5 periods: wall vs momentum-balance F_x measured max "
              "difference %.3e N of max |F_x| %.3e N (%.3e relative), tolerance 1e-2\n",
              force_difference, force_scale, force_difference / force_scale);
  std::printf("lateral slosh: wall vs momentum-balance M_y about O measured max difference %.3e "
              "N m of max |M_y| %.3e N m (%.3e relative), tolerance 1e-2\n",
              moment_difference, moment_scale, moment_difference / moment_scale);
  EXPECT_GT(force_scale, 1e-2); // the case sloshes (measured amplitude 2.9e-2 N)
  EXPECT_LT(force_difference / force_scale, 1e-2);
  EXPECT_LT(moment_difference / moment_scale, 1e-2);
}

} // namespace
} // namespace sloshkit::vof::test
