// Validation of the CFD slosh plant (coupling/cfd_plant.hpp):
//  * a full closed tank under a prescribed translational acceleration a_O moves as a rigid body:
//    the wall force is F = -m_l a_O and the slosh torque Gamma_s = M_O + m_l r_c0 x a_O vanishes;
//  * a free-floating spacecraft with a partly filled tank, wheels spun up and no external torque:
//    the total angular momentum of structure, wheels and fluid (the fluid's own, from its faces)
//    is conserved by the partitioned coupled step to 1e-6 (the demand of docs/coupling.md), with
//    the plant's default momentum-balance loads; the wall-integrated loads are printed beside
//    (their O(h) mismatch with the discrete momentum shows there);
//  * diagnostics(), cached once per accepted state, equals the same quantities computed afresh
//    from the accepted state after start, an unaccepted trial, accept and a checkpoint restore.
#include "cfd_cylinder_tank.hpp"

#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/controller.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

namespace sloshkit::coupling {
namespace {

vof::Fluids water_air() {
  vof::Fluids fluids;
  return fluids; // defaults: water and air at 20 C, no surface tension
}

TEST(CfdPlant, FullTankUnderTranslationalAcceleration) {
  const double h = 0.01;
  const Eigen::Vector3i cells(6, 5, 4);
  const Eigen::Vector3d origin(0.05, 0.10, -0.03); // the tank sits off O
  mesher::CutCellGrid grid = mesher::make_box_grid(cells, h, origin);
  const std::vector<double> full(grid.cell_count(), 1.0);
  CfdPlant plant(vof::FlowSolver(grid, water_air()), full);
  const FrozenLiquid frozen = plant.frozen_liquid();

  vof::FrameMotion a;
  a.origin_acceleration = Eigen::Vector3d(0.3, -0.2, 0.1);
  vof::FrameMotion b = a;
  b.origin_acceleration = Eigen::Vector3d(0.25, -0.1, 0.15);
  plant.start(a);
  const double dt = 0.01;
  double force_error = 0.0;
  double torque_error = 0.0;
  vof::FrameMotion from = a;
  for (int n = 0; n < 5; ++n) {
    const vof::FrameMotion to = n % 2 == 0 ? b : a;
    plant.trial_step(from, to, dt);
    plant.accept();
    // The mean loads over the step of F(t) = -m a_O(t): the plant takes the step in one flow
    // sub-step (no stability limit binds in a full tank at rest), which holds the motion at its
    // start t. Both estimates (momentum balance and wall integral) must give it.
    ASSERT_EQ(plant.last_substeps(), 1) << "the test expects one flow step per coupling step";
    const Eigen::Vector3d mean_acceleration = from.origin_acceleration;
    const Eigen::Vector3d expected = -frozen.mass * mean_acceleration;
    const double scale = frozen.mass * mean_acceleration.norm() * (cells.cast<double>() * h).norm();
    for (const SloshLoads& loads : {plant.last_mean_loads(), plant.last_wall_loads()}) {
      force_error = std::max(force_error, (loads.force - expected).norm() / expected.norm());
      torque_error = std::max(torque_error, loads.slosh_torque.norm() / scale);
    }
    from = to;
  }
  std::printf("CFD plant, full tank under a_O: measured max |F + m a_O| / |m a_O| %.3e (tolerance "
              "1e-6), max |Gamma_s| / (m |a_O| L) %.3e (tolerance 1e-6)\n",
              force_error, torque_error);
  EXPECT_LT(force_error, 1e-6);
  EXPECT_LT(torque_error, 1e-6);
  EXPECT_LT(std::abs(plant.diagnostics().volume_error), 1e-12);
}

// Water in the lower half of a box grid (cells in index order), air above.
std::vector<double> lower_half_full(const mesher::CutCellGrid& grid) {
  std::vector<double> c(grid.cell_count(), 0.0);
  std::fill(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(c.size() / 2), 1.0);
  return c;
}

TEST(CfdPlant, CheckpointRoundTrip) {
  mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(4, 4, 4), 0.01);
  const std::vector<double> c = lower_half_full(grid);
  CfdPlant plant(vof::FlowSolver(grid, water_air()), c);
  vof::FrameMotion m;
  m.origin_acceleration = Eigen::Vector3d(0.1, 0.2, 0.0);
  plant.start(m);
  plant.trial_step(m, m, 0.01);
  plant.accept();
  std::stringstream stream;
  plant.write_state(stream);
  CfdPlant restored(vof::FlowSolver(grid, water_air()), c);
  restored.read_state(stream);
  const SloshLoads a = plant.trial_step(m, m, 0.01);
  const SloshLoads b = restored.trial_step(m, m, 0.01);
  std::printf("CFD plant checkpoint: measured load difference after restart %.3e (tolerance 0)\n",
              (a.force - b.force).norm() + (a.moment_about_origin - b.moment_about_origin).norm());
  EXPECT_EQ(a.force, b.force);
  EXPECT_EQ(a.moment_about_origin, b.moment_about_origin);
}

TEST(CfdPlant, FlowStepStatisticsCountTheAcceptedSteps) {
  // Water sloshing in a box under a lateral a_O. Three accepted coupling steps of 0.02 s, each
  // tried twice (as with one coupling iteration).
  mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(6, 6, 6), 0.01);
  const std::vector<double> c = lower_half_full(grid);
  CfdPlant plant(vof::FlowSolver(grid, water_air()), c);
  vof::FrameMotion m;
  m.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  m.origin_acceleration = Eigen::Vector3d(3.0, 0.0, 0.0);
  plant.start(m);
  long tried = 0;
  for (int step = 0; step < 3; ++step) {
    plant.trial_step(m, m, 0.02);
    tried += plant.last_substeps();
    plant.trial_step(m, m, 0.02);
    tried += plant.last_substeps();
    plant.accept();
  }
  const FlowStepStatistics& s = plant.flow_statistics();
  long bound = 0;
  for (const long count : s.bound_by) {
    bound += count;
  }
  std::printf("flow steps %ld (%ld computed), simulated %.17g s, mean dt %.4e s, min %.4e s\n",
              s.steps, s.computed_steps, s.time, s.mean_dt(), s.min_dt);
  // Counts are exact: the accepted steps are the plant's own count, every computed step is
  // counted once, each accepted step has one binding limit; the step lengths add up to the
  // coupling time to round-off (sums of 3 x a few doubles, 1e-15 relative).
  EXPECT_EQ(s.steps, plant.total_substeps());
  EXPECT_EQ(s.computed_steps, tried);
  EXPECT_EQ(bound, s.steps);
  EXPECT_NEAR(s.time, 0.06, 1e-15);
  EXPECT_LE(s.min_dt, s.mean_dt());
  EXPECT_GT(s.solver_seconds, 0.0);
  // They survive a checkpoint.
  std::stringstream stream;
  plant.write_state(stream);
  CfdPlant restored(vof::FlowSolver(grid, water_air()), c);
  restored.read_state(stream);
  EXPECT_EQ(restored.flow_statistics().steps, s.steps);
  EXPECT_EQ(restored.flow_statistics().computed_steps, s.computed_steps);
  EXPECT_EQ(restored.flow_statistics().bound_by, s.bound_by);
  EXPECT_EQ(restored.flow_statistics().min_dt, s.min_dt);
}

// diagnostics() of `plant` computed afresh from its accepted state under the angular velocity w
// (the plant caches them once per accepted state).
LiquidDiagnostics recomputed_diagnostics(const CfdPlant& plant, double initial_volume,
                                         const Eigen::Vector3d& w) {
  const vof::FlowSolver& solver = plant.solver();
  const std::vector<double> mass = solver.cell_masses(plant.state());
  const vof::FluidMomenta momenta = solver.momenta(plant.state(), mass, w);
  LiquidDiagnostics d;
  d.centre_of_mass = frozen_fluid(solver.grid(), mass).centre;
  d.volume_error = (solver.liquid_volume(plant.state()) - initial_volume) / initial_volume;
  d.kinetic_energy = momenta.kinetic_energy;
  d.linear_momentum = momenta.linear;
  d.angular_momentum = momenta.angular;
  return d;
}

// Exact equality: the cache must hold the very values the same functions give on the same state.
void expect_same_diagnostics(const LiquidDiagnostics& cached, const LiquidDiagnostics& fresh,
                             const char* when) {
  SCOPED_TRACE(when);
  EXPECT_TRUE(cached.has_momentum);
  EXPECT_EQ(cached.centre_of_mass, fresh.centre_of_mass);
  EXPECT_EQ(cached.volume_error, fresh.volume_error);
  EXPECT_EQ(cached.kinetic_energy, fresh.kinetic_energy);
  EXPECT_EQ(cached.linear_momentum, fresh.linear_momentum);
  EXPECT_EQ(cached.angular_momentum, fresh.angular_momentum);
}

TEST(CfdPlant, DiagnosticsFollowTheAcceptedStateAndMotion) {
  // Water sloshing in a spinning box: the momenta hold w x r, so a stale w or a stale state shows.
  // Both load estimates (the momentum balance hands its step-end momenta to accept()).
  mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i(6, 6, 6), 0.01, Eigen::Vector3d(0.02, 0.05, -0.03));
  const std::vector<double> c = lower_half_full(grid);
  for (const CfdLoadEstimate estimate :
       {CfdLoadEstimate::momentum_balance, CfdLoadEstimate::wall_integral}) {
    SCOPED_TRACE(estimate == CfdLoadEstimate::momentum_balance ? "momentum balance"
                                                               : "wall integral");
    CfdPlant plant(vof::FlowSolver(grid, water_air()), c, estimate);
    const double volume = plant.solver().liquid_volume(plant.state());
    vof::FrameMotion a;
    a.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
    a.origin_acceleration = Eigen::Vector3d(2.0, 0.0, 0.0);
    a.angular_velocity = Eigen::Vector3d(0.1, -0.2, 0.3);
    vof::FrameMotion b = a;
    b.angular_velocity = Eigen::Vector3d(0.15, -0.1, 0.35);
    plant.start(a);
    expect_same_diagnostics(plant.diagnostics(),
                            recomputed_diagnostics(plant, volume, a.angular_velocity), "start");
    plant.trial_step(a, b, 0.02);
    expect_same_diagnostics(plant.diagnostics(),
                            recomputed_diagnostics(plant, volume, a.angular_velocity),
                            "trial not accepted");
    plant.accept();
    expect_same_diagnostics(plant.diagnostics(),
                            recomputed_diagnostics(plant, volume, b.angular_velocity), "accept");
    plant.trial_step(b, b, 0.02);
    plant.accept();
    expect_same_diagnostics(plant.diagnostics(),
                            recomputed_diagnostics(plant, volume, b.angular_velocity),
                            "second accept");
    std::stringstream stream;
    plant.write_state(stream);
    CfdPlant restored(vof::FlowSolver(grid, water_air()), c, estimate);
    restored.read_state(stream);
    expect_same_diagnostics(restored.diagnostics(), plant.diagnostics(), "restore");
    EXPECT_GT(plant.diagnostics().kinetic_energy, 0.0) << "the test needs a moving fluid";
  }
}

TEST(CfdPlant, IndependentLoadsAreTheWallIntegralEstimate) {
  // Two plants on the same fluid and the same imposed motion, one returning the momentum balance,
  // one the wall integral: the fluid evolves identically (the estimate only chooses what is
  // returned), so the first one's independent loads must be, bit for bit, what the second one
  // returns, extrapolated to each step's end the same way, also after a checkpoint round trip.
  // A plant returning the wall integral has no second estimate.
  mesher::CutCellGrid grid =
      mesher::make_box_grid(Eigen::Vector3i(6, 6, 6), 0.01, Eigen::Vector3d(0.02, 0.05, -0.03));
  const std::vector<double> c = lower_half_full(grid);
  CfdPlant balance(vof::FlowSolver(grid, water_air()), c, CfdLoadEstimate::momentum_balance);
  CfdPlant wall(vof::FlowSolver(grid, water_air()), c, CfdLoadEstimate::wall_integral);
  EXPECT_FALSE(wall.independent_loads().has_value());
  std::vector<vof::FrameMotion> motion(5);
  for (std::size_t n = 0; n < motion.size(); ++n) {
    const double t = static_cast<double>(n);
    motion[n].gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
    motion[n].origin_acceleration = Eigen::Vector3d(2.0 * std::cos(t), 0.5 * t, 0.0);
    motion[n].angular_velocity = Eigen::Vector3d(0.1 + 0.05 * t, -0.2, 0.3 - 0.02 * t * t);
    motion[n].angular_acceleration = Eigen::Vector3d(2.5, 0.0, -2.0 * t);
  }
  const auto expect_same = [](const SloshLoads& a, const SloshLoads& b, const char* when) {
    SCOPED_TRACE(when);
    EXPECT_EQ(a.force, b.force);
    EXPECT_EQ(a.moment_about_origin, b.moment_about_origin);
    EXPECT_EQ(a.slosh_force, b.slosh_force);
    EXPECT_EQ(a.slosh_torque, b.slosh_torque);
  };
  const SloshLoads start = wall.start(motion[0]);
  balance.start(motion[0]);
  ASSERT_TRUE(balance.independent_loads().has_value());
  expect_same(*balance.independent_loads(), start, "start");
  std::stringstream checkpoint;
  std::vector<SloshLoads> returned(motion.size());
  returned[0] = start;
  for (std::size_t n = 1; n < motion.size(); ++n) {
    returned[n] = wall.trial_step(motion[n - 1], motion[n], 0.01);
    balance.trial_step(motion[n - 1], motion[n], 0.01);
    wall.accept();
    balance.accept();
    expect_same(*balance.independent_loads(), returned[n], "accepted step");
    if (n == 2) {
      balance.write_state(checkpoint);
    }
  }
  // Restored after step 2, the plant continues with the same extrapolation.
  CfdPlant restored(vof::FlowSolver(grid, water_air()), c, CfdLoadEstimate::momentum_balance);
  restored.read_state(checkpoint);
  expect_same(*restored.independent_loads(), returned[2], "restored");
  for (std::size_t n = 3; n < motion.size(); ++n) {
    restored.trial_step(motion[n - 1], motion[n], 0.01);
    restored.accept();
    expect_same(*restored.independent_loads(), returned[n], "step after the restart");
  }
  EXPECT_GT(balance.independent_loads()->slosh_force.norm(), 0.0) << "the test needs loads";
}

// A 7 kg spacecraft whose centre of mass, with the fluid's, is at O; it spins with the wheels spun
// up and no torque, so the liquid is set in motion by the rotation alone.
SimulationConfig free_floating_config(const FrozenLiquid& frozen, double dt, int sub_iterations,
                                      double end_time) {
  SimulationConfig config;
  config.dry_body.mass = 7.0;
  config.dry_body.centre_of_mass = -frozen.mass / 7.0 * frozen.centre;
  config.dry_body.inertia << 0.052, 0.001, 0.0, 0.001, 0.058, 0.0, 0.0, 0.0, 0.05;
  config.end_time = end_time;
  config.time_step = dt;
  config.sub_iterations = sub_iterations;
  config.sub_iteration_tolerance = 1e-13;
  config.initial_state.angular_velocity = Eigen::Vector3d(0.05, 0.0, 0.08);
  config.initial_state.wheel_momentum = Eigen::Vector3d(0.0, 0.01, 0.0);
  return config;
}

std::unique_ptr<Controller> no_torque() {
  return std::make_unique<OpenLoopController>(
      [](double) { return Eigen::Vector3d(Eigen::Vector3d::Zero()); });
}

double free_floating_drift(int cells, double dt, int sub_iterations, double end_time,
                           CfdLoadEstimate estimate = CfdLoadEstimate::momentum_balance,
                           SloshLoadPredictor predictor = SloshLoadPredictor::linear) {
  // A 6 x 6 x 6 box tank of 2 cm cells, off O, half full of water along z.
  const double h = 0.12 / cells;
  mesher::CutCellGrid grid = mesher::make_box_grid(Eigen::Vector3i(cells, cells, cells), h,
                                                   Eigen::Vector3d(-0.06, 0.09, -0.06));
  std::vector<double> c(grid.cell_count(), 0.0);
  for (int k = 0; k < cells / 2; ++k) {
    for (int j = 0; j < cells; ++j) {
      for (int i = 0; i < cells; ++i) {
        c[grid.cell_index(i, j, k)] = 1.0;
      }
    }
  }
  auto plant = std::make_unique<CfdPlant>(vof::FlowSolver(grid, water_air()), c, estimate);
  SimulationConfig config =
      free_floating_config(plant->frozen_liquid(), dt, sub_iterations, end_time);
  config.predictor = predictor;
  CoupledSimulation sim(config, std::move(plant), no_torque());
  sim.run();
  const double drift = sim.summary().peak_angular_momentum_drift;
  return drift;
}

TEST(CfdPlant, FreeFloatingAngularMomentum) {
  // Measured (docs/coupling.md, "Loads of the CFD plant"): with the momentum-balance loads the
  // drift no longer depends on the cell size and is first order in dt (the partitioned step);
  // with the wall integral it is first order in h (the wall integral is not the exact rate of the
  // discrete angular momentum), 9.8e-6 at 2 cm and 4.2e-6 at 1 cm.
  const double coarse = free_floating_drift(6, 0.01, 8, 0.3);
  const double fine = free_floating_drift(12, 0.01, 8, 0.3);
  const double coarse_half_dt = free_floating_drift(6, 0.005, 8, 0.3);
  const double wall = free_floating_drift(6, 0.01, 8, 0.3, CfdLoadEstimate::wall_integral);
  std::printf("CFD plant, free-floating spacecraft, 0.3 s: measured max |L - L0| / |L0| %.3e (2 cm "
              "cells), %.3e (1 cm), %.3e (2 cm, dt / 2); tolerance 1e-6; with the "
              "wall-integrated loads instead %.3e (2 cm, not asserted)\n",
              coarse, fine, coarse_half_dt, wall);
  EXPECT_LT(coarse, 1e-6);
  EXPECT_LT(fine, 1e-6);
  EXPECT_LT(coarse_half_dt, 1e-6);
}

TEST(CfdPlant, FreeFloatingAngularMomentumWithOnePlantPass) {
  // The same spacecraft with one plant pass per step: the linear predictor of the slosh load keeps
  // the drift within the 1e-6 of the iterated loop (measured 3.3e-7, 1.6e-7 at dt / 2: the first
  // order in dt that remains is the solver's, as above); the held predictor gives 3.0e-6.
  const double linear = free_floating_drift(6, 0.01, 0, 0.3);
  const double linear_half_dt = free_floating_drift(6, 0.005, 0, 0.3);
  const double held = free_floating_drift(6, 0.01, 0, 0.3, CfdLoadEstimate::momentum_balance,
                                          SloshLoadPredictor::held);
  std::printf("CFD plant, free-floating spacecraft, one plant pass per step, 0.3 s: measured max "
              "|L - L0| / |L0| %.3e (linear predictor), %.3e (dt / 2), %.3e (held, not asserted); "
              "tolerance 1e-6\n",
              linear, linear_half_dt, held);
  EXPECT_LT(linear, 1e-6);
  EXPECT_LT(linear_half_dt, 1e-6);
}

TEST(CfdPlant, FreeFloatingWallLoadsCloseOnTheMomentumBalance) {
  // The free-floating spacecraft of the tests above with a zero-g cylinder tank (R = 45 mm, 8
  // cells per radius, 1.5 R long, off O) holding water under a 40 deg meniscus, started as the
  // exact spherical cap. The walls then carry two large loads that cancel, the capillary pressure
  // behind the gas (2 pi R sigma cos(theta) = 15.8 mN along the axis) and the contact line's pull,
  // while the spacecraft's rotation and the parasitic currents of the contact cells move the
  // fluid. The plant's wall integral (pressure + viscous + wall layer + contact line) is an
  // independent estimate of the loads the coupled loop takes from the momentum balance; the two
  // must agree on the part that the liquid's motion adds to the frozen-liquid loads, F_s and
  // Gamma_s.
  //
  // Tolerance, from the grid: the wall integral carries the fluid in the half cells along the
  // wetted walls (no velocity unknown there) rigidly with the tank, at the cell centre's
  // pressure. That fluid, (h/2)(2/R + 1/d) = 0.16 of the liquid (d = R the depth), and the
  // pressure offset over the half cell (of the same order) give at most twice that fraction of the
  // motion's load: RMS over the steps of |wall - balance| <= 2 (h/2)(2/R + 1/d) RMS |F_s| (and
  // the same for the torque). Dropping the contact line (15.8 mN against loads of ~0.3 mN) or
  // flipping its sign fails by two orders of magnitude.
  test::CylinderTank tank;
  tank.radius = 0.045;
  tank.height = 1.5 * tank.radius;
  tank.depth = tank.radius;
  tank.cells_per_radius = 8;
  tank.bottom_centre = Eigen::Vector3d(0.0, 0.09, -0.06);
  const double theta = 40.0 * 3.14159265358979323846 / 180.0;
  const mesher::CutCellGrid grid = tank.grid();
  auto plant = std::make_unique<CfdPlant>(vof::FlowSolver(grid, test::water_air_capillary(theta)),
                                          tank.meniscus_liquid(grid, theta));
  SimulationConfig config = free_floating_config(plant->frozen_liquid(), 0.02, 0, 1.0);
  CoupledSimulation sim(config, std::move(plant), no_torque());
  double force_difference = 0.0; // sums of squares over the steps
  double torque_difference = 0.0;
  double slosh_force = 0.0;
  double slosh_torque = 0.0;
  int steps = 0;
  sim.run([&](const CoupledSimulation& s) {
    const auto& cfd = dynamic_cast<const CfdPlant&>(s.plant());
    const SloshLoads& wall = cfd.last_wall_loads();
    const SloshLoads& balance = cfd.last_mean_loads();
    force_difference += (wall.slosh_force - balance.slosh_force).squaredNorm();
    torque_difference += (wall.slosh_torque - balance.slosh_torque).squaredNorm();
    slosh_force += balance.slosh_force.squaredNorm();
    slosh_torque += balance.slosh_torque.squaredNorm();
    ++steps;
  });
  const double force_ratio = std::sqrt(force_difference / slosh_force);
  const double torque_ratio = std::sqrt(torque_difference / slosh_torque);
  const double band =
      2.0 * 0.5 * (tank.radius / tank.cells_per_radius) * tank.wetted_area_per_volume();
  std::printf("CFD plant, free-floating spacecraft, 40 deg meniscus, 1 s (%d steps): RMS |F_s| "
              "%.3e N, |Gamma_s| %.3e N m; measured RMS |wall - balance| / RMS |balance| %.3e "
              "(F_s), %.3e (Gamma_s); tolerance 2 (h/2) A_wet / V = %.3f; angular momentum drift "
              "%.3e\n",
              steps, std::sqrt(slosh_force / steps), std::sqrt(slosh_torque / steps), force_ratio,
              torque_ratio, band, sim.summary().peak_angular_momentum_drift);
  EXPECT_LT(force_ratio, band);
  EXPECT_LT(torque_ratio, band);
}

} // namespace
} // namespace sloshkit::coupling
