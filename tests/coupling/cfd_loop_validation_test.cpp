// CFD in the loop against analytic answers (docs/benchmarks.md 4.3 and 4.4) on zero-g tanks of
// water under air with a 90 deg contact angle and free-slip walls, driven through
// CoupledSimulation in prescribed-motion mode (the path of `slosh run` with a prescribed rate):
//  * steady spin about an axis off the cylinder tank of cfd_cylinder_tank.hpp (R = 45 mm, water
//    to h = 2 R, R/h_cell = 8): the force of the fluid on the tank, integrated over the walls
//    (pressure, viscous, contact line), is minus the mass times the acceleration of the fluid's
//    centre of mass, m [w x (w x r_c) + 2 w x r_c' + r_c''], with r_c(t) from the volume
//    fractions (not from the loads); the first term alone is the centripetal force; and the
//    momentum-balance loads of the history against the same;
//  * a rest-to-rest slew, then the tank at rest: the dominant frequency of the slosh force
//    (identify::amplitude_spectrum, the `slosh spectrum` estimator) is the flat-meniscus capillary
//    frequency, omega^2 = sigma k^3 / rho tanh(k h) with k = pi / L in a square box of width L
//    (default suite) and k = 1.8412 / R in the cylinder (`long`: it fails today, the contact
//    angle on cut walls does not restore a tilted interface, docs/coupling.md).
#include "cfd_cylinder_tank.hpp"

#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/identify/spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace sloshkit::coupling {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double xi = 1.8411837813406593; // first zero of J1'

// The tank below O on z: its bottom 0.3 m from O, the liquid's centre 0.255 m.
test::CylinderTank spin_tank() {
  test::CylinderTank tank;
  tank.radius = 0.045;
  tank.height = 2.5 * tank.radius;
  tank.depth = 2.0 * tank.radius;
  tank.cells_per_radius = 8;
  tank.bottom_centre = Eigen::Vector3d(0.0, 0.0, -0.3);
  return tank;
}

// The plant on `grid` with free-slip walls (the theory's condition), fluid at rest.
std::unique_ptr<CfdPlant> make_plant(const mesher::CutCellGrid& grid, std::vector<double> liquid,
                                     const vof::Fluids& fluids) {
  vof::SolverOptions options;
  options.wall = vof::WallCondition::free_slip;
  return std::make_unique<CfdPlant>(vof::FlowSolver(grid, fluids, options), std::move(liquid));
}

TEST(CfdLoop, SteadySpinWallForceIsTheCentripetalForceOfTheLiquid) {
  const test::CylinderTank tank = spin_tank();
  const mesher::CutCellGrid grid = tank.grid();
  auto plant = make_plant(grid, tank.flat_liquid(grid), test::water_air_capillary(0.5 * pi));
  const FrozenLiquid frozen = plant->frozen_liquid();
  const double mass = frozen.mass;           // the whole fluid, liquid and the 0.2 % of gas
  const Eigen::Vector3d spin(0.0, 0.3, 0.0); // rad/s about y through O
  SimulationConfig config;
  config.time_step = 0.02;
  config.end_time = 1.0;
  config.prescribed_rate = PrescribedRate({0.0, config.end_time}, {spin, spin});
  CoupledSimulation sim(config, std::move(plant), nullptr);
  std::vector<Eigen::Vector3d> centre{frozen.centre};               // r_c at the step ends, from c
  std::vector<Eigen::Vector3d> wall_force{Eigen::Vector3d::Zero()}; // mean over each step
  std::vector<Eigen::Vector3d> balance_force{Eigen::Vector3d::Zero()};
  sim.run([&](const CoupledSimulation& s) {
    const auto& cfd = dynamic_cast<const CfdPlant&>(s.plant());
    centre.push_back(cfd.diagnostics().centre_of_mass);
    wall_force.push_back(cfd.last_wall_loads().force);
    balance_force.push_back(cfd.last_mean_loads().force);
  });
  const double dt = config.time_step;
  double worst = 0.0;                  // |F_wall + m a_c|_xy / (m w^2 r_perp), max over steps
  double worst_axial = 0.0;            // the same along the tank's axis z (printed)
  double worst_plain = 0.0;            // |F_wall + m w x (w x r_c)| / (m w^2 r_perp)
  double worst_relative = 0.0;         // |m (2 w x r_c' + r_c'')| / (m w^2 r_perp)
  double worst_lateral_relative = 0.0; // its x, y part
  double worst_balance = 0.0;          // the momentum-balance estimate against m a_c, x and y
  double worst_balance_axial = 0.0;    // and along z (printed)
  double centripetal = 0.0;
  for (std::size_t n = 2; n + 1 < centre.size(); ++n) {
    // Means over step n, [t_n-1, t_n], as the loads are: w x (w x r_c) at the mean r_c, r_c' as
    // the chord, r_c'' as the change of the central-difference rates at the two ends.
    const Eigen::Vector3d mean_centre = 0.5 * (centre[n] + centre[n - 1]);
    const Eigen::Vector3d rate = (centre[n] - centre[n - 1]) / dt;
    const Eigen::Vector3d acceleration =
        ((centre[n + 1] - centre[n - 1]) - (centre[n] - centre[n - 2])) / (2.0 * dt * dt);
    const Eigen::Vector3d centripetal_force = mass * spin.cross(spin.cross(mean_centre));
    const Eigen::Vector3d relative = mass * (2.0 * spin.cross(rate) + acceleration);
    const double scale = centripetal_force.norm();
    centripetal = scale;
    const Eigen::Vector3d error = wall_force[n] + centripetal_force + relative;
    worst = std::max(worst, error.head<2>().norm() / scale);
    worst_axial = std::max(worst_axial, std::abs(error.z()) / scale);
    worst_plain = std::max(worst_plain, (wall_force[n] + centripetal_force).norm() / scale);
    worst_relative = std::max(worst_relative, relative.norm() / scale);
    worst_lateral_relative = std::max(worst_lateral_relative, relative.head<2>().norm() / scale);
    const Eigen::Vector3d balance_error = balance_force[n] + centripetal_force + relative;
    worst_balance = std::max(worst_balance, balance_error.head<2>().norm() / scale);
    worst_balance_axial = std::max(worst_balance_axial, std::abs(balance_error.z()) / scale);
  }
  // Tolerance, from the grid: at rest the wall integral is sum m_c a(x_c) to round-off
  // (docs/vof_solver.md, "Wall loads"), so it is exact for the rigid part. What it misses is the
  // motion of the fluid in the half cells along the wetted walls, which it carries with the tank
  // at the cell centre's pressure: a fraction band = (h/2)(2/R + 1/d) of the liquid (d the depth),
  // so at most band times the relative-motion force for the momentum and as much again for the
  // pressure offset over the half cell. The relative terms are measured from r_c, not from the
  // loads; 1e-9 is the round-off of a rigid state (Poisson solve to 1e-11 relative). The steady
  // phase must be steady: the relative terms a small part of the load (< 5 %).
  // The bound is asserted across the axis (x, y), where the relative motion is the lateral slosh
  // of the whole liquid. Along the axis the relative motion is the axisymmetric mode of the
  // meniscus, whose motion sits at the surface and the contact line (the wall band itself), so
  // the band fraction of the volume does not bound it: the wall force does not follow it (docs/
  // coupling.md, "Steady spin"); it is printed, and the plain check below covers all components.
  const double band = 0.5 * (tank.radius / tank.cells_per_radius) * tank.wetted_area_per_volume();
  const double tolerance = 2.0 * band * worst_lateral_relative + 1e-9;
  std::printf("steady spin 0.3 rad/s, fluid %.4f kg at %.4f m from the axis, 1 s: centripetal "
              "force %.4e N, relative terms m |2 w x r_c' + r_c''| up to %.3e of it (tolerance "
              "5e-2), across the axis %.3e; measured max |F_wall + m a_c|_xy / (m w^2 r) %.3e, "
              "tolerance 2 band x relative_xy = 2 x %.3f x %.3e = %.3e; along the axis %.3e (not "
              "asserted); without the relative terms %.3e, tolerance %.3e; the momentum-balance "
              "loads across the axis %.3e, tolerance %.3e, along it %.3e (not asserted)\n",
              mass, std::hypot(frozen.centre.x(), frozen.centre.z()), centripetal, worst_relative,
              worst_lateral_relative, worst, band, worst_lateral_relative, tolerance, worst_axial,
              worst_plain, worst_relative + tolerance, worst_balance, tolerance,
              worst_balance_axial);
  EXPECT_LT(worst_relative, 5e-2);
  EXPECT_LT(worst, tolerance);
  EXPECT_LT(worst_plain, worst_relative + tolerance);
  // The momentum-balance loads (the history's), an independent path through the face momentum:
  // across the axis the same bound as the wall's; along it, where the centripetal force lies,
  // they may miss the relative terms as the wall integral does but not the rigid part (their
  // rigid rotation summed over the faces fell short of m w x r_c by the wall cells' mass: 2.4e-2).
  EXPECT_LT(worst_balance, tolerance);
  EXPECT_LT(worst_balance_axial, worst_relative + tolerance);
}

// A rest-to-rest slew about y, then the tank at rest: w' = +alpha for half the analytic period,
// then -alpha for half a period, so the liquid, 0.255 m below O, sees a lateral acceleration
// a = 0.255 alpha one way and then the other, which leaves the first lateral mode with 4 times
// its static response to a (docs/benchmarks.md 4.4). The dominant slosh frequency of the four
// periods of free slosh that follow is the strongest spectral peak of F_s,x below 2 Hz: above
// that the CFD loads carry the broadband noise of the discrete capillary force (docs/coupling.md,
// "Where the high-frequency content of the CFD loads comes from"). Tolerance 3 %: at 8 cells
// across the half-width the flow solver alone (st_capillary_slosh_test, the cylinder released
// from the Bessel mode) is 1.0 % slow, the grid's share; the gas adds 0.1 %, viscosity
// (free-slip walls, bulk decay rate 2 nu k^2) 1e-6, the amplitude (a few per cent of the width)
// O(0.1 %); the estimator's own error on this record is measured on an exact sinusoid and
// printed (0.1-0.2 %).
void check_slosh_frequency_after_a_slew(const char* what, const mesher::CutCellGrid& grid,
                                        std::vector<double> liquid, double exact) {
  const vof::Fluids fluids = test::water_air_capillary(0.5 * pi);
  const double period = 1.0 / exact;
  const double half = 0.5 * period;
  const double alpha = 0.005; // rad/s^2
  SimulationConfig config;
  config.time_step = 0.02;
  config.end_time = 2.0 * half + 4.0 * period;
  config.prescribed_rate = PrescribedRate(
      {0.0, half, 2.0 * half},
      {Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, alpha * half, 0.0), Eigen::Vector3d::Zero()});
  CoupledSimulation sim(config, make_plant(grid, std::move(liquid), fluids), nullptr);
  sim.run();
  std::vector<double> slosh_force;
  double centre_low = 0.0;
  double centre_high = 0.0;
  for (const HistoryRow& row : sim.history()) {
    if (row.time >= 2.0 * half - 1e-9) {
      slosh_force.push_back(row.loads.slosh_force.x());
      centre_low = std::min(centre_low, row.liquid_centre_of_mass.x());
      centre_high = std::max(centre_high, row.liquid_centre_of_mass.x());
    }
  }
  identify::SpectrumOptions spectrum_options;
  spectrum_options.cutoff_frequency = 2.0;
  spectrum_options.peak_count = 40;
  auto dominant_below_cutoff = [&](const std::vector<double>& values) {
    const Eigen::VectorXd samples =
        Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    const identify::AmplitudeSpectrum spectrum =
        identify::amplitude_spectrum(samples, config.time_step, spectrum_options);
    for (const identify::SpectralPeak& peak : spectrum.peaks) {
      if (peak.frequency < spectrum_options.cutoff_frequency) {
        return peak;
      }
    }
    return identify::SpectralPeak{};
  };
  const identify::SpectralPeak peak = dominant_below_cutoff(slosh_force);
  std::vector<double> sinusoid(slosh_force.size());
  for (std::size_t n = 0; n < sinusoid.size(); ++n) {
    sinusoid[n] = std::cos(2.0 * pi * exact * config.time_step * static_cast<double>(n) + 0.7);
  }
  const double estimator = dominant_below_cutoff(sinusoid).frequency;
  const double error = std::abs(peak.frequency / exact - 1.0);
  std::printf("%s, slew then rest, %zu samples over %.2f s: dominant frequency of F_s,x below "
              "2 Hz %.4f Hz (amplitude %.3e N) vs capillary %.4f Hz; the estimator on an exact "
              "sinusoid %.4f Hz; liquid centre of mass x from %.3e to %.3e m; relative error "
              "measured %.3e, tolerance 3e-2\n",
              what, slosh_force.size(), 4.0 * period, peak.frequency, peak.amplitude, exact,
              estimator, centre_low, centre_high, error);
  EXPECT_LT(error, 3e-2);
}

TEST(CfdLoop, SlewThenRestSloshesAtTheCapillaryFrequencyOfABox) {
  // A square box, 90 mm wide (L), water to d = 90 mm, walls on grid faces (no cut cells), 16 cells
  // across: the first lateral mode cos(k x'), k = pi / L, omega^2 = sigma k^3 / rho tanh(k d)
  // (docs/benchmarks.md 4.4).
  const double width = 0.09;
  const double depth = 0.09;
  const int cells = 16;
  const double h = width / cells;
  const mesher::CutCellGrid grid = mesher::make_box_grid(
      Eigen::Vector3i(cells, cells, 20), h, Eigen::Vector3d(-0.5 * width, -0.5 * width, -0.3));
  const double level = -0.3 + depth;
  const std::vector<double> liquid = vof::test::liquid_from_level_set(
      grid, [&](const Eigen::Vector3d& x) { return x.z() - level; });
  const vof::Fluids fluids = test::water_air_capillary(0.5 * pi);
  const double k = pi / width;
  const double exact =
      std::sqrt(fluids.surface_tension * k * k * k / fluids.liquid_density * std::tanh(k * depth)) /
      (2.0 * pi);
  check_slosh_frequency_after_a_slew("box 90 mm", grid, liquid, exact);
}
TEST(CfdLoop, SlewThenRestSloshesAtTheCapillaryFrequencyOfACylinder) {
  // The cylinder tank: omega^2 = sigma xi^3 / (rho R^3) tanh(xi h / R), xi = 1.8412.
  const test::CylinderTank tank = spin_tank();
  const vof::Fluids fluids = test::water_air_capillary(0.5 * pi);
  const double exact = std::sqrt(fluids.surface_tension * xi * xi * xi /
                                 (fluids.liquid_density * std::pow(tank.radius, 3)) *
                                 std::tanh(xi * tank.depth / tank.radius)) /
                       (2.0 * pi);
  const mesher::CutCellGrid grid = tank.grid();
  check_slosh_frequency_after_a_slew("cylinder R = 45 mm", grid, tank.flat_liquid(grid), exact);
}

} // namespace
} // namespace sloshkit::coupling
