// The campaign's coupled free run (campaign/coupled_run.hpp) and its recommendation rule
// (campaign/report.hpp), on synthetic histories from an independent integrator: a slosh mass on a
// spring (the spring_mass EMM, z'' = -K z - C z' - M Omega', Gamma_s = K z + C z' + M Omega')
// coupled to a rigid body about x, I_sat Omega' = Gamma_rw + Gamma_s, eliminated exactly to
// (I_sat - M) Omega' = Gamma_rw + K z + C z' and integrated by RK4 at a twentieth of the sample
// step. The wheel torque is a smooth slew, T sin(2 pi t / P) over one period P, then nothing.
#include "campaign/coupled_run.hpp"
#include "campaign/model_steppers.hpp"
#include "campaign/report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace campaign = sloshkit::cli::campaign;
namespace id = sloshkit::identify;

namespace {

constexpr double kInertia = 0.058; // I_sat about x, kg m^2 (SPICEsat)
constexpr double kTorque = 0.004;  // N m
constexpr double kPeriod = 10.0;   // s, of the slew
constexpr double kDuration = 100.0;
constexpr double kDt = 0.01; // s, sample step
// The slosh: 0.3 kg at 0.15 m, 0.3 Hz, damping ratio 0.05.
const double kOmegaN = 2.0 * M_PI * 0.3;
const double kK = kOmegaN * kOmegaN;
const double kC = 2.0 * 0.05 * kOmegaN;
const double kM = 0.3 * 0.15 * 0.15;

double wheel_torque(double t) {
  return t < kPeriod ? kTorque * std::sin(2.0 * M_PI * t / kPeriod) : 0.0;
}

// The independent reference: state (Omega, z, z', h_w) by RK4, 20 sub-steps per sample.
campaign::ManoeuvreHistory synthetic_history() {
  const auto samples = static_cast<Eigen::Index>(std::lround(kDuration / kDt)) + 1;
  id::Dataset data;
  data.names = {"time",        "omega_x",     "omega_y",     "omega_z",
                "omega_dot_x", "omega_dot_y", "omega_dot_z", "gamma_rw_x",
                "gamma_rw_y",  "gamma_rw_z",  "h_w_x",       "h_w_y",
                "h_w_z",       "gamma_s_x",   "gamma_s_y",   "gamma_s_z"};
  data.units.assign(data.names.size(), "");
  data.values = Eigen::MatrixXd::Zero(samples, static_cast<Eigen::Index>(data.names.size()));
  using State = Eigen::Vector4d;
  const auto rate_derivative = [](double t, const State& s) {
    return (wheel_torque(t) + kK * s(1) + kC * s(2)) / (kInertia - kM);
  };
  const auto derivative = [&](double t, const State& s) {
    const double w_dot = rate_derivative(t, s);
    return State(w_dot, s(2), -kK * s(1) - kC * s(2) - kM * w_dot, -wheel_torque(t));
  };
  State s = State::Zero();
  constexpr int kSubsteps = 20;
  const double h = kDt / kSubsteps;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    const double w_dot = rate_derivative(t, s);
    data.values(k, 0) = t;
    data.values(k, 1) = s(0);
    data.values(k, 4) = w_dot;
    data.values(k, 7) = wheel_torque(t);
    data.values(k, 10) = s(3);
    data.values(k, 13) = kK * s(1) + kC * s(2) + kM * w_dot;
    for (int i = 0; i < kSubsteps; ++i) {
      const double ti = t + i * h;
      const State k1 = derivative(ti, s);
      const State k2 = derivative(ti + h / 2, s + h / 2 * k1);
      const State k3 = derivative(ti + h / 2, s + h / 2 * k2);
      const State k4 = derivative(ti + h, s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  campaign::ManoeuvreHistory history;
  history.manoeuvre.name = "synthetic-x";
  history.manoeuvre.axes = "x";
  history.manoeuvre.role = campaign::Role::held_out;
  history.data = data;
  return history;
}

id::EmmAxisModel axis_model(id::EmmKind kind, const Eigen::VectorXd& parameters) {
  id::EmmAxisModel model;
  model.axis = "x";
  model.fit.kind = kind;
  model.fit.parameters = parameters;
  return model;
}

campaign::CoupledRun coupled(campaign::SloshStepper& model,
                             const campaign::ManoeuvreHistory& history) {
  return campaign::run_coupled(model, history, kInertia * Eigen::Matrix3d::Identity(),
                               Eigen::Vector3d::Zero());
}

// Both schemes are second order in the step; what separates them from the reference's RK4 at
// dt / 20 is the trapezoidal rule's phase error on the slew, (w dt)^2 / 12 at its angular frequency
// w = 2 pi / P: 3.3e-6 of the rate (the slosh mode's own error, (w_n dt)^2 / 12 = 3e-5 of the
// slosh's 1 % share of the rate, is ten times smaller). Bound: twice that.
const double kRateNrmseBound = std::pow(2.0 * M_PI / kPeriod * kDt, 2) / 6.0;

TEST(CampaignCoupledRun, TheTrueSpringMassModelReproducesTheCoupledRate) {
  const campaign::ManoeuvreHistory history = synthetic_history();
  const auto model = campaign::emm_stepper(
      {axis_model(id::EmmKind::spring_mass, Eigen::Vector3d(kK, kC, kM))}, kDt);
  const campaign::CoupledRun run = coupled(*model, history);
  ASSERT_TRUE(run.bounded) << run.divergence;
  ASSERT_EQ(run.rate_nrmse.size(), 1u);
  std::cout << "measured: coupled rate NRMSE of the true spring-mass model " << run.rate_nrmse[0]
            << " (bound " << kRateNrmseBound << ")\n";
  EXPECT_LT(run.rate_nrmse[0], kRateNrmseBound);
  EXPECT_EQ(run.time.size(), history.data.values.rows()); // the whole record (an odd count)

  // The slosh must matter to the rate for the test to see the feedback: without it the rigid body
  // misses the measured rate by far more than the bound.
  campaign::NoSlosh rigid_body;
  const campaign::CoupledRun rigid = coupled(rigid_body, history);
  ASSERT_TRUE(rigid.bounded);
  std::cout << "measured: rate NRMSE of the rigid body alone " << rigid.rate_nrmse[0] << "\n";
  EXPECT_GT(rigid.rate_nrmse[0], 100.0 * kRateNrmseBound);
}

TEST(CampaignCoupledRun, AFourCoefficientModelWithItsRateTermFlippedIsUnstableInTheLoop) {
  const campaign::ManoeuvreHistory history = synthetic_history();
  // The SPICEsat four-coefficient EMM (A_s, B_s, C_s, K_s) is stable in the loop: coupled to
  // I_sat Omega' = Gamma_s its characteristic polynomial I s^3 + C I s^2 + (K I + B) s + A has
  // roots -0.055 +- 2.10i and -0.078 /s. With A_s = -0.02 the real root is +0.078 /s: the loop
  // grows e-fold every 13 s, while the model itself (K_s, C_s > 0) stays stable on any prescribed
  // rate, so its free-run score cannot see it.
  const Eigen::Vector4d stable(0.02, 0.05, 0.1885, 3.553);
  Eigen::Vector4d flipped = stable;
  flipped(0) = -flipped(0);
  const auto stable_model =
      campaign::emm_stepper({axis_model(id::EmmKind::four_coefficient, stable)}, kDt);
  const campaign::CoupledRun stable_run = coupled(*stable_model, history);
  EXPECT_TRUE(stable_run.bounded) << stable_run.divergence;

  id::EmmHistory free_run_input;
  free_run_input.name = history.manoeuvre.name;
  free_run_input.time = history.data.column("time");
  free_run_input.rate = history.data.column("omega_x");
  free_run_input.rate_derivative = history.data.column("omega_dot_x");
  free_run_input.torque = history.data.column("gamma_s_x");
  const Eigen::VectorXd free_run =
      id::simulate_emm(id::EmmKind::four_coefficient, flipped, free_run_input);
  ASSERT_TRUE(free_run.allFinite());
  // The slew's rate returns to zero at t = P, and the free run's torque dies away after it.
  EXPECT_LT(free_run.tail(free_run.size() / 4).cwiseAbs().maxCoeff(),
            0.1 * free_run.cwiseAbs().maxCoeff());

  const auto model =
      campaign::emm_stepper({axis_model(id::EmmKind::four_coefficient, flipped)}, kDt);
  const campaign::CoupledRun run = coupled(*model, history);
  std::cout << "measured: the flipped model's coupled run "
            << (run.bounded ? "bounded" : "diverges") << " at t = " << run.divergence_time
            << " s: " << run.divergence << "\n";
  EXPECT_FALSE(run.bounded);
  EXPECT_GT(run.divergence_time, 0.0);
  EXPECT_LT(run.divergence_time, kDuration);

  campaign::ModelResult result;
  result.model = "four_coefficient";
  result.coupled = {run};
  EXPECT_TRUE(campaign::unstable_in_loop(result));
}

campaign::ModelResult scored(const std::string& name, double worst_nrmse, bool bounded) {
  campaign::ModelResult m;
  m.model = name;
  campaign::Prediction p;
  p.model = name;
  p.manoeuvre = "held";
  p.score.nrmse = worst_nrmse;
  m.held_out = {p, p};
  m.held_out[0].score.nrmse = 0.5 * worst_nrmse;
  campaign::CoupledRun run;
  run.manoeuvre = "held";
  run.bounded = bounded;
  m.coupled = {run};
  return m;
}

TEST(CampaignRecommendation, NoModelWithoutSkillUnstableInTheLoopOrOnTheMassBoundIsRecommended) {
  // Skill: the smallest worst-case NRMSE among the models stable in the loop.
  campaign::Recommendation r = campaign::recommend(
      {scored("narx", 0.1, false), scored("dmdc", 0.4, true), scored("sindy", 0.6, true)});
  EXPECT_EQ(r.model, "dmdc"); // narx is better on the score but diverges in the loop
  EXPECT_EQ(r.least_bad, "");
  // No skill: every worst-case NRMSE >= 1 (no better than zero torque): none recommended, the
  // least bad named.
  r = campaign::recommend(
      {scored("narx", 2.03, true), scored("neural_narx", 1.49, true), scored("dmdc", 0.2, false)});
  EXPECT_EQ(r.model, "");
  EXPECT_EQ(r.least_bad, "neural_narx");
  EXPECT_DOUBLE_EQ(r.worst_nrmse, 1.49);
  EXPECT_EQ(campaign::recommended_model({scored("narx", 1.0, true)}), "");
  EXPECT_EQ(campaign::recommended_model({scored("narx", 0.999, true)}), "narx");
  // A spring-mass fit whose slosh mass ends on the liquid's mass is not a physical model, however
  // well it scores.
  campaign::ModelResult on_bound = scored("spring_mass", 0.3, true);
  on_bound.slosh_mass_on_bound = true;
  r = campaign::recommend({on_bound, scored("nonlinear_emm", 0.9, true)});
  EXPECT_EQ(r.model, "nonlinear_emm");
  EXPECT_EQ(campaign::recommended_model({on_bound}), "");
}

} // namespace
