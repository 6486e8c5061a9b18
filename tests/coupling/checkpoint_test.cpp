// Checkpoint / restart of the coupled state: a run interrupted half way, written to a checkpoint,
// restored into a freshly built simulation and continued must reproduce the uninterrupted run bit
// for bit (history rows, sensor samples, summary), for the EMM plant under the reference governor
// with a noisy gyro in the loop and for the spring-mass plant under slosh compensation with
// sub-iterations.
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/emm_plant.hpp"
#include "sloshkit/coupling/spring_mass_plant.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

using namespace sloshkit::coupling;

namespace {

EmmModel spicesat_emm() {
  EmmModel m;
  m.axes[0] = EmmAxisCoefficients{0.02, 0.05, 0.1885, 3.553};
  m.axes[2] = EmmAxisCoefficients{0.01, 0.03, 0.3, 5.0};
  return m;
}

using Factory = std::function<std::unique_ptr<CoupledSimulation>()>;

std::unique_ptr<CoupledSimulation> governed_emm() {
  SimulationConfig config;
  config.dry_body.mass = 7.5;
  config.dry_body.inertia = Eigen::Matrix3d::Identity() * 0.058;
  config.end_time = 20.0;
  config.time_step = 0.01;
  config.sub_iterations = 1;
  config.controller_period = 0.02;
  config.control_gyro = 0;
  GyroParams g;
  g.rate = 50.0;
  g.angle_random_walk = 2.6e-5;
  g.bias_instability = 1e-6;
  AccelerometerParams a;
  a.rate = 20.0;
  a.mounting_point = Eigen::Vector3d(0.1, 0.0, 0.0);
  a.noise_density = 1e-4;
  ReferenceGovernorParams p;
  p.sample_period = 0.02;
  p.inertia_diagonal = Eigen::Vector3d::Constant(0.058);
  const PidGains gains = place_poles(config.dry_body.inertia, 0.5, 0.8, 0.25);
  return std::make_unique<CoupledSimulation>(
      config, std::make_unique<EmmPlant>(spicesat_emm()),
      std::make_unique<ReferenceGovernor>(
          gains, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX())), p),
      std::vector<Gyro>{Gyro(g)}, std::vector<Accelerometer>{Accelerometer(a)});
}

std::unique_ptr<CoupledSimulation> compensated_spring_mass() {
  SimulationConfig config;
  config.dry_body.mass = 7.0;
  config.dry_body.inertia = Eigen::Matrix3d::Identity() * 0.05;
  config.end_time = 20.0;
  config.time_step = 0.01;
  config.sub_iterations = 3;
  SpringMassParams s;
  s.mass = 0.3;
  s.natural_frequency = 1.9;
  s.damping_ratio = 0.05;
  s.attachment_point = Eigen::Vector3d(0.0, 0.15, 0.0);
  return std::make_unique<CoupledSimulation>(
      config, std::make_unique<SpringMassPlant>(s),
      std::make_unique<SloshCompensatedController>(
          place_poles(config.dry_body.inertia, 0.4, 0.9),
          Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ())), spicesat_emm()));
}

void expect_restart_reproduces(const Factory& make) {
  const std::unique_ptr<CoupledSimulation> whole = make();
  whole->run();

  const std::unique_ptr<CoupledSimulation> first = make();
  while (first->time() < 9.995) {
    first->step();
  }
  std::stringstream checkpoint;
  first->write_checkpoint(checkpoint);
  const std::unique_ptr<CoupledSimulation> resumed = make();
  resumed->read_checkpoint(checkpoint);
  resumed->run();

  std::ostringstream a;
  std::ostringstream b;
  write_history_csv(a, whole->history());
  write_history_csv(b, resumed->history());
  EXPECT_EQ(whole->history().size(), resumed->history().size());
  EXPECT_EQ(a.str(), b.str());
  for (std::size_t i = 0; i < whole->gyros().size(); ++i) {
    std::ostringstream ga;
    std::ostringstream gb;
    write_sensor_csv(ga, whole->gyros()[i].samples(), "omega", "rad/s");
    write_sensor_csv(gb, resumed->gyros()[i].samples(), "omega", "rad/s");
    EXPECT_EQ(ga.str(), gb.str());
  }
  EXPECT_EQ(whole->summary().peak_slosh_torque, resumed->summary().peak_slosh_torque);
  // The wall time travels with the checkpoint, so a restarted run reports the whole run's.
  std::stringstream finished;
  whole->write_checkpoint(finished);
  const std::unique_ptr<CoupledSimulation> restored = make();
  restored->read_checkpoint(finished);
  EXPECT_GT(whole->summary().wall_time, 0.0);
  EXPECT_EQ(restored->summary().wall_time, whole->summary().wall_time);
  EXPECT_EQ(whole->summary().peak_angular_momentum_drift,
            resumed->summary().peak_angular_momentum_drift);
}

} // namespace

TEST(Checkpoint, GovernedEmmWithNoisyGyroRestartsExactly) {
  expect_restart_reproduces(governed_emm);
}

TEST(Checkpoint, CompensatedSpringMassRestartsExactly) {
  expect_restart_reproduces(compensated_spring_mass);
}

TEST(Checkpoint, RejectsMismatchedCheckpoint) {
  const std::unique_ptr<CoupledSimulation> emm = governed_emm();
  emm->step();
  std::stringstream checkpoint;
  emm->write_checkpoint(checkpoint);
  const std::unique_ptr<CoupledSimulation> other = compensated_spring_mass();
  EXPECT_THROW(other->read_checkpoint(checkpoint), std::runtime_error);
  std::stringstream garbage("not a checkpoint");
  EXPECT_THROW(governed_emm()->read_checkpoint(garbage), std::runtime_error);
}
