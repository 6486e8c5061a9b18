// Energy budget of zero-g capillary relaxation in the SPICEsat tank (the default-suite part; the
// 20 s run is st_contact_spicesat_long_test).
//
// Physically the total energy E = K + sigma (A_lg - cos(theta) A_wet) cannot grow: dE/dt =
// -(viscous dissipation) (interface_energy.hpp). Discretely three things are measured on the "both
// ends" state (70 % water at both ends, a gas slab across the middle, 40 deg, 6 mm, no slip) for 1
// s, about one capillary time sqrt(rho R^3 / sigma) = 1.1 s, which covers the release of the
// menisci and the first return of the kinetic energy:
//   1. E(t) <= E(0) + tol, tol = 15 % of sigma A_lg(0) = 1.4e-4 J: the geometric area measure
//      (PLIC polygons clipped at planar wall patches) is 2.4 % low on the initial flat menisci and
//      swings by +-6e-5 J (6.5 %) when the contact line crosses cut cells while K ~ 1e-5 J (20 s
//      run, docs/contact_angle.md), so the tolerance is about twice its noise;
//   2. the cumulative work of the capillary force on the flow, W_sigma, never exceeds the
//      geometric release -(E_sigma(t) - E_sigma(0)) by more than tol: parasitic currents are work
//      of the discrete capillary force that the interface geometry does not pay for;
//   3. the numerical dissipation W_sigma + W_visc - K >= -1 % of max W_sigma: advection and
//      projection create no kinetic energy;
//   4. max|u| <= 5 u_cap on all faces and <= 3 u_cap in the liquid, u_cap = sqrt(sigma / (rho_l R))
//      = 0.040 m/s, the capillary velocity;
//   5. the liquid volume to 1e-12.
// With small-cell merging (SolverOptions::small_cell_merge_fraction = 0.5) check 2 fails by a
// factor of ~4 (W_sigma grows at 5e-4 J/s against a release of 1e-4 J, docs/contact_angle.md).
// Control: at 90 deg the flat menisci are an exact discrete equilibrium: K stays below 1e-20 J.
// ST_ZG_SHAPE (spicesat|cylinder|box), ST_ZG_SPACING, ST_ZG_END, ST_ZG_SIGMA, ST_ZG_ANGLE,
// ST_ZG_WALL (noslip|freeslip), ST_ZG_CLOSE (small-cell threshold), ST_ZG_MERGE
// (small-cell merge fraction) and ST_ZG_PRINT (sample
// interval) repeat the measurement on other cases.

#include "st_zero_g_energy.hpp"

#include <gtest/gtest.h>

namespace sloshkit::vof {
namespace {

test::ZeroGCase case_from_environment() {
  test::ZeroGCase spec;
  spec.shape = test::env_or("ST_ZG_SHAPE", std::string("spicesat"));
  spec.spacing = test::env_or("ST_ZG_SPACING", 6e-3);
  spec.surface_tension = test::env_or("ST_ZG_SIGMA", 0.0728);
  spec.contact_angle_deg = test::env_or("ST_ZG_ANGLE", 40.0);
  spec.small_cell_threshold = test::env_or("ST_ZG_CLOSE", 0.0);
  spec.small_cell_merge_fraction = test::env_or("ST_ZG_MERGE", 0.0);
  spec.wall = test::env_or("ST_ZG_WALL", std::string("noslip")) == "freeslip"
                  ? WallCondition::free_slip
                  : WallCondition::no_slip;
  return spec;
}

TEST(ZeroGEnergy, BothEndsRelaxationReleasesEnergy) {
  const test::ZeroGCase spec = case_from_environment();
  const double end_time = test::env_or("ST_ZG_END", 1.0);
  const test::ZeroGRun run =
      test::run_zero_g(spec, end_time, test::env_or("ST_ZG_PRINT", 0.05), true);
  const double sigma_area = spec.surface_tension * run.initial.interface_area;
  // Not an energy accuracy bound: twice the noise of the geometric area measure (6.5 % of sigma
  // A_lg), about ten times the peak kinetic energy, so checks 1 and 2 only catch gross energy
  // creation. The energy accounting of the flow itself is check 3 (1 % of max W_sigma), which does
  // not use the area; a tighter check 1 needs an area measure without the cut-cell swings.
  const double tolerance = 0.15 * sigma_area;
  const double e0 = run.initial.surface_energy;
  double energy_excess = -1e300, work_excess = -1e300, max_work = 0.0, peak_kinetic = 0.0;
  double max_velocity = 0.0, max_liquid_velocity = 0.0, min_dissipation = 1e300;
  for (const test::EnergySample& s : run.samples) {
    energy_excess = std::max(energy_excess, s.kinetic + s.surface - e0);
    work_excess = std::max(work_excess, s.capillary_work - (e0 - s.surface));
    max_work = std::max(max_work, s.capillary_work);
    peak_kinetic = std::max(peak_kinetic, s.kinetic);
    min_dissipation = std::min(min_dissipation, s.capillary_work + s.viscous_work - s.kinetic);
    max_velocity = std::max(max_velocity, s.max_velocity);
    max_liquid_velocity = std::max(max_liquid_velocity, s.liquid_velocity);
  }
  const double u_cap = std::sqrt(spec.surface_tension / (998.0 * 0.045));
  std::printf("%s, h = %.1f mm, %.0f deg, to t = %.2f s: %d steps, %.0f s wall; sigma A_lg(0) = "
              "%.4e J, E_sigma(0) = %.4e J, peak K %.3e J, max W_sigma %.3e J\n",
              spec.shape.c_str(), 1e3 * spec.spacing, spec.contact_angle_deg, end_time, run.steps,
              run.wall_seconds, sigma_area, e0, peak_kinetic, max_work);
  std::printf("  max_t E(t) - E(0): measured %.3e J, tolerance %.3e J\n", energy_excess, tolerance);
  std::printf("  max_t W_sigma(t) + (E_sigma(t) - E_sigma(0)): measured %.3e J, tolerance %.3e J\n",
              work_excess, tolerance);
  std::printf("  min_t numerical dissipation W_sigma + W_visc - K: measured %.3e J, tolerance "
              ">= %.3e J\n",
              min_dissipation, -0.01 * max_work);
  std::printf("  max|u| / u_cap (u_cap = %.4f m/s): all faces measured %.2f, tolerance 5; liquid "
              "measured %.2f, tolerance 3\n",
              u_cap, max_velocity / u_cap, max_liquid_velocity / u_cap);
  std::printf("  liquid volume drift measured %.2e, tolerance 1e-12\n", run.volume_drift);
  EXPECT_LE(energy_excess, tolerance);
  EXPECT_LE(work_excess, tolerance);
  EXPECT_GE(min_dissipation, -0.01 * max_work);
  EXPECT_LE(max_velocity, 5.0 * u_cap);
  EXPECT_LE(max_liquid_velocity, 3.0 * u_cap);
  EXPECT_LT(run.volume_drift, 1e-12);
}

TEST(ZeroGEnergy, NinetyDegreeFlatMenisciStayAtRest) {
  test::ZeroGCase spec;
  spec.contact_angle_deg = 90.0;
  const test::ZeroGRun run = test::run_zero_g(spec, 0.1, 0.1, false);
  const double kinetic = run.samples.back().kinetic;
  std::printf("90 deg, 6 mm, %d steps to 0.1 s: kinetic energy measured %.3e J, tolerance 1e-20 "
              "J; max|u| %.3e m/s\n",
              run.steps, kinetic, run.samples.back().max_velocity);
  EXPECT_LT(kinetic, 1e-20);
}

} // namespace
} // namespace sloshkit::vof
