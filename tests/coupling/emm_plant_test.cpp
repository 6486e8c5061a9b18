// Validation of the EMM plant Gamma_s'' = -A_s Omega - B_s Omega' - C_s Gamma_s' - K_s Gamma_s
// (docs/equations.md, "Equivalent mechanical model") driven in prescribed-motion mode by the body
// rate of the SPICEsat bang-stop-bang slew (I_sat = 0.058 kg m^2, +/-0.006 N m, 30-36 s and
// 46-52 s), compared with the closed-form solution of the linear ODE assembled interval by interval
// (particular solution for a linear input plus the damped homogeneous solution, Gamma_s and
// Gamma_s' continuous).
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/emm_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sloshkit::coupling;

namespace {

const EmmAxisCoefficients kSpicesat{0.02, 0.05, 0.1885, 3.553};

// Exact Gamma_s(t) for a piecewise-linear Omega given by (times, rates), from rest.
struct ExactEmm {
  EmmAxisCoefficients c;
  std::vector<double> times;
  std::vector<double> rates;

  // Advances (Gamma_s, Gamma_s') by tau on an interval where Omega = omega0 + slope tau.
  void propagate(double& gamma, double& gamma_rate, double omega0, double slope, double tau) const {
    const double sigma = -0.5 * c.c_s;
    const double wd = std::sqrt(c.k_s - 0.25 * c.c_s * c.c_s);
    // Particular solution p0 + p1 tau of Gamma'' + C Gamma' + K Gamma = -A (omega0 + s tau) - B s.
    const double p1 = -c.a_s * slope / c.k_s;
    const double p0 = (-c.a_s * omega0 - c.b_s * slope - c.c_s * p1) / c.k_s;
    const double c1 = gamma - p0;
    const double c2 = (gamma_rate - p1 - sigma * c1) / wd;
    const double e = std::exp(sigma * tau);
    const double cs = std::cos(wd * tau);
    const double sn = std::sin(wd * tau);
    gamma = p0 + p1 * tau + e * (c1 * cs + c2 * sn);
    gamma_rate = p1 + e * ((sigma * c1 + wd * c2) * cs + (sigma * c2 - wd * c1) * sn);
  }

  double at(double t) const {
    double gamma = 0.0;
    double gamma_rate = 0.0;
    for (std::size_t j = 0; j + 1 < times.size(); ++j) {
      const double slope = (rates[j + 1] - rates[j]) / (times[j + 1] - times[j]);
      if (t <= times[j + 1]) {
        propagate(gamma, gamma_rate, rates[j], slope, t - times[j]);
        return gamma;
      }
      propagate(gamma, gamma_rate, rates[j], slope, times[j + 1] - times[j]);
    }
    propagate(gamma, gamma_rate, rates.back(), 0.0, t - times.back()); // rate held after the table
    return gamma;
  }
};

} // namespace

TEST(EmmPlant, BangStopBangMatchesExactSolution) {
  BangStopBang slew;
  slew.torque = 0.006;
  slew.duration = 6.0;
  slew.dwell = 10.0;
  slew.start_time = 30.0;
  slew.axes = parse_axis_set("xyz");
  const Eigen::Vector3d inertia(0.058, 0.058, 0.058);
  PrescribedRate rate = rate_from_bang_stop_bang(slew, inertia, 100.0);

  EmmModel model;
  model.axes[0] = kSpicesat;
  model.axes[2] = EmmAxisCoefficients{0.01, 0.03, 0.3, 5.0}; // a second, different axis
  SimulationConfig config;
  config.dry_body.mass = 7.5;
  config.dry_body.inertia = Eigen::Matrix3d::Identity() * 0.058;
  config.end_time = 100.0;
  config.time_step = 0.01;
  config.prescribed_rate = rate;
  CoupledSimulation sim(config, std::make_unique<EmmPlant>(model), nullptr);
  sim.run();

  std::vector<double> rates_x;
  for (const double t : rate.times()) {
    rates_x.push_back(rate.angular_velocity(t).x());
  }
  const ExactEmm exact_x{kSpicesat, rate.times(), rates_x};
  const ExactEmm exact_z{*model.axes[2], rate.times(), rates_x};
  double worst = 0.0;
  double peak = 0.0;
  for (const HistoryRow& row : sim.history()) {
    worst = std::max(worst, std::abs(row.loads.slosh_torque.x() - exact_x.at(row.time)));
    worst = std::max(worst, std::abs(row.loads.slosh_torque.z() - exact_z.at(row.time)));
    peak = std::max(peak, std::abs(exact_x.at(row.time)));
    EXPECT_EQ(row.loads.slosh_torque.y(), 0.0); // absent axis: no slosh
  }
  std::printf("EMM plant vs exact solution, bang-stop-bang, %zu samples: peak |Gamma_s| %.6e N m, "
              "measured max error / peak %.3e, tolerance 1e-9\n",
              sim.history().size(), peak, worst / peak);
  EXPECT_GT(peak, 1e-4);
  EXPECT_LT(worst / peak, 1e-9);
  EXPECT_NEAR(sim.summary().peak_slosh_torque.x(), peak, 1e-9 * peak);
}

TEST(EmmPlant, InitialConditionFreeDecay) {
  // Free decay from Gamma_s(0) = 1e-3, Gamma_s'(0) = 0 at zero rate, one big exact step.
  EmmModel model;
  model.axes[1] = kSpicesat;
  EmmPlant plant(model);
  plant.set_initial_condition(Eigen::Vector3d(0.0, 1e-3, 0.0), Eigen::Vector3d::Zero());
  const sloshkit::vof::FrameMotion rest;
  plant.start(rest);
  const SloshLoads loads = plant.trial_step(rest, rest, 7.3);
  const double sigma = -0.5 * kSpicesat.c_s;
  const double wd = std::sqrt(kSpicesat.k_s - sigma * sigma);
  const double exact =
      1e-3 * std::exp(sigma * 7.3) * (std::cos(wd * 7.3) - sigma / wd * std::sin(wd * 7.3));
  std::printf("EMM free decay Gamma_s(7.3 s): measured relative error %.3e, tolerance 1e-12\n",
              std::abs(loads.slosh_torque.y() - exact) / 1e-3);
  EXPECT_NEAR(loads.slosh_torque.y(), exact, 1e-15);
  // trial_step did not change the accepted state.
  EXPECT_DOUBLE_EQ(plant.slosh_torque().y(), 1e-3);
  plant.accept();
  EXPECT_DOUBLE_EQ(plant.slosh_torque().y(), loads.slosh_torque.y());
}

TEST(EmmPlant, RejectsBadCoefficients) {
  EmmModel model;
  model.axes[0] = EmmAxisCoefficients{0.02, 0.05, 0.1885, 0.0};
  EXPECT_THROW(EmmPlant{model}, std::invalid_argument);
  model.axes[0] = EmmAxisCoefficients{0.02, 0.05, -1.0, 3.0};
  EXPECT_THROW(EmmPlant{model}, std::invalid_argument);
}
