#pragma once
// Mass-momentum consistent transport of the face momentum for one VOF sweep (internal).
//
// Rudman 1998 (IJNMF 28:357) and Arrufat, Crialesi-Esposito, Fuster, Ling, Malan, Pal, Scardovelli,
// Tryggvason & Zaleski 2021 (JCP 439:110377, "A mass-momentum consistent, Volume-of-Fluid method
// for incompressible flow on staggered grids"): the momentum of each staggered control volume is
// advected in the same split sweep and with the same mass fluxes as the VOF,
//   Phi_f = rho_l F_f + rho_g (Q_f - F_f),   F_f liquid volume flux, Q_f = a_f h^2 u_f dt,
// averaged onto the staggered faces. For face f and sweep direction d:
//   (M u)_f^{s+1} = M_f^s u_f^s - (Phi+ u+ - Phi- u-) + S_f u_f^n,
//   S_f = M_f^{s+1} - M_f^s - (Phi- - Phi+),            u_f^{s+1} = (M u)_f^{s+1} / M_f^{s+1},
// with M^{s+1} from the cells' c after the sweep, so the staggered mass balance is exactly the VOF
// one; S_f carries the split dilation term of Weymouth & Yue (it sums to 0 over the three sweeps
// of a divergence-free field) with the step-start velocity u^n, so the total momentum is conserved.
// u+- are van Leer limited upwind values; a uniform velocity stays exactly uniform across any
// density jump, which is what keeps rho_l / rho_g = 830 stable.
// Momentum carried into wall faces' half cells (no velocity unknown) is handed to the wall and
// returned as a force, so the discrete momentum balance closes exactly.

#include "mac_geometry.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sloshkit::vof::detail {

struct WallExchange {
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();         ///< kg m/s given to the walls
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero(); ///< about O, kg m^2/s
};

/// One sweep along `sweep_direction`. `mass_flux` holds Phi on the faces normal to the sweep
/// direction (kg, + along +d); `mass_before`/`mass_after` the face masses before and after the
/// sweep; `velocity` is updated in place, `scratch` is work space.
WallExchange transport_momentum_sweep(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                                      int sweep_direction, const std::vector<double>& mass_flux,
                                      const FaceArray& mass_before, const FaceArray& mass_after,
                                      const FaceArray& velocity_step_start, FaceArray& velocity,
                                      FaceArray& scratch);

} // namespace sloshkit::vof::detail
