#pragma once
// The polynomial NARX model that `slosh campaign` fits (identify/narx.hpp) as the slosh plant of
// `slosh run` (plant.kind = "narx"): Gamma_s about the body axes, one sample per coupling step,
//   y_k = f(y_k-1, ..., y_k-n_y, u_k, ..., u_k-n_u+1),
// y the model's outputs among gamma_s_x, gamma_s_y, gamma_s_z (an axis it lacks has no slosh) and
// u its inputs among omega_x/y/z [rad/s] and omega_dot_x/y/z [rad/s^2], the body rate and its
// derivative, evaluated by identify's one-step predictor NarxModel::predict. The model gives a
// torque only: F_s = 0, and the frozen liquid is the case's (the CFD runs the model was fitted
// on measure Gamma_s against it, slosh_plant.hpp).
//
// Causality. The loads at t_k = t_0 + k dt use only the motion the loop hands the plant for t_k
// (the `end` of the step) and the accepted past: u_k is (w, w') of `end`. The loop computes that
// w' from the rigid body at t_k with the slosh torque at t_k predicted (extrapolated from the
// accepted loads of t_k-1 and t_k-2 on the first pass, the previous pass's result on a
// sub-iteration; coupled_simulation.hpp), so the model's direct term b w'_k is evaluated on a
// known value instead of being solved with the body equation. That keeps the step explicit: the
// error it leaves is the predictor's times the direct feedthrough |d y_k / d w'_k| / I_sat, and the
// sub-iterations contract to the monolithic step while that ratio is below 1 (for the 6 mm SPICEsat
// fit, 1.5e-4 N m s^2 linear plus 0.022 N m s^3 x w_x on Gamma_s,z: 0.19 at w_x = 0.5 rad/s with
// I_sat = 0.058 kg m^2), so the partitioning adds no instability of its own. Whether the coupled
// model is stable is the model's property, which a free-run fit on prescribed inputs never tests.
// Start: the history before t_0 is rest (the zero samples of NarxModel::simulate), so the loads at
// t_0 are f(0, ..., 0, u_0, 0, ...).

#include "sloshkit/coupling/slosh_plant.hpp"
#include "sloshkit/identify/narx.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sloshkit::cli {

class NarxPlant final : public coupling::SloshPlant {
 public:
  /// Throws std::invalid_argument for an output or input name the plant cannot supply (each at
  /// most once), an unstable recursion or a sample step that is not > 0.
  NarxPlant(identify::NarxModel model, double sample_step, const coupling::FrozenLiquid& liquid);

  std::string name() const override { return "narx"; }
  coupling::FrozenLiquid frozen_liquid() const override { return liquid_; }
  coupling::SloshLoads start(const vof::FrameMotion& motion) override;
  /// Throws std::invalid_argument unless dt is the model's sample step (1e-9 relative).
  coupling::SloshLoads trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                                  double dt) override;
  void accept() override;
  coupling::LiquidDiagnostics diagnostics() const override;
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;

  double sample_step() const { return sample_step_; }

 private:
  /// The sample u of the model's inputs from a frame motion.
  Eigen::RowVectorXd inputs_of(const vof::FrameMotion& motion) const;
  /// Gamma_s, N m in B, from one output sample.
  Eigen::Vector3d torque_of(const Eigen::RowVectorXd& outputs) const;
  /// The samples up to the latest, k (zero before the start).
  struct Window {
    Eigen::MatrixXd outputs; ///< output_lags x outputs, row i holding y_k-i
    Eigen::MatrixXd inputs;  ///< input_lags x inputs, row i holding u_k-i
  };
  /// The window one sample on: y_k+1 predicted from `past` and u_k+1 of `motion`, shifted in.
  Window advanced(const Window& past, const vof::FrameMotion& motion) const;

  identify::NarxModel model_;
  double sample_step_;
  coupling::FrozenLiquid liquid_;
  std::vector<int> output_axes_;   ///< body axis of each output
  std::vector<int> input_sources_; ///< per input: 0-2 omega_x..z, 3-5 omega_dot_x..z
  Window rest_;                    ///< all zero: the history before the start
  Window accepted_;
  Window trial_;
};

} // namespace sloshkit::cli
