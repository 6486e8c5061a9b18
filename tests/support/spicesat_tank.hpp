#pragma once
// The SPICEsat tank of the tests: a horizontal cylinder along body x, inside diameter 90 mm,
// straight length 129.5 mm, ASME flanged-and-dished heads (the default TankSpec heads), centred
// 0.15 m off the body origin along y as on the spacecraft.

#include "sloshkit/mesher/tank.hpp"

#include <Eigen/Core>

namespace sloshkit::test_support {

inline mesher::Tank spicesat_tank() {
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.1295;
  spec.axis = mesher::TankAxis::x;
  spec.centre = Eigen::Vector3d(0.0, 0.15, 0.0);
  return mesher::Tank(spec);
}

} // namespace sloshkit::test_support
