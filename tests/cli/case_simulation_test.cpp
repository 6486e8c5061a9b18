// The coupled simulation of a case built in process (cli/src/case_simulation.hpp), for the shipped
// EMM case cases/spicesat-emm-x and for the 6 mm CFD case cases/spicesat-x-coarse turned into a
// closed loop with a slower gyro:
//  * the plant is the case's, and the loop's I_sat is the case's spacecraft.inertia (it includes
//    the liquid: I_d = I_sat - J_l0, and the loop adds the plant's frozen J_l0 back);
//  * O is the wet centre of mass (no dry_com_offset): the wet first moment vanishes;
//  * the frozen liquid's mass is the case's exact liquid (and, for the CFD plant, the gas in the
//    rest of the tank) less what the grid's tiny-cell closure removes;
//  * the controller period is the gyro period, at least one coupling step;
//  * the governor's stand-in for an ideal wheel has unit DC gain and a critically damped pole pair;
//  * the output cadence of `slosh run` (checkpoints, VTK) falls on multiples of its interval, also
//    after a restart from between two of them.
#include "case_simulation.hpp"
#include "run_observers.hpp"

#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/coupling/cfd_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(SLOSHKIT_SOURCE_DIR) / "cases";

/// Neither case names a table; a call is a test failure.
coupling::VectorTable no_table(const fs::path& file, const std::string& what,
                               const coupling::VectorTableKind& /*kind*/) {
  ADD_FAILURE() << "unexpected table read: " << what << " " << file;
  return {};
}

/// The exact liquid volume of the case and the volume the grid's tiny-cell closure removes, m^3.
struct ExactVolumes {
  double liquid = 0.0;
  double tank = 0.0;
  double closed = 0.0;
};
ExactVolumes exact_volumes(const Case& the_case) {
  const mesher::Tank tank = make_tank(the_case);
  mesher::SmallCellReport closed;
  build_case_grid(the_case, tank, &closed);
  return {initial_liquid(the_case, tank).volume, tank.volume(), closed.volume_removed};
}

// |I_loop - I_sat| / |I_sat|: I_d = I_sat - J_l0 and I_d + J_l0 in floating point, a few ulps of
// the largest entry (J_l0 is a quarter of I_sat here).
constexpr double kInertiaRoundOff = 1e-14;

void expect_wet_spacecraft(const Case& the_case, const coupling::CoupledSimulation& simulation) {
  const coupling::MassProperties& wet = simulation.body().mass_properties();
  const double inertia_error =
      (wet.inertia - the_case.spacecraft.inertia).norm() / the_case.spacecraft.inertia.norm();
  // Wet first moment m_d r_d + m_l r_c0 = 0 up to the round-off of r_d = -m_l r_c0 / m_d, relative
  // to m_l |r_c0| (0.658 kg x 0.15 m).
  const double first_moment_error = wet.first_moment.norm() / (0.658 * 0.15);
  std::printf("  |I_loop - I_sat| / |I_sat| = %.2e (tolerance %.0e), |c_wet| / (m_l |r_c0|) = "
              "%.2e (tolerance 1e-14)\n",
              inertia_error, kInertiaRoundOff, first_moment_error);
  EXPECT_LT(inertia_error, kInertiaRoundOff);
  EXPECT_LT(first_moment_error, 1e-14);
}

TEST(CaseSimulation, SpicesatEmmCase) {
  const Case the_case = load_case(kCases / "spicesat-emm-x");
  const CaseSimulation built = build_simulation(the_case, no_table);
  const coupling::CoupledSimulation& simulation = *built.simulation;
  EXPECT_EQ(simulation.plant().name(), "emm");
  EXPECT_TRUE(built.pad_names.empty()); // pads need the CFD plant
  expect_wet_spacecraft(the_case, simulation);

  // The frozen liquid is the case's initial liquid on its 3 mm grid: its mass is the exact one
  // less at most the liquid in the closed tiny cells (the cut-cell volumes and the fill fractions
  // are exact polyhedral cuts; the 1e-12 relative is the round-off of the sums over 57 344 cells).
  const ExactVolumes exact = exact_volumes(the_case);
  const double rho = the_case.fluid.liquid_density;
  const double mass_error = std::abs(built.liquid.mass - rho * exact.liquid);
  const double bound = rho * exact.closed + 1e-12 * rho * exact.liquid;
  std::printf("  frozen liquid %.6f kg, |m_l - rho V_l| = %.3e kg (bound, the tiny-cell closure: "
              "%.3e kg)\n",
              built.liquid.mass, mass_error, bound);
  EXPECT_LE(mass_error, bound);
  // Both ends filled alike: the liquid's centre is the tank centre up to round-off.
  EXPECT_LT((built.liquid.centre - the_case.tank.centre_from_cog).norm(), 1e-12);
  EXPECT_EQ(simulation.plant().frozen_liquid().mass, built.liquid.mass);

  // Open loop: the gyro period (100 Hz) equals the coupling step, and the loop has no controller
  // period of its own.
  EXPECT_DOUBLE_EQ(built.controller_period, 0.01);
  EXPECT_EQ(simulation.config().controller_period, 0.0);
  EXPECT_EQ(simulation.config().time_step, 0.01);
  EXPECT_EQ(simulation.config().end_time, 100.0);
  EXPECT_EQ(simulation.config().history_interval, 1);
}

TEST(CaseSimulation, ClosedLoopCfdCase) {
  Case the_case = load_case(kCases / "spicesat-x-coarse");
  the_case.excitation.kind = ExcitationKind::closed_loop;
  the_case.controller.kind = ControllerKind::pd;
  the_case.sensors.gyro_rate = 40.0; // Hz: a 25 ms controller period, 2.5 coupling steps
  const CaseSimulation built = build_simulation(the_case, no_table);
  const coupling::CoupledSimulation& simulation = *built.simulation;
  ASSERT_EQ(simulation.plant().name(), "cfd");
  const auto& plant = dynamic_cast<const coupling::CfdPlant&>(simulation.plant());
  EXPECT_EQ(built.pad_names.size(), plant.pad_pressures().size());
  EXPECT_EQ(built.pad_names.size(), 8U * 16U); // the default layout: 8 strips of 16 pads
  expect_wet_spacecraft(the_case, simulation);

  // The CFD plant's frozen part is the whole fluid: the liquid and the gas in the rest of the
  // tank, on the 6 mm grid, less at most the closed tiny cells (all of them liquid or gas, so
  // bounded with rho_l).
  const ExactVolumes exact = exact_volumes(the_case);
  const FluidSpec& f = the_case.fluid;
  const double expected =
      f.liquid_density * exact.liquid + f.gas_density * (exact.tank - exact.liquid);
  const double mass_error = std::abs(built.liquid.mass - expected);
  const double bound = f.liquid_density * exact.closed + 1e-12 * expected;
  std::printf("  frozen fluid %.6f kg, |m - (rho_l V_l + rho_g V_g)| = %.3e kg (bound %.3e kg)\n",
              built.liquid.mass, mass_error, bound);
  EXPECT_LE(mass_error, bound);
  EXPECT_EQ(plant.frozen_liquid().mass, built.liquid.mass);
  // build_simulation takes the frozen part from the grid before it builds the plant; the plant
  // computes it from its own solver state: the same numbers.
  EXPECT_TRUE(plant.frozen_liquid().centre == built.liquid.centre);
  EXPECT_TRUE(plant.frozen_liquid().inertia == built.liquid.inertia);

  EXPECT_DOUBLE_EQ(built.controller_period, 1.0 / 40.0);
  EXPECT_DOUBLE_EQ(simulation.config().controller_period, 1.0 / 40.0);
  EXPECT_EQ(simulation.config().control_gyro, 0);
  EXPECT_EQ(simulation.config().end_time, 3.0);
}

/// The message of the InputError that `f` throws ("" when it throws none).
template <class F> std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// With I_sat below the CFD plant's frozen fluid inertia, check_simulation (slosh check) refuses
// the case with build_simulation's message (slosh run), at the key's position.
TEST(CaseSimulation, CheckRefusesADryBodyThatIsNotPositiveDefiniteAsTheRunDoes) {
  Case the_case = load_case(kCases / "spicesat-x-coarse");
  the_case.spacecraft.inertia = 0.01 * Eigen::Matrix3d::Identity();
  const std::string built = input_error_of([&] { build_simulation(the_case, no_table); });
  const std::string checked = input_error_of([&] { check_simulation(the_case, no_table); });
  std::printf("  %s\n", built.c_str());
  EXPECT_NE(built.find("spicesat-x-coarse/case.toml:39:11: spacecraft.inertia (I_sat, with "
                       "spacecraft.inertia_includes_liquid = true) minus the frozen fluid's "
                       "inertia J_l0 about O"),
            std::string::npos)
      << built;
  EXPECT_EQ(checked, built);
}

TEST(CaseSimulation, ControllerPeriodIsAtLeastOneCouplingStep) {
  Case the_case = load_case(kCases / "spicesat-emm-x");
  the_case.sensors.gyro_rate = 1000.0; // a 1 ms gyro period under the 10 ms coupling step
  EXPECT_DOUBLE_EQ(build_simulation(the_case, no_table).controller_period, 0.01);
}

TEST(CaseSimulation, IdealWheelPredictionFilter) {
  const coupling::SecondOrderTransferFunction filter = ideal_wheel_prediction_filter();
  EXPECT_EQ(filter.dc_gain(), 1.0);
  EXPECT_EQ(filter.a1 * filter.a1, 4.0 * filter.a0); // critically damped: a double real pole
  EXPECT_EQ(filter.a0, 100.0 * 100.0);               // at -100 rad/s
  EXPECT_EQ(filter.b1, 0.0);
}

TEST(RunObservers, CadenceFallsOnMultiplesOfTheIntervalAlsoAfterARestart) {
  const double dt = 0.01;
  Cadence fresh(0.5, 0.0, dt);
  EXPECT_FALSE(fresh.due(0.49));
  // The sum of 50 steps of 0.01 s lands a little off 0.5 s; within 1e-9 dt it counts.
  EXPECT_TRUE(fresh.due(0.5 - 1e-12));
  EXPECT_FALSE(fresh.due(0.51));
  EXPECT_TRUE(fresh.due(1.0));
  // Restarted at t = 1.2 s (a checkpoint written on a stop signal): the next instant is 1.5 s.
  Cadence resumed(0.5, 1.2, dt);
  EXPECT_FALSE(resumed.due(1.49));
  EXPECT_TRUE(resumed.due(1.5));
  // Restarted exactly on an instant (a checkpoint of the cadence itself): that one is done.
  Cadence on_instant(0.5, 1.0, dt);
  EXPECT_FALSE(on_instant.due(1.0));
  EXPECT_TRUE(on_instant.due(1.5));
  Cadence never(0.0, 0.0, dt);
  EXPECT_FALSE(never.active());
  EXPECT_FALSE(never.due(1e9));
}

} // namespace
} // namespace sloshkit::cli
