// Validation of the spacecraft dynamics (docs/equations.md "Frames and equations"):
//  * torque-free axisymmetric body with constant wheel momentum on the symmetry axis: the
//    transverse rate turns at lambda = ((I3 - I1) w3 + h)/I1 (exact); RK4 shows order 4;
//  * free-floating spacecraft (full inertia tensor, dry CoM off O, wheels spun up, PD control
//    exchanging momentum with the wheels, 3-axis EMM slosh): total angular momentum of
//    structure + wheels + liquid about the inertial origin conserved to 1e-10;
//  * single-axis reduction I_sat Omega' = Gamma_RW + Gamma_s: the 3-D coupled loop against the
//    exact solution of the linear 5-state system (wheel filter, rigid axis, EMM) for a
//    bang-stop-bang command; the partitioned error converges at order 1 (explicit) and 2 (one
//    sub-iteration).
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/emm_plant.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <cstdio>

using namespace sloshkit::coupling;

namespace {

double precession_error(double dt) {
  const double i1 = 0.05;
  const double i3 = 0.08;
  const double h = 0.01;
  MassProperties mass;
  mass.mass = 8.0;
  mass.inertia = Eigen::Vector3d(i1, i1, i3).asDiagonal();
  const RigidBody body(mass);
  RigidBodyState s;
  s.angular_velocity = Eigen::Vector3d(0.1, 0.0, 0.3);
  s.wheel_momentum = Eigen::Vector3d(0.0, 0.0, h);
  const double t_end = 20.0;
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k < n; ++k) {
    s = body.step(s, RigidBodyLoads{}, dt);
  }
  const double lambda = ((i3 - i1) * 0.3 + h) / i1;
  const Eigen::Vector3d exact(0.1 * std::cos(lambda * t_end), 0.1 * std::sin(lambda * t_end), 0.3);
  return (s.angular_velocity - exact).norm();
}

} // namespace

TEST(RigidBody, AxisymmetricPrecessionAndOrder) {
  const double e1 = precession_error(0.2);
  const double e2 = precession_error(0.1);
  const double e3 = precession_error(0.05);
  const double order = std::log2(e2 / e3);
  std::printf("torque-free precession with wheel momentum: error %.3e / %.3e / %.3e rad/s at "
              "dt 0.2/0.1/0.05 s; measured order %.3f, required >= 3.8\n",
              e1, e2, e3, order);
  EXPECT_LT(e3, 1e-8);
  EXPECT_GT(order, 3.8);
  EXPECT_GT(std::log2(e1 / e2), 3.8);
}

TEST(RigidBody, RejectsNonPositiveInertia) {
  MassProperties mass;
  mass.mass = 1.0;
  mass.inertia = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  EXPECT_THROW(RigidBody{mass}, std::invalid_argument);
}

TEST(CoupledSimulation, FreeFloatingAngularMomentumConserved) {
  SimulationConfig config;
  config.dry_body.mass = 7.0;
  config.dry_body.centre_of_mass = Eigen::Vector3d(0.01, -0.02, 0.005);
  config.dry_body.inertia << 0.058, 0.002, -0.001, 0.002, 0.062, 0.0015, -0.001, 0.0015, 0.05;
  config.end_time = 60.0;
  config.time_step = 0.01;
  config.initial_state.angular_velocity = Eigen::Vector3d(0.02, -0.03, 0.05);
  config.initial_state.wheel_momentum = Eigen::Vector3d(0.01, -0.004, 0.02);
  config.sub_iterations = 1;
  FrozenLiquid liquid;
  liquid.mass = 0.5;
  liquid.centre = Eigen::Vector3d(0.0, 0.15, 0.0);
  liquid.inertia = liquid.mass * (liquid.centre.squaredNorm() * Eigen::Matrix3d::Identity() -
                                  liquid.centre * liquid.centre.transpose());
  liquid.inertia.diagonal() += Eigen::Vector3d(2e-4, 1e-4, 2e-4);
  EmmModel model;
  model.axes[0] = EmmAxisCoefficients{0.02, 0.05, 0.1885, 3.553};
  model.axes[1] = EmmAxisCoefficients{0.01, 0.02, 0.25, 2.0};
  model.axes[2] = EmmAxisCoefficients{0.015, 0.04, 0.15, 4.5};
  const PidGains gains = place_poles(config.dry_body.inertia + liquid.inertia, 0.4, 0.7);
  const Eigen::Quaterniond target(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, -1).normalized()));
  CoupledSimulation sim(config, std::make_unique<EmmPlant>(model, liquid),
                        std::make_unique<AttitudePidController>(gains, target));
  const Eigen::Vector3d initial = sim.total_angular_momentum();
  sim.run();
  const SimulationSummary s = sim.summary();
  std::printf("free-floating spacecraft, EMM plant, 60 s: |L0| = %.6e N m s, peak |Gamma_s| = "
              "%.3e N m, peak |Gamma_rw| = %.3e N m; measured max |L - L0|/|L0| = %.3e, "
              "tolerance 1e-10\n",
              initial.norm(), s.peak_slosh_torque.maxCoeff(), s.peak_wheel_torque.maxCoeff(),
              s.peak_angular_momentum_drift);
  // The run must really exchange momentum: wheels, slosh and translation all active.
  EXPECT_GT(s.peak_slosh_torque.maxCoeff(), 1e-4);
  EXPECT_GT(s.peak_wheel_torque.maxCoeff(), 1e-3);
  EXPECT_GT(sim.state().origin_position.norm(), 1e-5);
  EXPECT_LT(s.peak_angular_momentum_drift, 1e-10);
}

namespace {

// Exact single-axis solution: x = (x_w1, x_w2, Omega, z1, z2) with the wheel filter, the rigid axis
// I Omega' = Gamma_rw + Gamma_s and the EMM realisation; u = Gamma_cmd piecewise constant.
struct SingleAxisExact {
  Eigen::Matrix<double, 5, 5> a;
  Eigen::Matrix<double, 5, 1> b;

  SingleAxisExact(double inertia, const EmmAxisCoefficients& c) {
    const SecondOrderTransferFunction w = spicesat_wheel_filter();
    const SecondOrderTransferFunction e = emm_transfer_function(c);
    a.setZero();
    b.setZero();
    a.block<2, 2>(0, 0) = w.state_matrix();
    b.head<2>() = w.input_vector();
    a(2, 0) = 1.0 / inertia;
    a(2, 3) = 1.0 / inertia;
    a.block<2, 2>(3, 3) = e.state_matrix();
    a.block<2, 1>(3, 2) = e.input_vector();
  }

  Eigen::Matrix<double, 5, 1> propagate(const Eigen::Matrix<double, 5, 1>& x, double u,
                                        double tau) const {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    m.topLeftCorner<5, 5>() = a * tau;
    m.block<5, 1>(0, 5) = b * tau;
    const Eigen::Matrix<double, 6, 6> e = m.exp();
    return e.topLeftCorner<5, 5>() * x + e.block<5, 1>(0, 5) * u;
  }
};

struct ReductionError {
  double rate;   // max |Omega - exact| / peak Omega
  double torque; // max |Gamma_s - exact| / peak Gamma_s
};

ReductionError single_axis_error(double dt, int sub_iterations,
                                 SloshLoadPredictor predictor = SloshLoadPredictor::held) {
  const double inertia = 0.058;
  const EmmAxisCoefficients c{0.02, 0.05, 0.1885, 3.553};
  BangStopBang slew{0.006, 6.0, 10.0, 30.0, parse_axis_set("x")};
  SimulationConfig config;
  config.dry_body.mass = 7.5;
  config.dry_body.inertia = Eigen::Matrix3d::Identity() * inertia;
  config.end_time = 70.0;
  config.time_step = dt;
  config.sub_iterations = sub_iterations;
  config.predictor = predictor;
  EmmModel model;
  model.axes[0] = c;
  CoupledSimulation sim(
      config, std::make_unique<EmmPlant>(model),
      std::make_unique<OpenLoopController>([slew](double t) { return slew.at(t); }));
  sim.run();
  const SingleAxisExact exact(inertia, c);
  Eigen::Matrix<double, 5, 1> x = Eigen::Matrix<double, 5, 1>::Zero();
  double t = 0.0;
  double rate_err = 0.0;
  double torque_err = 0.0;
  double rate_peak = 0.0;
  double torque_peak = 0.0;
  // Compare every 0.5 s; the command is constant between the sample instants used.
  for (const HistoryRow& row : sim.history()) {
    if (std::abs(std::remainder(row.time, 0.5)) > 1e-9) {
      continue;
    }
    x = exact.propagate(x, slew.at(t + 1e-9).x(), row.time - t);
    t = row.time;
    rate_err = std::max(rate_err, std::abs(row.angular_velocity.x() - x(2)));
    torque_err = std::max(torque_err, std::abs(row.loads.slosh_torque.x() - x(3)));
    rate_peak = std::max(rate_peak, std::abs(x(2)));
    torque_peak = std::max(torque_peak, std::abs(x(3)));
    EXPECT_EQ(row.angular_velocity.y(), 0.0);
    EXPECT_EQ(row.angular_velocity.z(), 0.0);
  }
  return {rate_err / rate_peak, torque_err / torque_peak};
}

} // namespace

TEST(CoupledSimulation, SingleAxisReductionConverges) {
  const ReductionError explicit_coarse = single_axis_error(0.02, 0);
  const ReductionError explicit_fine = single_axis_error(0.01, 0);
  const ReductionError iterated_coarse = single_axis_error(0.02, 1);
  const ReductionError iterated_fine = single_axis_error(0.01, 1);
  const double order_explicit = std::log2(explicit_coarse.torque / explicit_fine.torque);
  const double order_iterated = std::log2(iterated_coarse.torque / iterated_fine.torque);
  std::printf("single-axis reduction vs exact 5-state LTI (dt 0.02 / 0.01 s):\n"
              "  explicit: Omega err %.3e / %.3e, Gamma_s err %.3e / %.3e, measured order %.2f "
              "(required >= 0.9)\n"
              "  1 sub-iteration: Omega err %.3e / %.3e, Gamma_s err %.3e / %.3e, measured order "
              "%.2f (required >= 1.8); tolerance at dt 0.01: 1e-4 relative\n",
              explicit_coarse.rate, explicit_fine.rate, explicit_coarse.torque,
              explicit_fine.torque, order_explicit, iterated_coarse.rate, iterated_fine.rate,
              iterated_coarse.torque, iterated_fine.torque, order_iterated);
  EXPECT_GT(order_explicit, 0.9);
  EXPECT_GT(order_iterated, 1.8);
  EXPECT_LT(iterated_fine.torque, 1e-4);
  EXPECT_LT(iterated_fine.rate, 1e-4);
}

TEST(CoupledSimulation, SingleAxisReductionConvergesAtSecondOrderWithOnePlantPass) {
  // The linear predictor without sub-iteration: one plant pass per step, and order 2 as with a
  // sub-iteration (the predictor's error is O(dt^2) per step, as the trapezoidal sub-iteration's;
  // Felippa, Park & Farhat 2001 on predictors of staggered schemes). 1.8 leaves room for the
  // pre-asymptotic part at dt 0.02 s; the held predictor measures about 1.
  const ReductionError coarse = single_axis_error(0.02, 0, SloshLoadPredictor::linear);
  const ReductionError fine = single_axis_error(0.01, 0, SloshLoadPredictor::linear);
  const double order = std::log2(coarse.torque / fine.torque);
  std::printf("single-axis reduction, one pass, linear predictor (dt 0.02 / 0.01 s): Omega err "
              "%.3e / %.3e, Gamma_s err %.3e / %.3e, measured order %.2f (required >= 1.8); "
              "tolerance at dt 0.01: 1e-4 relative\n",
              coarse.rate, fine.rate, coarse.torque, fine.torque, order);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(fine.torque, 1e-4);
  EXPECT_LT(fine.rate, 1e-4);
}
