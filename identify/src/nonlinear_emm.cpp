// The three-axis nonlinear EMM (equations in nonlinear_emm.hpp): its parameter vector and its
// simulation from rest, RK4 with one step per sample and the inputs linear between samples.
#include "sloshkit/identify/nonlinear_emm.hpp"

#include <stdexcept>
#include <string>

namespace sloshkit::identify {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct FrameInputs {
  Eigen::Vector3d rate;
  Eigen::Vector3d rate_derivative;
};

// The model's coefficients in the form the right-hand side uses.
struct Coefficients {
  explicit Coefficients(const NonlinearEmmParameters& p, double total_mass)
      : stiffness(p.natural_frequency.cwiseProduct(p.natural_frequency)),
        damping(2.0 * p.damping_ratio.cwiseProduct(p.natural_frequency)),
        reduced(1.0 - p.slosh_mass / total_mass), parameters(p) {}
  Eigen::Vector3d stiffness; // K_i = w_i^2
  Eigen::Vector3d damping;   // C_i = 2 zeta_i w_i
  double reduced;            // 1 - m_s / M
  NonlinearEmmParameters parameters;

  // The spring and damper force on the mass per unit slosh mass, -(K q + C q').
  Eigen::Vector3d spring(const Vector6d& s) const {
    return -(stiffness.cwiseProduct(s.head<3>()) + damping.cwiseProduct(s.tail<3>()));
  }
  // a_rel: the mass's acceleration relative to that of its frozen rest point.
  Eigen::Vector3d relative_acceleration(const Vector6d& s, const FrameInputs& u) const {
    const Eigen::Vector3d& r0 = parameters.rest_position;
    const Eigen::Vector3d& w = u.rate;
    return (spring(s) - u.rate_derivative.cross(r0) - w.cross(w.cross(r0))) / reduced;
  }
  Vector6d rate(const Vector6d& s, const FrameInputs& u) const {
    const Eigen::Vector3d q = s.head<3>();
    const Eigen::Vector3d v = s.tail<3>();
    const Eigen::Vector3d& w = u.rate;
    Vector6d d;
    d.head<3>() = v;
    d.tail<3>() = relative_acceleration(s, u) - u.rate_derivative.cross(q) - w.cross(w.cross(q)) -
                  2.0 * w.cross(v);
    return d;
  }
};

void check_history(const NonlinearEmmHistory& h) {
  const Eigen::Index n = h.time.size();
  const std::string name = "nonlinear EMM: history '" + h.name + "'";
  if (h.rate.rows() != n || h.rate.cols() != 3 || h.rate_derivative.rows() != n ||
      h.rate_derivative.cols() != 3) {
    throw std::invalid_argument(name + ": the rate and its derivative must have " +
                                std::to_string(n) + " rows (the samples) of 3 columns (x, y, z)");
  }
  if (n < 2) {
    throw std::invalid_argument(name + " has " + std::to_string(n) +
                                " samples; a simulation needs at least 2");
  }
  if (!h.time.allFinite() || !h.rate.allFinite() || !h.rate_derivative.allFinite()) {
    throw std::invalid_argument(name + " contains NaN or infinite values; repair the samples");
  }
  for (Eigen::Index k = 1; k < n; ++k) {
    if (!(h.time(k) > h.time(k - 1))) {
      throw std::invalid_argument(name + ": time must increase (sample " + std::to_string(k) + ")");
    }
  }
}

} // namespace

Eigen::VectorXd NonlinearEmmParameters::to_vector() const {
  Eigen::VectorXd v(count);
  v << slosh_mass, natural_frequency, damping_ratio, rest_position, non_rotating_inertia;
  return v;
}

NonlinearEmmParameters NonlinearEmmParameters::from_vector(const Eigen::VectorXd& v) {
  if (v.size() != count) {
    throw std::invalid_argument("nonlinear EMM: expected " + std::to_string(count) +
                                " parameters, got " + std::to_string(v.size()));
  }
  NonlinearEmmParameters p;
  p.slosh_mass = v(0);
  p.natural_frequency = v.segment<3>(1);
  p.damping_ratio = v.segment<3>(4);
  p.rest_position = v.segment<3>(7);
  p.non_rotating_inertia = v.segment<3>(10);
  return p;
}

const std::vector<std::string>& NonlinearEmmParameters::names() {
  static const std::vector<std::string> names{"slosh_mass",
                                              "natural_frequency_x",
                                              "natural_frequency_y",
                                              "natural_frequency_z",
                                              "damping_ratio_x",
                                              "damping_ratio_y",
                                              "damping_ratio_z",
                                              "rest_position_x",
                                              "rest_position_y",
                                              "rest_position_z",
                                              "non_rotating_inertia_x",
                                              "non_rotating_inertia_y",
                                              "non_rotating_inertia_z"};
  return names;
}

NonlinearEmmResponse simulate_nonlinear_emm(const NonlinearEmmParameters& parameters,
                                            double total_mass, const NonlinearEmmHistory& history,
                                            const Vector6d& initial_state) {
  check_history(history);
  if (!(parameters.slosh_mass > 0.0) || !(total_mass > parameters.slosh_mass)) {
    throw std::invalid_argument("nonlinear EMM: needs 0 < slosh mass < total mass, got m_s = " +
                                std::to_string(parameters.slosh_mass) +
                                " kg, M = " + std::to_string(total_mass) + " kg");
  }
  const Coefficients model(parameters, total_mass);
  const Eigen::Index n = history.time.size();
  const auto inputs = [&](Eigen::Index k) {
    return FrameInputs{history.rate.row(k).transpose(), history.rate_derivative.row(k).transpose()};
  };
  NonlinearEmmResponse out;
  out.slosh_torque.resize(n, 3);
  out.slosh_force.resize(n, 3);
  out.displacement.resize(n, 3);
  const Eigen::Vector3d& r0 = parameters.rest_position;
  const Eigen::Vector3d& d = parameters.non_rotating_inertia;
  const auto record = [&](Eigen::Index k, const Vector6d& s, const FrameInputs& u) {
    const Eigen::Vector3d force = -parameters.slosh_mass * model.relative_acceleration(s, u);
    const Eigen::Vector3d q = s.head<3>();
    const Eigen::Vector3d reaction = -parameters.slosh_mass * model.spring(s);
    const Eigen::Vector3d& w = u.rate;
    out.slosh_force.row(k) = force.transpose();
    out.slosh_torque.row(k) = (r0.cross(force) + q.cross(reaction) +
                               d.cwiseProduct(u.rate_derivative) + w.cross(d.cwiseProduct(w)))
                                  .transpose();
    out.displacement.row(k) = q.transpose();
  };
  Vector6d s = initial_state;
  FrameInputs u0 = inputs(0);
  record(0, s, u0);
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double h = history.time(k + 1) - history.time(k);
    const FrameInputs u1 = inputs(k + 1);
    const FrameInputs um{0.5 * (u0.rate + u1.rate),
                         0.5 * (u0.rate_derivative + u1.rate_derivative)};
    const Vector6d k1 = model.rate(s, u0);
    const Vector6d k2 = model.rate(s + 0.5 * h * k1, um);
    const Vector6d k3 = model.rate(s + 0.5 * h * k2, um);
    const Vector6d k4 = model.rate(s + h * k3, u1);
    s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    record(k + 1, s, u1);
    u0 = u1;
  }
  out.final_state = s;
  return out;
}

} // namespace sloshkit::identify
