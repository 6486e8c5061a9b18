#pragma once
// The three-axis nonlinear EMM as a slosh plant (the model `slosh campaign` and identify's
// fit_nonlinear_emm fit; equations in docs/identify.md): a slosh mass m_s at r = r_0 + q, free in
// three dimensions, held by springs and dampers along the body axes (k_i = m_s w_i^2,
// c_i = 2 m_s zeta_i w_i), and a massless inertia D (diagonal, body axes) that does not turn with
// the tank. In the body frame (w, w', a_O, g from vof::FrameMotion):
//   q'' = -K q - C q' - (a_O + w' x r + w x (w x r) + 2 w x q' - g)
// The tank feels the spring and damper reaction F = m_s (K q + C q') at r, M_O = r x F, and nothing
// from D. The frozen liquid is the mass at rest at r_0 with its point inertia plus D, so the slosh
// loads (slosh_plant.hpp) are F_s = F + m_s (a_O + w' x r_0 + w x (w x r_0)) and
// Gamma_s = r x F + m_s r_0 x (a_O + w' x r_0 + w x (w x r_0)) + D w' + w x (D w). The rest of
// the liquid is rigid (the loop adds it to the dry body). RK4 sub-steps with w h <= 0.01.
#include "sloshkit/coupling/slosh_plant.hpp"

#include <Eigen/Core>

namespace sloshkit::coupling {

struct NonlinearEmmParams {
  double slosh_mass = 0.0;                                        ///< m_s, kg
  Eigen::Vector3d natural_frequency = Eigen::Vector3d::Ones();    ///< w_x, w_y, w_z, rad/s
  Eigen::Vector3d damping_ratio = Eigen::Vector3d::Zero();        ///< zeta_x, zeta_y, zeta_z
  Eigen::Vector3d rest_position = Eigen::Vector3d::Zero();        ///< r_0, m from O, body frame
  Eigen::Vector3d non_rotating_inertia = Eigen::Vector3d::Zero(); ///< D_x, D_y, D_z, kg m^2
};

class NonlinearEmmPlant final : public SloshPlant {
 public:
  /// Throws std::invalid_argument for m_s <= 0, w_i <= 0, zeta_i < 0 or D_i < 0.
  explicit NonlinearEmmPlant(const NonlinearEmmParams& params);

  std::string name() const override { return "nonlinear_emm"; }
  FrozenLiquid frozen_liquid() const override;
  SloshLoads start(const vof::FrameMotion& motion) override;
  SloshLoads trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                        double dt) override;
  void accept() override;
  LiquidDiagnostics diagnostics() const override;
  void write_state(std::ostream& out) const override;
  void read_state(std::istream& in) override;

  /// Displacement q of the accepted state, m, in B.
  Eigen::Vector3d displacement() const { return state_.head<3>(); }

 private:
  using State = Eigen::Matrix<double, 6, 1>; // (q, q')
  State rate(const State& s, const vof::FrameMotion& m) const;
  SloshLoads loads(const State& s, const vof::FrameMotion& m) const;

  NonlinearEmmParams params_;
  Eigen::Vector3d stiffness_; // K_i = w_i^2
  Eigen::Vector3d damping_;   // C_i = 2 zeta_i w_i
  State state_ = State::Zero();
  State trial_ = State::Zero();
  vof::FrameMotion motion_{};
  vof::FrameMotion trial_motion_{};
};

} // namespace sloshkit::coupling
