// Validation of the wall pressure pads (vof_solver/pad_pressures.hpp):
// the SPICEsat tank, full of water, starts at rest in zero g (the tare); then a translational
// acceleration a_O is switched on. The liquid stays at rest as a rigid body and the pressure is
// hydrostatic, p(x) = p_0 - rho a_O . x, so each pad relative to its tare, less the mean over the
// pads, must read
//   p_i - mean_j p_j = -rho a_O . (x_i - mean_j x_j).
// Two checks: at the pad's sampled wall centroid (tests the wall extrapolation and the area
// weighting, to round-off of the pressure solve) and at the pad centre on the exact surface (tests
// the placement, to the grid: the sampled centroid lies within the pad patch, half-diagonal
// size / sqrt(2), or within about one cell of the centre for a pad that falls between wall
// centroids, so the tolerance is rho |a_O| (size / sqrt(2) + h)).
#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include "support/spicesat_tank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

using test_support::spicesat_tank;

TEST(PadPressures, LayoutLiesOnTheExactSurface) {
  const mesher::Tank tank = spicesat_tank();
  const std::vector<PadPatch> pads = make_pad_layout(tank, PadLayout{});
  ASSERT_EQ(pads.size(), 8U * 16U);
  double worst = 0.0;
  double worst_round_trip = 0.0;
  for (const PadPatch& pad : pads) {
    const Eigen::Vector3d x = surface_position(tank, pad.centre);
    worst = std::max(worst, std::abs(tank.signed_distance(x)));
    const SurfacePoint back = surface_coordinates(tank, x);
    EXPECT_EQ(back.part, pad.centre.part) << pad.name;
    worst_round_trip = std::max(worst_round_trip, (surface_position(tank, back) - x).norm());
  }
  std::printf("pad centres: measured max |signed distance to the wall| %.3e m, max "
              "round trip through the surface coordinates %.3e m (tolerance 1e-12 m each)\n",
              worst, worst_round_trip);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_round_trip, 1e-12);
  // The SPICEsat head's meridian is 46.4 mm long; a 10 mm pitch cap strip (80 mm) does not fit.
  PadLayout too_long;
  too_long.cap_pitch = 0.01;
  EXPECT_THROW(make_pad_layout(tank, too_long), std::invalid_argument);
  PadLayout off_cylinder;
  off_cylinder.wall_axial_start = -0.07;
  EXPECT_THROW(make_pad_layout(tank, off_cylinder), std::invalid_argument);
}

TEST(PadPressures, HydrostaticUnderSwitchedOnAcceleration) {
  const mesher::Tank tank = spicesat_tank();
  const double h = 0.004;
  mesher::CutCellGrid grid = mesher::build_cut_cell_grid(tank, h);
  mesher::close_small_cells(grid, 1e-3);
  const PadSampler pads(grid, tank, make_pad_layout(tank, PadLayout{}));
  Fluids fluids; // water and air at 20 C
  SolverOptions options;
  options.poisson.method = PoissonMethod::cholmod_direct;
  FlowSolver solver(grid, fluids, options);
  FluidState state = solver.make_state(std::vector<double>(grid.cell_count(), 1.0));

  const FrameMotion rest{};
  solver.step(state, rest, 1e-4);
  const std::vector<double> tare = pads.mean_pressures(state, fluids, rest);
  FrameMotion accelerated;
  accelerated.origin_acceleration = Eigen::Vector3d(2.0, -5.0, 3.0); // m/s^2
  solver.step(state, accelerated, 1e-4);
  const std::vector<double> now = pads.mean_pressures(state, fluids, accelerated);

  const std::size_t n = now.size();
  double mean_reading = 0.0;
  Eigen::Vector3d mean_centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_centre = Eigen::Vector3d::Zero();
  int nearest = 0;
  for (std::size_t p = 0; p < n; ++p) {
    mean_reading += (now[p] - tare[p]) / static_cast<double>(n);
    mean_centroid += pads.footprints()[p].sampled_centroid / static_cast<double>(n);
    mean_centre += pads.footprints()[p].centre / static_cast<double>(n);
    nearest += pads.footprints()[p].nearest_cell ? 1 : 0;
  }
  const double rho = fluids.liquid_density;
  const Eigen::Vector3d& a = accelerated.origin_acceleration;
  double error_at_centroid = 0.0;
  double error_at_centre = 0.0;
  double signal = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const PadFootprint& f = pads.footprints()[p];
    const double reading = now[p] - tare[p] - mean_reading;
    const double at_centroid = -rho * a.dot(f.sampled_centroid - mean_centroid);
    const double at_centre = -rho * a.dot(f.centre - mean_centre);
    error_at_centroid = std::max(error_at_centroid, std::abs(reading - at_centroid));
    error_at_centre = std::max(error_at_centre, std::abs(reading - at_centre));
    signal = std::max(signal, std::abs(at_centre));
  }
  const double tolerance_centroid = 1e-6 * signal;
  const double tolerance_centre = rho * a.norm() * (0.005 / std::sqrt(2.0) + h);
  std::printf("pads, full SPICEsat tank at h = %.0f mm, a_O = (2, -5, 3) m/s^2 after a rest tare: "
              "%zu pads (%d read the nearest wall cell), largest hydrostatic signal %.2f Pa\n",
              1e3 * h, n, nearest, signal);
  std::printf("  at the sampled wall centroid: measured max error %.3e Pa, tolerance %.3e Pa\n",
              error_at_centroid, tolerance_centroid);
  std::printf("  at the pad centre on the surface: measured max error %.3f Pa, tolerance %.3f Pa\n",
              error_at_centre, tolerance_centre);
  EXPECT_LT(error_at_centroid, tolerance_centroid);
  EXPECT_LT(error_at_centre, tolerance_centre);
}

} // namespace
} // namespace sloshkit::vof
