// The three-axis nonlinear EMM against an independent integrator of its physics: a slosh mass on
// springs in the rotating, accelerating body frame, written here from Newton's law for the mass,
// the translation of O (M a_O = F_s) and the slosh loads as total loads less the frozen liquid
// (docs/equations.md), integrated by RK4 at a tenth of the sample step with analytic body rates.
// The library instead eliminates a_O in closed form, takes one RK4 step per sample and sees the
// rates only at the samples (linear between them).
#include "sloshkit/identify/nonlinear_emm.hpp"
#include "sloshkit/identify/scoring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

namespace sloshkit::identify {
namespace {

constexpr double kDt = 0.01;         // s, sample step
constexpr double kTotalMass = 7.5;   // kg, M
constexpr double kLiquidMass = 0.66; // kg, the bound of m_s

NonlinearEmmParameters truth() {
  NonlinearEmmParameters p;
  p.slosh_mass = 0.3;
  p.natural_frequency = {2.0, 1.4, 1.1};
  p.damping_ratio = {0.02, 0.04, 0.03};
  p.rest_position = {0.01, 0.15, -0.004};
  p.non_rotating_inertia = {4e-4, 2e-4, 1e-4};
  return p;
}

// Omega_j = A_j (1 - cos(nu_j t)): at rest with zero acceleration at t = 0.
struct Rates {
  std::array<double, 3> amplitude; // rad/s
  std::array<double, 3> frequency; // rad/s
};

struct Motion {
  Eigen::Vector3d w;
  Eigen::Vector3d wd;
};

Motion motion_at(const Rates& r, double t) {
  Motion m;
  for (int j = 0; j < 3; ++j) {
    m.w(j) = r.amplitude[j] * (1.0 - std::cos(r.frequency[j] * t));
    m.wd(j) = r.amplitude[j] * r.frequency[j] * std::sin(r.frequency[j] * t);
  }
  return m;
}

using State = Eigen::Matrix<double, 6, 1>; // (q, q')

// Newton for the mass with the spring reaction s = m_s (K q + C q') on it:
//   m_s (a_O + w' x r + w x (w x r) + 2 w x q' + q'') = -s,
// and for O (wet centre of mass, no external force): M a_O = F_s = F_mass - F_frozen with
// F_mass = s (the mass's pull on the tank) and F_frozen = -m_s (a_O + w' x r_0 + w x (w x r_0)).
struct Reference {
  NonlinearEmmParameters p;

  Eigen::Vector3d reaction(const State& x) const {
    const Eigen::Vector3d k = p.natural_frequency.cwiseProduct(p.natural_frequency);
    const Eigen::Vector3d c = 2.0 * p.damping_ratio.cwiseProduct(p.natural_frequency);
    return p.slosh_mass * (k.cwiseProduct(x.head<3>()) + c.cwiseProduct(x.tail<3>()));
  }
  Eigen::Vector3d origin_acceleration(const State& x, const Motion& m) const {
    const Eigen::Vector3d& r0 = p.rest_position;
    return (reaction(x) + p.slosh_mass * (m.wd.cross(r0) + m.w.cross(m.w.cross(r0)))) /
           (kTotalMass - p.slosh_mass);
  }
  State derivative(const State& x, const Motion& m) const {
    const Eigen::Vector3d r = p.rest_position + x.head<3>();
    State d;
    d.head<3>() = x.tail<3>();
    d.tail<3>() = -reaction(x) / p.slosh_mass - origin_acceleration(x, m) - m.wd.cross(r) -
                  m.w.cross(m.w.cross(r)) - 2.0 * m.w.cross(x.tail<3>());
    return d;
  }
  Eigen::Vector3d slosh_force(const State& x, const Motion& m) const {
    return kTotalMass * origin_acceleration(x, m);
  }
  // Gamma_s = M_O + J w' + w x (J w) + m_s r_0 x a_O, M_O = r x F_mass the moment on the tank
  // about O, J the frozen inertia of the model's moving parts: the mass at r_0 and D.
  Eigen::Vector3d slosh_torque(const State& x, const Motion& m) const {
    const Eigen::Vector3d& r0 = p.rest_position;
    const Eigen::Vector3d r = r0 + x.head<3>();
    const Eigen::Matrix3d j =
        p.slosh_mass * (r0.squaredNorm() * Eigen::Matrix3d::Identity() - r0 * r0.transpose()) +
        Eigen::Matrix3d(p.non_rotating_inertia.asDiagonal());
    return r.cross(reaction(x)) + j * m.wd + m.w.cross(j * m.w) +
           p.slosh_mass * r0.cross(origin_acceleration(x, m));
  }
};

NonlinearEmmHistory record(const NonlinearEmmParameters& p, const Rates& rates, double duration,
                           const std::string& name) {
  const auto samples = static_cast<Eigen::Index>(std::lround(duration / kDt)) + 1;
  NonlinearEmmHistory h{name,
                        Eigen::VectorXd(samples),
                        Eigen::MatrixXd(samples, 3),
                        Eigen::MatrixXd(samples, 3),
                        Eigen::MatrixXd(samples, 3),
                        Eigen::MatrixXd(samples, 3)};
  const Reference model{p};
  State x = State::Zero();
  constexpr int kSubsteps = 10;
  const double step = kDt / kSubsteps;
  for (Eigen::Index k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * kDt;
    const Motion m = motion_at(rates, t);
    h.time(k) = t;
    h.rate.row(k) = m.w.transpose();
    h.rate_derivative.row(k) = m.wd.transpose();
    h.torque.row(k) = model.slosh_torque(x, m).transpose();
    h.force.row(k) = model.slosh_force(x, m).transpose();
    for (int n = 0; n < kSubsteps; ++n) {
      const double tn = t + n * step;
      const State k1 = model.derivative(x, motion_at(rates, tn));
      const State k2 = model.derivative(x + step / 2 * k1, motion_at(rates, tn + step / 2));
      const State k3 = model.derivative(x + step / 2 * k2, motion_at(rates, tn + step / 2));
      const State k4 = model.derivative(x + step * k3, motion_at(rates, tn + step));
      x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return h;
}

// Slews of up to 0.6 rad/s about all three axes (the campaign's rates), at frequencies below the
// modes' so that each history holds both the forced response and the free slosh.
const Rates kTrainA{{0.5, 0.2, 0.3}, {0.5, 0.8, 0.35}};
const Rates kTrainB{{0.2, 0.6, 0.4}, {0.9, 0.3, 0.6}};
const Rates kHeldOut{{0.4, 0.4, 0.5}, {0.7, 0.5, 0.45}};
constexpr double kDuration = 30.0; // s

NonlinearEmmFitOptions options() {
  NonlinearEmmFitOptions o;
  o.total_mass = kTotalMass;
  o.maximum_slosh_mass = kLiquidMass;
  o.maximum_non_rotating_inertia.setConstant(kLiquidMass * 0.055 * 0.055); // a 55 mm liquid radius
  // The start a campaign has: half the liquid at the tank centre, one frequency for all axes.
  o.start.slosh_mass = 0.5 * kLiquidMass;
  o.start.natural_frequency = Eigen::Vector3d::Constant(1.5);
  o.start.damping_ratio = Eigen::Vector3d::Constant(0.05);
  o.start.rest_position = {0.0, 0.15, 0.0};
  return o;
}

// The library sees the rates only at the samples and holds them linear between, which is off by
// up to h^2/8 |Omega''|, (nu h)^2 / 8 = 1e-5 of the rate for the fastest input (nu = 0.9 rad/s);
// its one RK4 step per sample adds (w h)^4 / 120 ~ 1e-10. The output-error fit matches the
// torques to that 1e-5; the least-determined parameters (the non-rotating inertias, whose torque
// D Omega' is a few per cent of Gamma_s) carry it amplified by about the inverse of their share,
// so 1e-3 of each parameter's own scale (|m_s|, |w|, |r_0|, max |D|) bounds the recovery.
constexpr double kRecoveryTolerance = 1e-3;

Eigen::VectorXd parameter_scale(const NonlinearEmmParameters& p) {
  Eigen::VectorXd s(NonlinearEmmParameters::count);
  s << p.slosh_mass, p.natural_frequency, p.damping_ratio,
      Eigen::Vector3d::Constant(p.rest_position.norm()),
      Eigen::Vector3d::Constant(p.non_rotating_inertia.cwiseAbs().maxCoeff());
  return s;
}

void expect_recovery(const NonlinearEmmFit& fit, const std::string& what) {
  const Eigen::VectorXd expected = truth().to_vector();
  const Eigen::VectorXd error =
      (fit.parameters.to_vector() - expected).cwiseAbs().cwiseQuotient(parameter_scale(truth()));
  std::cout << "nonlinear EMM, " << what << ": Ipopt " << fit.ipopt_status << " in "
            << fit.iterations << " iterations, max error " << error.maxCoeff() << " of scale\n";
  for (int i = 0; i < NonlinearEmmParameters::count; ++i) {
    std::cout << "  " << NonlinearEmmParameters::names()[static_cast<std::size_t>(i)] << " "
              << fit.parameters.to_vector()(i) << " (true " << expected(i) << ", error " << error(i)
              << " of scale, standard error " << fit.standard_errors(i) << ")\n";
  }
  EXPECT_TRUE(fit.converged) << fit.ipopt_status;
  EXPECT_LT(error.maxCoeff(), kRecoveryTolerance);

  // Free run on a held-out slew: the library's simulation of the fitted model against the
  // reference, per axis. Bound: the same 1e-3.
  const NonlinearEmmHistory held = record(truth(), kHeldOut, kDuration, "held");
  const Eigen::MatrixXd predicted =
      simulate_nonlinear_emm(fit.parameters, kTotalMass, held).slosh_torque;
  for (int a = 0; a < 3; ++a) {
    const double e = nrmse(predicted.col(a), held.torque.col(a));
    std::cout << "  held-out NRMSE axis " << a << ": " << e << "\n";
    EXPECT_LT(e, kRecoveryTolerance);
  }
}

std::vector<NonlinearEmmHistory> training(bool with_force) {
  std::vector<NonlinearEmmHistory> h{record(truth(), kTrainA, kDuration, "A"),
                                     record(truth(), kTrainB, kDuration, "B")};
  if (!with_force) {
    for (NonlinearEmmHistory& history : h) {
      history.force.resize(0, 0);
    }
  }
  return h;
}

// From the torque alone, with r_0 held at the true rest point (the tank centre a case gives).
TEST(IdentifyNonlinearEmm, RecoversTheParametersFromTheTorqueWithTheRestPointGiven) {
  NonlinearEmmFitOptions o = options();
  o.start.rest_position = truth().rest_position;
  expect_recovery(fit_nonlinear_emm(training(false), o), "torque, r_0 given");
}

// From torque and force, r_0 fitted too from the tank centre.
TEST(IdentifyNonlinearEmm, RecoversTheRestPointFromTorqueAndForce) {
  NonlinearEmmFitOptions o = options();
  o.fit_rest_position = true;
  expect_recovery(fit_nonlinear_emm(training(true), o), "torque and force, r_0 fitted");
}

// With 2 % white noise on the torques and forces (of each channel's RMS) the errors are random:
// each within 4 Gauss-Newton standard errors (4 sigma: a 6e-5 chance per parameter for a normal
// error, so the 13 parameters pass by chance failure with probability 1e-3).
TEST(IdentifyNonlinearEmm, NoisyFitErrorsWithinFourStandardErrors) {
  std::vector<NonlinearEmmHistory> noisy = training(true);
  std::mt19937 generator(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (NonlinearEmmHistory& h : noisy) {
    for (Eigen::MatrixXd* signal : {&h.torque, &h.force}) {
      const Eigen::RowVectorXd rms =
          (signal->colwise().squaredNorm() / static_cast<double>(signal->rows())).cwiseSqrt();
      for (Eigen::Index k = 0; k < signal->rows(); ++k) {
        for (int a = 0; a < 3; ++a) {
          (*signal)(k, a) += 0.02 * rms(a) * normal(generator);
        }
      }
    }
  }
  NonlinearEmmFitOptions o = options();
  o.fit_rest_position = true;
  const NonlinearEmmFit fit = fit_nonlinear_emm(noisy, o);
  const Eigen::VectorXd z = (fit.parameters.to_vector() - truth().to_vector())
                                .cwiseAbs()
                                .cwiseQuotient(fit.standard_errors);
  std::cout << "nonlinear EMM, 2 % noise: max |error| / standard error " << z.maxCoeff() << "\n";
  EXPECT_TRUE(fit.converged) << fit.ipopt_status;
  EXPECT_LT(z.maxCoeff(), 4.0);
}

TEST(IdentifyNonlinearEmm, ModelFileHasEveryParameter) {
  NonlinearEmmFit fit;
  fit.parameters = truth();
  fit.standard_errors = Eigen::VectorXd::Zero(NonlinearEmmParameters::count);
  std::ostringstream out;
  write_nonlinear_emm_model_file(out, fit, kTotalMass);
  const std::string text = out.str();
  for (const char* key : {"model = \"nonlinear_emm\"", "total_mass = 7.5", "slosh_mass = 0.29999",
                          "natural_frequency = [2, ", "damping_ratio = [", "rest_position = [",
                          "non_rotating_inertia = ["}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << " missing from\n" << text;
  }
}

TEST(IdentifyNonlinearEmm, BadInputIsRejectedWithAMessage) {
  NonlinearEmmHistory h = record(truth(), kTrainA, 1.0, "short");
  h.torque = h.torque.topRows(10);
  EXPECT_THROW(fit_nonlinear_emm({h}, options()), std::invalid_argument);
  NonlinearEmmFitOptions o = options();
  o.maximum_slosh_mass = 8.0; // above the total mass
  EXPECT_THROW(fit_nonlinear_emm({record(truth(), kTrainA, 1.0, "a")}, o), std::invalid_argument);
}

} // namespace
} // namespace sloshkit::identify
