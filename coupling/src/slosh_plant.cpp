// Conversions between total and slosh loads (docs/equations.md, "Frames and equations"):
//   F_s = F + m_l (a_O + w' x r_c0 + w x (w x r_c0)),
//   Gamma_s = M_O + J_l0 w' + w x (J_l0 w) + m_l r_c0 x a_O.
#include "sloshkit/coupling/slosh_plant.hpp"

namespace sloshkit::coupling {

namespace {

struct FrozenReaction {
  Eigen::Vector3d force;  // m_l (a_O + w' x r_c0 + w x (w x r_c0))
  Eigen::Vector3d torque; // J_l0 w' + w x (J_l0 w) + m_l r_c0 x a_O
};

FrozenReaction frozen_reaction(const FrozenLiquid& liquid, const vof::FrameMotion& motion) {
  const Eigen::Vector3d& w = motion.angular_velocity;
  const Eigen::Vector3d& dw = motion.angular_acceleration;
  const Eigen::Vector3d& a = motion.origin_acceleration;
  const Eigen::Vector3d& r = liquid.centre;
  FrozenReaction f;
  f.force = liquid.mass * (a + dw.cross(r) + w.cross(w.cross(r)));
  f.torque = liquid.inertia * dw + w.cross(liquid.inertia * w) + liquid.mass * r.cross(a);
  return f;
}

} // namespace

SloshLoads loads_from_slosh_part(const FrozenLiquid& liquid, const vof::FrameMotion& motion,
                                 const Eigen::Vector3d& slosh_force,
                                 const Eigen::Vector3d& slosh_torque) {
  const FrozenReaction f = frozen_reaction(liquid, motion);
  SloshLoads loads;
  loads.slosh_force = slosh_force;
  loads.slosh_torque = slosh_torque;
  loads.force = slosh_force - f.force;
  loads.moment_about_origin = slosh_torque - f.torque;
  return loads;
}

SloshLoads loads_from_total(const FrozenLiquid& liquid, const vof::FrameMotion& motion,
                            const Eigen::Vector3d& force,
                            const Eigen::Vector3d& moment_about_origin) {
  const FrozenReaction f = frozen_reaction(liquid, motion);
  SloshLoads loads;
  loads.force = force;
  loads.moment_about_origin = moment_about_origin;
  loads.slosh_force = force + f.force;
  loads.slosh_torque = moment_about_origin + f.torque;
  return loads;
}

vof::FrameMotion interpolate(const vof::FrameMotion& a, const vof::FrameMotion& b,
                             double fraction) {
  vof::FrameMotion m;
  m.angular_velocity = a.angular_velocity + fraction * (b.angular_velocity - a.angular_velocity);
  m.angular_acceleration =
      a.angular_acceleration + fraction * (b.angular_acceleration - a.angular_acceleration);
  m.origin_acceleration =
      a.origin_acceleration + fraction * (b.origin_acceleration - a.origin_acceleration);
  m.gravity = a.gravity + fraction * (b.gravity - a.gravity);
  return m;
}

} // namespace sloshkit::coupling
