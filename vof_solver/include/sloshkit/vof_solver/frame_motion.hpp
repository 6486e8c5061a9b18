#pragma once
// Motion of the body frame B in which the fluid is solved (docs/equations.md, "Frames and
// equations").

#include <Eigen/Core>

namespace sloshkit::vof {

/// Kinematics of the body frame at one instant, all expressed in B, SI units.
/// The fluid feels -[a_O + w' x r + w x (w x r) + 2 w x u] + g, r measured from the origin O.
struct FrameMotion {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();     ///< w, rad/s
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero(); ///< w', rad/s^2
  Eigen::Vector3d origin_acceleration = Eigen::Vector3d::Zero();  ///< a_O, m/s^2 (inertial, in B)
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();              ///< g, m/s^2
};

} // namespace sloshkit::vof
