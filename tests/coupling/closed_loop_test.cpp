// Validation of the attitude controllers in the coupled loop:
//  * PD with pole-placement gains (wn, zeta -> k_p, k_d from I_sat): the poles identified from
//    the simulated response (least-squares fit of a second-order recurrence) match the design;
//    with the SPICEsat wheel filter the loop still reaches the target;
//  * PID removes the steady error of a constant disturbance that PD leaves (= Gamma_d / k_p);
//  * the reference governor keeps |Gamma_cmd| <= 0.006 N m on a slew whose ungoverned PD command
//    exceeds it, and still reaches the target;
//  * slosh compensation with the exact EMM as estimator cancels the slosh torque on the body.
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/emm_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

using namespace sloshkit::coupling;

namespace {

const double kInertia = 0.058;

SimulationConfig base_config(double end_time) {
  SimulationConfig config;
  config.dry_body.mass = 7.5;
  config.dry_body.inertia = Eigen::Matrix3d::Identity() * kInertia;
  config.end_time = end_time;
  config.time_step = 0.01;
  return config;
}

// A wheel 100 times faster than the loop (critically damped, unit DC gain, b1 = 0): the loop
// then follows the designed rigid-body poles.
SecondOrderTransferFunction fast_wheel() {
  return {0.0, 1e4, 200.0, 1e4};
}

std::vector<double> angle_about_x(const CoupledSimulation& sim) {
  std::vector<double> angle;
  for (const HistoryRow& row : sim.history()) {
    angle.push_back(rotation_vector(row.attitude).x());
  }
  return angle;
}

} // namespace

TEST(ClosedLoop, PdPolesMatchDesign) {
  const double wn = 0.3;
  const double zeta = 0.5;
  SimulationConfig config = base_config(40.0);
  config.wheels.filter = fast_wheel();
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  const PidGains gains = place_poles(config.dry_body.inertia, wn, zeta);
  CoupledSimulation sim(config, std::make_unique<EmmPlant>(EmmModel{}),
                        std::make_unique<AttitudePidController>(gains, target));
  sim.run();
  // Error e_k = theta_k - 0.05 sampled every 0.5 s from t = 1 s obeys e_{k+1} = c1 e_k + c2 e_{k-1}
  // with z^2 - c1 z - c2 having roots exp(s_i 0.5) for the closed-loop poles s_i.
  const std::vector<double> angle = angle_about_x(sim);
  std::vector<double> e;
  for (std::size_t k = 100; k < angle.size(); k += 50) {
    e.push_back(angle[k] - 0.05);
  }
  Eigen::MatrixXd a(static_cast<Eigen::Index>(e.size() - 2), 2);
  Eigen::VectorXd rhs(a.rows());
  for (Eigen::Index k = 0; k < a.rows(); ++k) {
    a(k, 0) = e[static_cast<std::size_t>(k) + 1];
    a(k, 1) = e[static_cast<std::size_t>(k)];
    rhs(k) = e[static_cast<std::size_t>(k) + 2];
  }
  const Eigen::Vector2d c = a.colPivHouseholderQr().solve(rhs);
  const std::complex<double> z =
      (c(0) + std::sqrt(std::complex<double>(c(0) * c(0) + 4.0 * c(1)))) / 2.0;
  const std::complex<double> s = std::log(z) / 0.5;
  const std::complex<double> designed(-zeta * wn, wn * std::sqrt(1.0 - zeta * zeta));
  const double error = std::abs(std::complex<double>(s.real(), std::abs(s.imag())) - designed) / wn;
  std::printf("PD closed loop: identified pole %.5f %+.5fi, designed %.5f %+.5fi; measured "
              "|ds|/wn = %.2e, tolerance 1e-2 (sampling + fast wheel lag)\n",
              s.real(), std::abs(s.imag()), designed.real(), designed.imag(), error);
  EXPECT_LT(error, 1e-2);
  EXPECT_NEAR(gains.proportional.x(), kInertia * wn * wn, 1e-15);
  EXPECT_NEAR(gains.derivative.x(), 2.0 * zeta * wn * kInertia, 1e-15);
}

TEST(ClosedLoop, PdWithSpicesatWheelReachesTarget) {
  SimulationConfig config = base_config(80.0);
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, -1, 2).normalized()));
  CoupledSimulation sim(config, std::make_unique<EmmPlant>(EmmModel{}),
                        std::make_unique<AttitudePidController>(
                            place_poles(config.dry_body.inertia, 0.2, 0.8), target));
  sim.run();
  const double error = rotation_vector(target.conjugate() * sim.state().attitude).norm();
  std::printf("PD + SPICEsat wheel filter, 0.1 rad slew, 80 s: measured final error %.3e rad, "
              "tolerance 1e-5 rad\n",
              error);
  EXPECT_LT(error, 1e-5);
}

TEST(ClosedLoop, PidRemovesDisturbanceOffset) {
  const double disturbance = 2e-5;
  const double wn = 0.3;
  const auto final_error = [&](double alpha) {
    SimulationConfig config = base_config(150.0);
    config.wheels.filter = fast_wheel();
    config.disturbance_torque = Eigen::Vector3d(disturbance, 0.0, 0.0);
    CoupledSimulation sim(
        config, std::make_unique<EmmPlant>(EmmModel{}),
        std::make_unique<AttitudePidController>(
            place_poles(config.dry_body.inertia, wn, 0.8, alpha), Eigen::Quaterniond::Identity()));
    sim.run();
    return rotation_vector(sim.state().attitude).x();
  };
  const double pd = final_error(0.0);
  const double pid = final_error(0.5);
  const double expected_pd = disturbance / (kInertia * wn * wn);
  std::printf(
      "constant disturbance 2e-5 N m: measured PD offset %.6e rad (Gamma_d/k_p = %.6e), PID "
      "offset %.3e rad; tolerances 1e-3 relative and 1e-3 of the PD offset\n",
      pd, expected_pd, pid);
  EXPECT_NEAR(pd, expected_pd, 1e-3 * expected_pd);
  EXPECT_LT(std::abs(pid), 1e-3 * expected_pd);
}

TEST(ClosedLoop, ReferenceGovernorKeepsTorqueUnderLimit) {
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 1, 0).normalized()));
  const double wn = 0.5;
  const auto run = [&](bool governed) {
    SimulationConfig config = base_config(120.0);
    const PidGains gains = place_poles(config.dry_body.inertia, wn, 0.8);
    std::unique_ptr<Controller> controller;
    if (governed) {
      ReferenceGovernorParams p;
      p.sample_period = config.time_step;
      p.inertia_diagonal = config.dry_body.inertia.diagonal();
      controller = std::make_unique<ReferenceGovernor>(gains, target, p);
    } else {
      controller = std::make_unique<AttitudePidController>(gains, target);
    }
    auto sim = std::make_unique<CoupledSimulation>(config, std::make_unique<EmmPlant>(EmmModel{}),
                                                   std::move(controller));
    sim->run();
    double peak = 0.0;
    for (const HistoryRow& row : sim->history()) {
      peak = std::max(peak, row.commanded_torque.cwiseAbs().maxCoeff());
    }
    const double error = rotation_vector(target.conjugate() * sim->state().attitude).norm();
    return std::make_pair(peak, error);
  };
  const auto [free_peak, free_error] = run(false);
  const auto [governed_peak, governed_error] = run(true);
  std::printf("0.8 rad slew, PD wn 0.5: ungoverned peak |Gamma_cmd| %.4e N m; governed: measured "
              "peak %.6e N m (limit 0.006, tolerance 1e-9 relative), final error %.2e rad "
              "(tolerance 1e-4)\n",
              free_peak, governed_peak, governed_error);
  EXPECT_GT(free_peak, 0.006 * 1.2); // the case really needs the governor
  EXPECT_LT(free_error, 1e-3);
  EXPECT_LE(governed_peak, 0.006 * (1.0 + 1e-9));
  EXPECT_LT(governed_error, 1e-4);
}

TEST(ClosedLoop, ReferenceGovernorKeepsPadPressureProxyUnderBound) {
  // The pad-pressure bound on the frozen-liquid proxy p = G . w' (controller.hpp), with the EMM
  // plant without slosh (so the true w' is the rigid-body one the governor predicts, up to the
  // gyroscopic term): 26 pads on a 45 mm sphere about a tank centre 0.15 m from O. First the
  // torque-bounded slew gives the proxy's peak P0; then a bound of P0 / 2 must hold along the run.
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d tank_centre(0.0, 0.15, 0.0);
  std::vector<Eigen::Vector3d> pads;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        if (i != 0 || j != 0 || k != 0) {
          pads.push_back(tank_centre + 0.045 * Eigen::Vector3d(i, j, k).normalized());
        }
      }
    }
  }
  const std::vector<Eigen::Vector3d> gains = frozen_liquid_pad_gains(pads, tank_centre, 998.0);
  const auto run = [&](double bound) {
    SimulationConfig config = base_config(150.0);
    ReferenceGovernorParams p;
    p.sample_period = config.time_step;
    p.inertia_diagonal = config.dry_body.inertia.diagonal();
    p.pad_pressure_bound = bound;
    p.pad_pressure_gains = gains;
    CoupledSimulation sim(config, std::make_unique<EmmPlant>(EmmModel{}),
                          std::make_unique<ReferenceGovernor>(
                              place_poles(config.dry_body.inertia, 0.5, 0.8), target, p));
    sim.run();
    double peak = 0.0;
    for (const HistoryRow& row : sim.history()) {
      for (const Eigen::Vector3d& g : gains) {
        peak = std::max(peak, std::abs(g.dot(row.angular_acceleration)));
      }
    }
    const double error = rotation_vector(target.conjugate() * sim.state().attitude).norm();
    return std::make_pair(peak, error);
  };
  const auto [torque_only_peak, torque_only_error] = run(0.0);
  const double bound = 0.5 * torque_only_peak;
  const auto [bounded_peak, bounded_error] = run(bound);
  std::printf("governor pad bound (frozen-liquid proxy): torque bound only: peak %.4e Pa; with a "
              "bound of %.4e Pa: measured peak %.4e Pa (tolerance 1e-3 relative over the bound), "
              "final error %.2e rad (tolerance 1e-3)\n",
              torque_only_peak, bound, bounded_peak, bounded_error);
  EXPECT_LT(torque_only_error, 1e-3);
  EXPECT_LE(bounded_peak, bound * (1.0 + 1e-3));
  EXPECT_LT(bounded_error, 1e-3);
}

TEST(ClosedLoop, SloshCompensationCancelsSloshTorque) {
  // With the estimator equal to the plant and the true rate measured, Gamma_s_hat equals Gamma_s
  // up to the one-step lag of the estimator, so the body is driven by the PD law alone.
  const EmmAxisCoefficients c{0.02, 0.05, 0.1885, 3.553};
  EmmModel model;
  model.axes[0] = c;
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  const auto residual_oscillation = [&](bool compensate) {
    SimulationConfig config = base_config(60.0);
    config.wheels.filter = fast_wheel();
    const PidGains gains = place_poles(config.dry_body.inertia, 0.3, 0.9);
    std::unique_ptr<Controller> controller;
    if (compensate) {
      controller = std::make_unique<SloshCompensatedController>(gains, target, model);
    } else {
      controller = std::make_unique<AttitudePidController>(gains, target);
    }
    CoupledSimulation sim(config, std::make_unique<EmmPlant>(model), std::move(controller));
    sim.run();
    // Deviation of the attitude from the rigid PD response (same loop without slosh).
    CoupledSimulation rigid(config, std::make_unique<EmmPlant>(EmmModel{}),
                            std::make_unique<AttitudePidController>(gains, target));
    rigid.run();
    double deviation = 0.0;
    for (std::size_t k = 0; k < sim.history().size(); ++k) {
      deviation = std::max(deviation, std::abs(rotation_vector(sim.history()[k].attitude).x() -
                                               rotation_vector(rigid.history()[k].attitude).x()));
    }
    return deviation;
  };
  const double uncompensated = residual_oscillation(false);
  const double compensated = residual_oscillation(true);
  std::printf("slosh compensation: measured max attitude deviation from the rigid PD response "
              "%.3e rad uncompensated, %.3e rad compensated; required ratio < 0.05\n",
              uncompensated, compensated);
  EXPECT_GT(uncompensated, 1e-4);
  EXPECT_LT(compensated, 0.05 * uncompensated);
}
