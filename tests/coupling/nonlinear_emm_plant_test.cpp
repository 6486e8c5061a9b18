// The nonlinear EMM plant in the coupled loop against identify's simulation of the same model, an
// independent formulation: the loop integrates the mass with the frame motion the rigid body gives
// (a_O from the spacecraft's translation, the slosh loads from the total loads less the frozen
// mass), identify eliminates a_O = F_s / M in closed form and is driven by the loop's recorded
// body rate and its derivative only. A free-floating spacecraft slewed about all three axes, so
// the centrifugal, Coriolis and Euler terms all act; and its angular momentum is conserved.
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/nonlinear_emm_plant.hpp"
#include "sloshkit/identify/nonlinear_emm.hpp"
#include "sloshkit/identify/scoring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

using namespace sloshkit;

namespace {

constexpr double kDryMass = 7.0; // kg

coupling::NonlinearEmmParams params() {
  coupling::NonlinearEmmParams p;
  p.slosh_mass = 0.4;
  p.natural_frequency = {1.9, 1.4, 1.2};
  p.damping_ratio = {0.03, 0.05, 0.04};
  p.rest_position = {0.01, 0.15, -0.004};
  p.non_rotating_inertia = {3e-4, 2e-4, 1e-4};
  return p;
}

struct LoopRun {
  std::vector<coupling::HistoryRow> history;
  double drift = 0.0;
};

LoopRun run(double dt) {
  coupling::SimulationConfig config;
  config.dry_body.mass = kDryMass;
  // O is the wet centre of mass: the dry centre balances the mass at rest.
  config.dry_body.centre_of_mass = -params().slosh_mass / kDryMass * params().rest_position;
  config.dry_body.inertia << 0.052, 0.001, 0.0, 0.001, 0.058, 0.0, 0.0, 0.0, 0.05;
  config.end_time = 40.0;
  config.time_step = dt;
  config.sub_iterations = 30; // the loads depend on w' and a_O through the frozen mass and D
  config.sub_iteration_tolerance = 1e-14;
  // The filtered wheels (the default): w' does not jump, which would cost a first-order step.
  auto plant = std::make_unique<coupling::NonlinearEmmPlant>(params());
  coupling::CoupledSimulation sim(
      config, std::move(plant), std::make_unique<coupling::OpenLoopController>([](double t) {
        // Steps on all three axes, so the rates turn about every axis (about 0.3 rad/s).
        return Eigen::Vector3d(t < 10.0 ? 0.002 : 0.0, t > 5.0 && t < 15.0 ? -0.0015 : 0.0,
                               t > 2.0 && t < 12.0 ? 0.0025 : 0.0);
      }));
  sim.run();
  return {sim.history(), sim.summary().peak_angular_momentum_drift};
}

} // namespace

TEST(NonlinearEmmPlant, LoopAgreesWithTheIdentificationModelAndConservesMomentum) {
  const LoopRun loop = run(0.01);
  const auto n = static_cast<Eigen::Index>(loop.history.size());
  identify::NonlinearEmmHistory h;
  h.name = "loop";
  h.time.resize(n);
  h.rate.resize(n, 3);
  h.rate_derivative.resize(n, 3);
  Eigen::MatrixXd torque(n, 3);
  Eigen::MatrixXd force(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const coupling::HistoryRow& row = loop.history[static_cast<std::size_t>(k)];
    h.time(k) = row.time;
    h.rate.row(k) = row.angular_velocity.transpose();
    h.rate_derivative.row(k) = row.angular_acceleration.transpose();
    torque.row(k) = row.loads.slosh_torque.transpose();
    force.row(k) = row.loads.slosh_force.transpose();
  }
  const coupling::NonlinearEmmParams p = params();
  identify::NonlinearEmmParameters q;
  q.slosh_mass = p.slosh_mass;
  q.natural_frequency = p.natural_frequency;
  q.damping_ratio = p.damping_ratio;
  q.rest_position = p.rest_position;
  q.non_rotating_inertia = p.non_rotating_inertia;
  const identify::NonlinearEmmResponse model =
      identify::simulate_nonlinear_emm(q, kDryMass + p.slosh_mass, h);
  // Both are second order in the step (the loop's partitioned step with converged sub-iterations,
  // identify's inputs linear between samples): at the fastest time scale, the 1.9 rad/s mode,
  // (w dt)^2 = 3.6e-4, so the two agree to that relative to each signal's RMS.
  const double bound = std::pow(p.natural_frequency.maxCoeff() * 0.01, 2);
  for (int a = 0; a < 3; ++a) {
    const double torque_error = identify::nrmse(model.slosh_torque.col(a), torque.col(a));
    const double force_error = identify::nrmse(model.slosh_force.col(a), force.col(a));
    std::printf("nonlinear EMM plant vs identify, axis %d: Gamma_s NRMSE %.2e, F_s NRMSE %.2e "
                "(bound %.1e)\n",
                a, torque_error, force_error, bound);
    EXPECT_LT(torque_error, bound);
    EXPECT_LT(force_error, bound);
  }
  // The loop conserves the total angular momentum (no external torque) to its second-order error:
  // 1e-6 at dt = 0.01 s, as the spring-mass plant's coupled test requires.
  std::printf("nonlinear EMM plant: peak angular momentum drift %.2e (bound 1e-6)\n", loop.drift);
  EXPECT_LT(loop.drift, 1e-6);
}

// A checkpoint restores the accepted state exactly: the restored plant's next step gives the same
// loads, to the last bit, as the original's.
TEST(NonlinearEmmPlant, CheckpointRestoresTheStateExactly) {
  vof::FrameMotion a{};
  a.angular_velocity = Eigen::Vector3d(0.2, -0.1, 0.3);
  a.angular_acceleration = Eigen::Vector3d(0.05, 0.02, -0.04);
  vof::FrameMotion b = a;
  b.angular_velocity += 0.01 * a.angular_acceleration;
  coupling::NonlinearEmmPlant original(params());
  original.start(a);
  for (int k = 0; k < 50; ++k) {
    original.trial_step(a, b, 0.01);
    original.accept();
  }
  std::stringstream checkpoint;
  original.write_state(checkpoint);
  coupling::NonlinearEmmPlant restored(params());
  restored.read_state(checkpoint);
  const coupling::SloshLoads expected = original.trial_step(a, b, 0.01);
  const coupling::SloshLoads got = restored.trial_step(a, b, 0.01);
  EXPECT_GT(original.displacement().norm(), 0.0);
  EXPECT_EQ(got.slosh_torque, expected.slosh_torque);
  EXPECT_EQ(got.slosh_force, expected.slosh_force);
}
