// Synthetic slosh histories for the EMM tests: a bang-stop-bang reaction-wheel command through the
// wheel filter H(s) = (1.2 s + 0.76)/(s^2 + 2.4 s + 0.76), the single-axis body I Omega' = Gamma_rw
// + Gamma_s and either the four-coefficient EMM Gamma_s'' = -A Omega - B Omega' - C Gamma_s' -
// K Gamma_s or a physical spring-mass (below), integrated by RK4 with 20 substeps per sample
// (switches on sample times, so the data are exact to about 1e-12 and the fit's own
// discretisation is what is tested). The integrator is the test's own, not the library's
// collocation simulator (identify::simulate_emm), so a fit cannot agree with it by construction.
#pragma once

#include "sloshkit/identify/emm_fit.hpp"

#include <Eigen/Dense>

#include <random>
#include <string>

namespace sloshkit::identify::test {

struct BangStopBang {
  double torque = 0.004;  // N m
  double duration = 10.0; // s
  double dwell = 30.0;    // s
  double command(double t) const {
    if (t < duration) {
      return torque;
    }
    if (t < duration + dwell) {
      return 0.0;
    }
    if (t < 2.0 * duration + dwell) {
      return -torque;
    }
    return 0.0;
  }
};

struct EmmTruth {
  double a = 0.02, b = 0.05, c = 0.1885, k = 3.553;
  double inertia = 0.058; // kg m^2
};

// The slosh plants the histories are integrated with: two states s of the slosh, their
// derivative given Omega and Omega', the slosh torque, and Omega' from the wheel torque (the body
// I Omega' = Gamma_rw + Gamma_s, solved for Omega' where Gamma_s depends on it).
struct FourCoefficientSlosh {
  EmmTruth truth;
  double rate_derivative(double wheel, const Eigen::Vector2d& s) const {
    return (wheel + s(0)) / truth.inertia;
  }
  Eigen::Vector2d derivative(const Eigen::Vector2d& s, double omega, double omega_dot) const {
    return {s(1), -truth.a * omega - truth.b * omega_dot - truth.c * s(1) - truth.k * s(0)};
  }
  double torque(const Eigen::Vector2d& s, double omega_dot) const {
    (void)omega_dot;
    return s(0);
  }
};

// A point mass m on a spring and damper (natural frequency w, damping ratio zeta) that moves
// tangentially at lever arm L from the rotation axis, in its own physical variables (x, x'),
// not the identification's z = m L x: m (x'' + L Omega') = -m w^2 x - 2 m zeta w x', and the
// mass pushes on the body with Gamma_s = -m L x''. So the body reads
// (I - m L^2) Omega' = Gamma_rw + m L (w^2 x + 2 zeta w x').
struct PhysicalSpringMassSlosh {
  double mass = 0.178;      // m, kg
  double lever_arm = 0.15;  // L, m
  double frequency = 1.885; // w, rad/s
  double damping = 0.05;    // zeta
  double inertia = 0.058;   // I, kg m^2
  double acceleration(const Eigen::Vector2d& s, double omega_dot) const {
    return -lever_arm * omega_dot - frequency * frequency * s(0) - 2.0 * damping * frequency * s(1);
  }
  double rate_derivative(double wheel, const Eigen::Vector2d& s) const {
    return (wheel +
            mass * lever_arm * (frequency * frequency * s(0) + 2.0 * damping * frequency * s(1))) /
           (inertia - mass * lever_arm * lever_arm);
  }
  Eigen::Vector2d derivative(const Eigen::Vector2d& s, double omega, double omega_dot) const {
    (void)omega;
    return {s(1), acceleration(s, omega_dot)};
  }
  double torque(const Eigen::Vector2d& s, double omega_dot) const {
    return -mass * lever_arm * acceleration(s, omega_dot);
  }
};

// Returns time, Omega, Omega', Gamma_s of `slosh` driven through the wheel filter by `manoeuvre`;
// relative noise (times the RMS of Gamma_s) is added to Gamma_s.
template <class Slosh>
EmmHistory integrate_history(const std::string& name, const BangStopBang& manoeuvre,
                             const Slosh& slosh, double record, double dt, double relative_noise,
                             unsigned seed) {
  using State = Eigen::Matrix<double, 5, 1>; // wheel filter q, q', Omega, slosh s(0), s(1)
  auto rate_derivative = [&](const State& s) {
    const double wheel = 1.2 * s(1) + 0.76 * s(0);
    return slosh.rate_derivative(wheel, s.tail<2>());
  };
  auto rhs = [&](const State& s, double command) {
    State d;
    d(0) = s(1);
    d(1) = command - 2.4 * s(1) - 0.76 * s(0);
    const double omega_dot = rate_derivative(s);
    d(2) = omega_dot;
    d.tail<2>() = slosh.derivative(s.tail<2>(), s(2), omega_dot);
    return d;
  };
  const auto samples = static_cast<Eigen::Index>(std::llround(record / dt)) + 1;
  EmmHistory h;
  h.name = name;
  h.time.resize(samples);
  h.rate.resize(samples);
  h.rate_derivative.resize(samples);
  h.torque.resize(samples);
  State s = State::Zero();
  const int substeps = 20;
  const double step = dt / substeps;
  for (Eigen::Index i = 0; i < samples; ++i) {
    const double t = dt * static_cast<double>(i);
    h.time(i) = t;
    h.rate(i) = s(2);
    // Omega' at the sample: the wheel torque is continuous (H(s) has relative degree 1), so it
    // does not depend on which side of a switch the sample is taken.
    h.rate_derivative(i) = rate_derivative(s);
    h.torque(i) = slosh.torque(s.tail<2>(), h.rate_derivative(i));
    for (int j = 0; j < substeps; ++j) {
      const double tj = t + step * j;
      const double command = manoeuvre.command(tj + 0.5 * step); // constant over the substep
      const State k1 = rhs(s, command);
      const State k2 = rhs(s + 0.5 * step * k1, command);
      const State k3 = rhs(s + 0.5 * step * k2, command);
      const State k4 = rhs(s + step * k3, command);
      s += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  if (relative_noise > 0.0) {
    const double rms = h.torque.norm() / std::sqrt(static_cast<double>(samples));
    std::mt19937_64 generator(seed);
    std::normal_distribution<double> normal(0.0, relative_noise * rms);
    for (Eigen::Index i = 0; i < samples; ++i) {
      h.torque(i) += normal(generator);
    }
  }
  return h;
}

// The four-coefficient EMM's history (integrate_history with FourCoefficientSlosh).
inline EmmHistory make_emm_history(const std::string& name, const BangStopBang& manoeuvre,
                                   const EmmTruth& truth, double record, double dt,
                                   double relative_noise, unsigned seed) {
  return integrate_history(name, manoeuvre, FourCoefficientSlosh{truth}, record, dt, relative_noise,
                           seed);
}

} // namespace sloshkit::identify::test
