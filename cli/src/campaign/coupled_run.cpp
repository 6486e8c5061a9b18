// The coupled free run (coupled_run.hpp): the trapezoidal rate step solved by Newton's method.
#include "campaign/coupled_run.hpp"

#include "campaign/number_text.hpp"

#include <algorithm>
#include <cmath>

namespace sloshkit::cli::campaign {
namespace id = sloshkit::identify;

namespace {

// Newton on the step's Omega': a model linear in Omega' converges in one iteration (the
// finite-difference Jacobian is exact up to rounding), the rate products of a NARX in two or three.
constexpr int kNewtonIterations = 20;
// Residual tolerance and difference step, relative to the measured peak |Omega'|.
constexpr double kNewtonTolerance = 1e-10;
constexpr double kDifferenceStep = 1e-7;

Eigen::MatrixXd three_columns(const id::Dataset& data, const std::string& stem) {
  return id::select_columns(data, {stem + "_x", stem + "_y", stem + "_z"}).values;
}

double rms(const Eigen::VectorXd& v) {
  return std::sqrt(v.squaredNorm() / static_cast<double>(v.size()));
}

} // namespace

CoupledRun run_coupled(SloshStepper& model, const ManoeuvreHistory& history,
                       const Eigen::Matrix3d& inertia, const Eigen::Vector3d& disturbance_torque) {
  const id::Dataset& data = history.data;
  const Eigen::VectorXd time = data.column("time");
  const Eigen::MatrixXd measured = three_columns(data, "omega");
  const Eigen::MatrixXd measured_derivative = three_columns(data, "omega_dot");
  const Eigen::MatrixXd wheel_torque = three_columns(data, "gamma_rw");
  const Eigen::MatrixXd wheel_momentum = three_columns(data, "h_w");
  const Eigen::Index n = time.size();
  const double dt = (time(n - 1) - time(0)) / static_cast<double>(n - 1);
  const Eigen::LDLT<Eigen::Matrix3d> inertia_solver(inertia);
  // Omega' of the rotational equation at sample k for the rate w and slosh torque Gamma_s there.
  const auto rigid_body = [&](Eigen::Index k, const Eigen::Vector3d& w,
                              const Eigen::Vector3d& slosh_torque) -> Eigen::Vector3d {
    const Eigen::Vector3d h_w = wheel_momentum.row(k).transpose();
    return inertia_solver.solve(Eigen::Vector3d(wheel_torque.row(k).transpose()) + slosh_torque +
                                disturbance_torque - w.cross(inertia * w + h_w));
  };

  CoupledRun run;
  run.manoeuvre = history.manoeuvre.name;
  run.axes = excited_axes(history.manoeuvre);
  run.rate_bound = kRateBoundFactor * measured.rowwise().norm().maxCoeff();
  const double scale = std::max(measured_derivative.cwiseAbs().maxCoeff(), 1e-12);
  Eigen::MatrixXd rate = Eigen::MatrixXd::Zero(n, 3);
  Eigen::MatrixXd rate_derivative = Eigen::MatrixXd::Zero(n, 3);
  Eigen::MatrixXd slosh_torque = Eigen::MatrixXd::Zero(n, 3);
  rate.row(0) = measured.row(0);
  slosh_torque.row(0) = model.start(measured.row(0), measured_derivative.row(0)).transpose();
  rate_derivative.row(0) =
      rigid_body(0, rate.row(0).transpose(), slosh_torque.row(0).transpose()).transpose();

  const int b = model.block();
  Eigen::Index accepted = 0; // the last sample of the accepted steps
  Eigen::Index last = 0;     // the last sample within the bound
  Eigen::MatrixXd step_rate(b, 3);
  Eigen::MatrixXd step_torque(b, 3);
  // The residual of the step's rotational equations for the block's Omega' (b x 3), row by row.
  const auto residual = [&](const Eigen::MatrixXd& derivative) {
    Eigen::RowVector3d w = rate.row(accepted);
    Eigen::RowVector3d w_dot = rate_derivative.row(accepted);
    for (int j = 0; j < b; ++j) {
      w += 0.5 * dt * (w_dot + derivative.row(j));
      w_dot = derivative.row(j);
      step_rate.row(j) = w;
    }
    step_torque = model.trial(step_rate, derivative);
    Eigen::VectorXd r(3 * b);
    for (int j = 0; j < b; ++j) {
      r.segment<3>(3 * j) =
          derivative.row(j).transpose() - rigid_body(accepted + 1 + j, step_rate.row(j).transpose(),
                                                     step_torque.row(j).transpose());
    }
    return r;
  };
  const auto diverge = [&](Eigen::Index k, const std::string& why) {
    run.bounded = false;
    run.divergence_time = time(k);
    run.divergence = why;
  };
  while (run.bounded && accepted + b < n) {
    Eigen::MatrixXd derivative = rate_derivative.row(accepted).replicate(b, 1);
    bool converged = false;
    for (int iteration = 0; iteration < kNewtonIterations; ++iteration) {
      const Eigen::VectorXd r = residual(derivative);
      if (!r.allFinite()) {
        break;
      }
      if (r.cwiseAbs().maxCoeff() <= kNewtonTolerance * scale) {
        converged = true; // the model's last trial is that of `derivative`
        break;
      }
      Eigen::MatrixXd jacobian(3 * b, 3 * b);
      const double h = kDifferenceStep * scale;
      for (int c = 0; c < 3 * b; ++c) {
        Eigen::MatrixXd shifted = derivative;
        shifted(c / 3, c % 3) += h;
        jacobian.col(c) = (residual(shifted) - r) / h;
      }
      const Eigen::VectorXd delta = jacobian.partialPivLu().solve(-r);
      for (int c = 0; c < 3 * b; ++c) {
        derivative(c / 3, c % 3) += delta(c);
      }
    }
    if (!converged) {
      diverge(accepted + 1, "the coupled step has no finite solution (Newton did not converge)");
      break;
    }
    model.accept();
    for (int j = 0; j < b && run.bounded; ++j) {
      const Eigen::Index k = accepted + 1 + j;
      const double magnitude = step_rate.row(j).norm();
      if (!(magnitude <= run.rate_bound)) {
        diverge(k, "|Omega| = " + number_text(magnitude, 3) + " rad/s exceeds " +
                       number_text(run.rate_bound, 3) + " rad/s, " +
                       number_text(kRateBoundFactor, 2) + " x the measured peak");
        break;
      }
      rate.row(k) = step_rate.row(j);
      rate_derivative.row(k) = derivative.row(j);
      slosh_torque.row(k) = step_torque.row(j);
      last = k;
    }
    accepted += b;
  }
  const Eigen::Index samples = last + 1;
  run.time = time.head(samples);
  run.rate = rate.topRows(samples);
  run.slosh_torque = slosh_torque.topRows(samples);
  for (const std::string& axis : run.axes) {
    const int a = axis == "x" ? 0 : axis == "y" ? 1 : 2;
    const Eigen::VectorXd reference = measured.col(a).head(samples);
    run.rate_nrmse.push_back(rms(run.rate.col(a) - reference) / rms(reference));
  }
  return run;
}

} // namespace sloshkit::cli::campaign
