// Validation of the reaction-wheel filter H(s) = (1.2 s + 0.76)/(s^2 + 2.4 s + 0.76) and its exact
// discretisation (docs/benchmarks.md section 5): step response, poles, DC gain, impulse response,
// the first-order-hold (ramp) propagation against closed forms, and the torque/momentum limits.
#include "sloshkit/coupling/reaction_wheels.hpp"
#include "sloshkit/coupling/second_order_lti.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sloshkit::coupling;

namespace {

// Closed-form step response by partial fractions with the two real poles p1, p2:
// y(t) = 1 + r1/p1 e^{p1 t} + r2/p2 e^{p2 t}, r_i = (1.2 p_i + 0.76)/(p_i - p_j).
double exact_step(double t) {
  const double d = std::sqrt(2.4 * 2.4 - 4.0 * 0.76);
  const double p1 = (-2.4 + d) / 2.0;
  const double p2 = (-2.4 - d) / 2.0;
  const double r1 = (1.2 * p1 + 0.76) / (p1 - p2);
  const double r2 = (1.2 * p2 + 0.76) / (p2 - p1);
  return 1.0 + r1 / p1 * std::exp(p1 * t) + r2 / p2 * std::exp(p2 * t);
}

double simulated_step(double t_end, double dt) {
  const DiscreteSecondOrder d = discretise(spicesat_wheel_filter(), dt);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 0; k < n; ++k) {
    x = d.step_zoh(x, 1.0);
  }
  return x(0);
}

} // namespace

TEST(WheelFilter, StepResponseMatchesPublishedValues) {
  const double times[] = {0.5, 1.0, 2.0, 5.0, 10.0};
  const double published[] = {0.403875, 0.590464, 0.755278, 0.923448, 0.988286};
  double worst = 0.0;
  double worst_exact = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double y = simulated_step(times[i], 0.01);
    worst = std::max(worst, std::abs(y - published[i]));
    worst_exact = std::max(worst_exact, std::abs(y - exact_step(times[i])));
  }
  std::printf(
      "wheel step response vs the published table: measured max |dy| %.3e, tolerance 1e-6\n",
      worst);
  std::printf("wheel step response vs closed form: measured max |dy| %.3e, tolerance 1e-12\n",
              worst_exact);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_exact, 1e-12);
}

TEST(WheelFilter, ExactForAnyStepSize) {
  // Exact discretisation: one 5 s step gives the same answer as 500 small ones.
  const double one = simulated_step(5.0, 5.0);
  const double many = simulated_step(5.0, 0.01);
  std::printf("ZOH step-size independence y(5): measured |dy| %.3e, tolerance 1e-13\n",
              std::abs(one - many));
  EXPECT_LT(std::abs(one - many), 1e-13);
}

TEST(WheelFilter, PolesZeroAndDcGain) {
  const SecondOrderTransferFunction h = spicesat_wheel_filter();
  const auto poles = h.poles();
  const double p_slow = std::max(poles[0].real(), poles[1].real());
  const double p_fast = std::min(poles[0].real(), poles[1].real());
  const double wn = std::sqrt(h.a0);
  const double zeta = h.a1 / (2.0 * wn);
  const double err = std::max({std::abs(p_slow + 0.375379), std::abs(p_fast + 2.024621),
                               std::abs(wn - 0.871780), std::abs(zeta - 1.37649) / 10.0});
  std::printf("poles %.6f %.6f, wn %.6f, zeta %.5f, DC gain %.15f: measured max error %.2e, "
              "tolerance 5e-7\n",
              p_slow, p_fast, wn, zeta, h.dc_gain(), err);
  EXPECT_LT(err, 5e-7);
  EXPECT_EQ(poles[0].imag(), 0.0);
  EXPECT_NEAR(h.dc_gain(), 1.0, 1e-15);
  // The state matrix has the same eigenvalues (realisation check).
  const Eigen::Vector2cd eig = h.state_matrix().eigenvalues();
  EXPECT_NEAR(std::min(eig(0).real(), eig(1).real()), p_fast, 1e-12);
  EXPECT_NEAR(-h.b0 / h.b1, -0.633333, 5e-7);
}

TEST(WheelFilter, ImpulseAndRampResponse) {
  // Impulse response h(t) = d/dt step: from a state x0 = B (unit impulse), y(t) = C e^{At} B.
  const SecondOrderTransferFunction h = spicesat_wheel_filter();
  const Eigen::Vector2d impulse = h.input_vector();
  const double h1 = discretise(h, 1.0).transition.row(0).dot(impulse);
  const double h2 = discretise(h, 2.0).transition.row(0).dot(impulse);
  std::printf("impulse response: measured h(0+) %.6f h(1) %.6f h(2) %.6f (table 1.2, 0.262617, "
              "0.106241), tolerance 5e-7\n",
              impulse(0), h1, h2);
  EXPECT_NEAR(h1, 0.262617, 5e-7);
  EXPECT_NEAR(h2, 0.106241, 5e-7);
  // Ramp input u = t: y(t) = integral of the step response = t - 1.2/0.76 ... closed form by
  // integrating exact_step: y_ramp(t) = t + sum r_i/p_i^2 (e^{p_i t} - 1).
  const double d = std::sqrt(2.4 * 2.4 - 4.0 * 0.76);
  const double p[2] = {(-2.4 + d) / 2.0, (-2.4 - d) / 2.0};
  const double r[2] = {(1.2 * p[0] + 0.76) / (p[0] - p[1]), (1.2 * p[1] + 0.76) / (p[1] - p[0])};
  const double t_end = 3.0;
  double exact = t_end;
  for (int i = 0; i < 2; ++i) {
    exact += r[i] / (p[i] * p[i]) * (std::exp(p[i] * t_end) - 1.0);
  }
  const DiscreteSecondOrder step = discretise(h, 0.3);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (int k = 0; k < 10; ++k) {
    x = step.step_foh(x, 0.3 * k, 0.3 * (k + 1));
  }
  std::printf("first-order hold, ramp input y(3): measured |dy| %.3e, tolerance 1e-13\n",
              std::abs(x(0) - exact));
  EXPECT_LT(std::abs(x(0) - exact), 1e-13);
}

TEST(WheelFilter, TorqueAndMomentumLimits) {
  ReactionWheels wheels(ReactionWheelParams{});
  // A large command saturates at 0.006 N m.
  WheelTorqueOverStep out{};
  for (int k = 0; k < 3000; ++k) {
    out = wheels.step(Eigen::Vector3d(1.0, -1.0, 0.003), Eigen::Vector3d::Zero(), 0.01);
  }
  EXPECT_DOUBLE_EQ(out.torque[2].x(), 0.006);
  EXPECT_DOUBLE_EQ(out.torque[2].y(), -0.006);
  EXPECT_NEAR(out.torque[2].z(), 0.003, 1e-6);
  // At the momentum limit a torque that would spin the wheel further up (dh/dt = -Gamma) is cut
  // to zero; one that spins it down still passes.
  const Eigen::Vector3d spinning_down = wheels.delivered(Eigen::Vector3d(0.05, -0.05, 0.05));
  EXPECT_DOUBLE_EQ(spinning_down.x(), 0.006);
  EXPECT_DOUBLE_EQ(spinning_down.y(), -0.006);
  EXPECT_NEAR(spinning_down.z(), 0.003, 1e-6);
  const Eigen::Vector3d spinning_up = wheels.delivered(Eigen::Vector3d(-0.05, 0.05, -0.05));
  EXPECT_EQ(spinning_up, Eigen::Vector3d::Zero());
  EXPECT_THROW(ReactionWheels(ReactionWheelParams{spicesat_wheel_filter(), 0.0, 0.05}),
               std::invalid_argument);
}

TEST(WheelFilter, IdealWheelDeliversLimitedCommand) {
  ReactionWheelParams p;
  p.ideal = true;
  ReactionWheels wheels(p);
  const WheelTorqueOverStep out =
      wheels.step(Eigen::Vector3d(0.002, -0.01, 0.0), Eigen::Vector3d::Zero(), 0.01);
  for (const Eigen::Vector3d& t : out.torque) {
    EXPECT_EQ(t, Eigen::Vector3d(0.002, -0.006, 0.0));
  }
  EXPECT_EQ(wheels.delivered(Eigen::Vector3d::Zero()), Eigen::Vector3d(0.002, -0.006, 0.0));
}
