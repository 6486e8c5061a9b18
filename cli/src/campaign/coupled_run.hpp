#pragma once
// The coupled (feedback) free run of a fitted slosh model: the model in place of the CFD plant,
// its torque acting on the rigid spacecraft whose rate it is driven by. The body rate is
// integrated from the history's initial rate with the rotational equation the CFD loop integrates
// (docs/rigid_body.md, eq. 3 with c = 0: O the wet centre of mass, no dry-CoM offset),
//   I_sat Omega' + Omega x (I_sat Omega + h_w) = Gamma_rw + Gamma_s + Gamma_d,
// I_sat with the liquid frozen at rest inside it, the wheel torque Gamma_rw and wheel momentum h_w
// taken from the history (gamma_rw_*, h_w_*: the wheels do not depend on the rate in open loop),
// Gamma_d the base case's constant disturbance, and Gamma_s the model's, computed from the
// simulated rates. The rate advances by the trapezoidal rule over each sample step,
//   Omega_k+1 = Omega_k + dt/2 (Omega'_k + Omega'_k+1),
// implicit in Omega'_k+1 (the models answer Omega' within the step, e.g. a spring-mass M Omega'),
// solved by Newton's method with a finite-difference Jacobian: the monolithic step the CFD loop's
// sub-iterations converge to. The model starts at rest at the first sample, as in its free run.
//
// The run diverges when the rate leaves the bound kRateBoundFactor x the measured peak |Omega|, or
// a step has no finite solution. The bound: the liquid can take from the structure at most the
// angular momentum it can hold, below I_sat |Omega| for a liquid inside I_sat, so a physical slosh
// torque changes the rate by less than its own size; ten times the measured peak is far beyond
// any physical coupled response and reached within seconds by an exponentially growing one.

#include "campaign/model_scores.hpp"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace sloshkit::cli::campaign {

constexpr double kRateBoundFactor = 10.0;

/// A fitted model advanced a block of samples at a time with the body rates it is given.
class SloshStepper {
 public:
  virtual ~SloshStepper() = default;
  /// Samples per step (the EMMs' Hermite-Simpson scheme advances two samples at a time).
  virtual int block() const { return 1; }
  /// Puts the model at rest at the first sample with the rates there (1 x 3 each) and returns its
  /// Gamma_s there (that of its free run from rest).
  virtual Eigen::Vector3d start(const Eigen::RowVector3d& rate,
                                const Eigen::RowVector3d& rate_derivative) = 0;
  /// Gamma_s about x, y, z (block() x 3) at the next block() samples for the rates Omega and
  /// Omega' there (block() x 3 each), from the accepted state; may be called again before accept.
  virtual Eigen::MatrixXd trial(const Eigen::MatrixXd& rate,
                                const Eigen::MatrixXd& rate_derivative) = 0;
  /// The last trial becomes the state.
  virtual void accept() = 0;
};

/// Gamma_s = 0: the rigid spacecraft alone, the reference a slosh model's coupled run is read
/// against.
class NoSlosh final : public SloshStepper {
 public:
  Eigen::Vector3d start(const Eigen::RowVector3d&, const Eigen::RowVector3d&) override {
    return Eigen::Vector3d::Zero();
  }
  Eigen::MatrixXd trial(const Eigen::MatrixXd& rate, const Eigen::MatrixXd&) override {
    return Eigen::MatrixXd::Zero(rate.rows(), 3);
  }
  void accept() override {}
};

/// Runs `model` coupled to the rigid spacecraft of inertia I_sat (`inertia`, about O, kg m^2) and
/// constant disturbance torque on the history's wheel torques; scores the rate of every axis the
/// manoeuvre excites against the measured one.
CoupledRun run_coupled(SloshStepper& model, const ManoeuvreHistory& history,
                       const Eigen::Matrix3d& inertia, const Eigen::Vector3d& disturbance_torque);

} // namespace sloshkit::cli::campaign
