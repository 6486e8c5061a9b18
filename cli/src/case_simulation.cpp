// The coupled simulation of a case (case_simulation.hpp).
#include "case_simulation.hpp"

#include "case_pads.hpp"
#include "model_file.hpp"
#include "narx_plant.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/emm_plant.hpp"
#include "sloshkit/coupling/nonlinear_emm_plant.hpp"
#include "sloshkit/coupling/spring_mass_plant.hpp"
#include "sloshkit/identify/narx_model_file.hpp"
#include "sloshkit/vof_solver/fluid_mass.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <utility>

namespace sloshkit::cli {
namespace {

using coupling::FrozenLiquid;

/// The dry structure from [spacecraft] and the frozen liquid (see the header).
coupling::DryBody dry_body_of_case(const Case& the_case, const FrozenLiquid& liquid) {
  const SpacecraftSpec& s = the_case.spacecraft;
  coupling::DryBody dry;
  dry.mass = s.mass;
  dry.inertia = s.inertia_includes_liquid ? Eigen::Matrix3d(s.inertia - liquid.inertia) : s.inertia;
  dry.centre_of_mass =
      s.dry_com_offset ? *s.dry_com_offset : Eigen::Vector3d(-liquid.mass / s.mass * liquid.centre);
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(dry.inertia, Eigen::EigenvaluesOnly)
          .eigenvalues();
  if (!(moments.minCoeff() > 0.0)) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "the frozen %s's inertia J_l0 about O (%.4g kg, diagonal [%.4g, %.4g, %.4g] kg "
                  "m^2) leaves principal moments [%.4g, %.4g, %.4g] kg m^2",
                  the_case.plant.kind == PlantKind::cfd ? "fluid" : "liquid", liquid.mass,
                  liquid.inertia(0, 0), liquid.inertia(1, 1), liquid.inertia(2, 2), moments.x(),
                  moments.y(), moments.z());
    throw InputError(key_location(the_case, "spacecraft.inertia") +
                     ": spacecraft.inertia (I_sat, with spacecraft.inertia_includes_liquid = true) "
                     "minus " +
                     text +
                     " for the dry structure; allowed: I_sat - J_l0 positive "
                     "definite (is inertia_includes_liquid right?)");
  }
  return dry;
}

/// Adds the part of the liquid that the plant does not model (the liquid less the plant's
/// frozen mass) to the dry body, so that I_sat and the first moment are those of the whole
/// spacecraft.
coupling::DryBody add_rigid_liquid(coupling::DryBody dry, const FrozenLiquid& liquid,
                                   const FrozenLiquid& plant_part) {
  const double mass = dry.mass + liquid.mass - plant_part.mass;
  const Eigen::Vector3d first = dry.mass * dry.centre_of_mass + liquid.mass * liquid.centre -
                                plant_part.mass * plant_part.centre;
  dry.inertia += liquid.inertia - plant_part.inertia;
  dry.mass = mass;
  dry.centre_of_mass = first / mass;
  return dry;
}

vof::Fluids fluids_of_case(const FluidSpec& f) {
  vof::Fluids fluids;
  fluids.liquid_density = f.liquid_density;
  fluids.gas_density = f.gas_density;
  fluids.liquid_viscosity = f.liquid_viscosity;
  fluids.gas_viscosity = f.gas_viscosity;
  fluids.surface_tension = f.surface_tension;
  fluids.contact_angle = f.contact_angle_radians();
  return fluids;
}

/// The CFD plant of the case on its grid and initial liquid fraction, with the pads of [pads]
/// when enabled (their names go to `pad_names`, in the plant's order).
std::unique_ptr<coupling::CfdPlant>
cfd_plant_of_case(const Case& the_case, const mesher::Tank& tank, mesher::CutCellGrid grid,
                  std::vector<double> fraction, std::vector<std::string>& pad_names) {
  vof::SolverOptions solver_options;
  solver_options.advective_cfl = the_case.run.cfl;
  // The pressure solve is the solver default: multigrid CG, with a flagged CHOLMOD fallback
  // (docs/pressure_poisson.md, "Robustness in the coupled run").
  try {
    std::optional<vof::PadSampler> pads;
    if (the_case.pads.enabled) {
      const std::vector<vof::PadPatch> layout = pads_of_case(the_case, tank);
      for (const vof::PadPatch& pad : layout) {
        pad_names.push_back(pad.name);
      }
      pads.emplace(grid, tank, layout);
    }
    auto plant = std::make_unique<coupling::CfdPlant>(
        vof::FlowSolver(std::move(grid), fluids_of_case(the_case.fluid), solver_options),
        std::move(fraction));
    if (pads) {
      plant->set_pads(std::move(*pads));
    }
    return plant;
  } catch (const std::invalid_argument& e) {
    throw InputError(the_case.file.string() + ": " + e.what());
  }
}

/// The plant, the frozen liquid and the dry body of the case (for a plant that models only part
/// of the liquid, the rest of it rigid with the dry body).
struct PlantOfCase {
  std::unique_ptr<coupling::SloshPlant> plant;
  FrozenLiquid liquid;
  coupling::DryBody dry;           ///< from [spacecraft] and the frozen liquid
  coupling::DryBody loop_dry_body; ///< what the loop integrates with the plant's frozen part
  std::vector<std::string> pad_names;
};

/// The liquid frozen at rest that I_sat counts (CaseSimulation::liquid), from the grid before any
/// plant is built: for the CFD plant its whole fluid, liquid and gas, as CfdPlant computes it
/// (the cells closed on the grid hold no mass either way).
FrozenLiquid frozen_part_of_case(const Case& the_case, const mesher::CutCellGrid& grid,
                                 const std::vector<double>& fraction) {
  if (the_case.plant.kind == PlantKind::cfd) {
    return coupling::frozen_fluid(grid, vof::cell_masses(grid, the_case.fluid.liquid_density,
                                                         the_case.fluid.gas_density, fraction));
  }
  return frozen_liquid_of_case(the_case, grid, fraction);
}

/// The NARX plant of the campaign's model file, its sample step that of the case's coupling step
/// (the plant takes one model sample per step; a run's last step is shortened to the end time, so
/// the duration must be a whole number of steps).
std::unique_ptr<coupling::SloshPlant> narx_plant_of_case(const Case& the_case,
                                                         const FrozenLiquid& liquid) {
  const std::filesystem::path& file = the_case.plant.model_file;
  std::ifstream in(file);
  if (!in) {
    throw InputError(file.string() + ": cannot be read");
  }
  try {
    identify::NarxModelFile model = identify::read_narx_model_file(in);
    const double dt = the_case.run.dt_max;
    if (!(std::abs(dt - model.sample_step) <= 1e-9 * model.sample_step)) {
      throw InputError(file.string() + ": the model's sample step is " +
                       std::to_string(model.sample_step) + " s but run.dt_max is " +
                       std::to_string(dt) + " s; the NARX plant needs them equal");
    }
    const double steps = the_case.run.duration / dt;
    if (!(std::abs(steps - std::round(steps)) <= 1e-6)) {
      throw InputError(the_case.file.string() + ": run.duration " +
                       std::to_string(the_case.run.duration) +
                       " s is not a whole number of steps of the NARX model's sample step " +
                       std::to_string(model.sample_step) + " s");
    }
    return std::make_unique<NarxPlant>(std::move(model.model), model.sample_step, liquid);
  } catch (const std::invalid_argument& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

PlantOfCase plant_of_case(const Case& the_case, const mesher::Tank& tank, mesher::CutCellGrid grid,
                          std::vector<double> fraction) {
  PlantOfCase p;
  p.liquid = frozen_part_of_case(the_case, grid, fraction);
  p.dry = dry_body_of_case(the_case, p.liquid);
  if (the_case.plant.kind == PlantKind::cfd) {
    p.plant = cfd_plant_of_case(the_case, tank, std::move(grid), std::move(fraction), p.pad_names);
    p.loop_dry_body = p.dry;
    return p;
  }
  if (the_case.plant.kind == PlantKind::emm) {
    p.plant =
        std::make_unique<coupling::EmmPlant>(read_emm_model(the_case.plant.model_file), p.liquid);
    p.loop_dry_body = p.dry;
    return p;
  }
  if (the_case.plant.kind == PlantKind::narx) {
    p.plant = narx_plant_of_case(the_case, p.liquid);
    p.loop_dry_body = p.dry;
    return p;
  }
  if (the_case.plant.kind == PlantKind::nonlinear_emm) {
    try {
      p.plant = std::make_unique<coupling::NonlinearEmmPlant>(
          read_nonlinear_emm_model(the_case.plant.model_file));
    } catch (const std::invalid_argument& e) {
      throw InputError(the_case.plant.model_file.string() + ": " + e.what());
    }
    // The rest of the case's liquid is rigid with the dry body.
    p.loop_dry_body = add_rigid_liquid(p.dry, p.liquid, p.plant->frozen_liquid());
    return p;
  }
  const coupling::SpringMassParams model =
      read_pendulum_model(the_case.plant.model_file, the_case.tank.centre_from_cog);
  try {
    p.plant = std::make_unique<coupling::SpringMassPlant>(model);
  } catch (const std::invalid_argument& e) {
    throw InputError(the_case.plant.model_file.string() + ": " + e.what());
  }
  if (model.mass > p.liquid.mass) {
    throw InputError(the_case.plant.model_file.string() + ": mass " + std::to_string(model.mass) +
                     " kg exceeds the liquid mass " + std::to_string(p.liquid.mass) + " kg");
  }
  p.loop_dry_body = add_rigid_liquid(p.dry, p.liquid, p.plant->frozen_liquid());
  return p;
}

/// The loop's settings: steps, wheels, disturbances, initial state, history cadence and, for a
/// closed loop, the controller's gyro and period.
coupling::SimulationConfig config_of_case(const Case& the_case, double controller_period,
                                          const TableReader& read_table) {
  coupling::SimulationConfig config;
  const double dt = the_case.run.dt_max;
  const SpacecraftSpec& s = the_case.spacecraft;
  config.wheels.torque_limit = s.wheel_torque_limit;
  config.wheels.momentum_limit = s.wheel_momentum_limit;
  config.wheels.ideal = s.wheel_model == WheelModel::ideal;
  config.end_time = the_case.run.duration;
  config.time_step = dt;
  config.sub_iterations = the_case.run.coupling_iterations;
  config.disturbance_torque = s.disturbance_torque;
  config.gravity = the_case.environment.gravity;
  config.initial_state.attitude = coupling::from_rotation_vector(s.initial_attitude);
  config.initial_state.angular_velocity = s.initial_rate;
  config.history_interval = history_interval_steps(the_case);
  if (the_case.excitation.kind == ExcitationKind::closed_loop) {
    config.control_gyro = 0;
    config.controller_period = controller_period;
  }
  if (the_case.excitation.kind == ExcitationKind::prescribed_rate) {
    coupling::VectorTable rows =
        read_table(the_case.excitation.table_file, "excitation.table_file", coupling::kRateTable);
    try {
      config.prescribed_rate.emplace(std::move(rows.times), std::move(rows.values));
    } catch (const std::invalid_argument& e) {
      throw InputError(the_case.excitation.table_file.string() + ": " + e.what());
    }
  }
  return config;
}

coupling::GyroParams gyro_of_case(const SensorsSpec& sensors) {
  coupling::GyroParams gyro;
  gyro.rate = sensors.gyro_rate;
  gyro.angle_random_walk = sensors.gyro_angle_random_walk;
  gyro.bias_instability = sensors.gyro_rate_random_walk;
  gyro.seed = static_cast<std::uint64_t>(sensors.noise_seed);
  return gyro;
}

coupling::AccelerometerParams accelerometer_of_case(const SensorsSpec& sensors) {
  coupling::AccelerometerParams accelerometer;
  accelerometer.rate = sensors.accelerometer_rate;
  accelerometer.mounting_point = sensors.accelerometer_position;
  accelerometer.noise_density = sensors.accelerometer_noise / std::sqrt(sensors.accelerometer_rate);
  accelerometer.seed = static_cast<std::uint64_t>(sensors.noise_seed) + 1;
  return accelerometer;
}

/// The LSS pad sensor that reads the plant's pads.
coupling::PadSensorParams pad_sensor_of_case(const SensorsSpec& sensors) {
  coupling::PadSensorParams pad_sensor;
  pad_sensor.rate = sensors.pad_rate;
  pad_sensor.full_scale = sensors.pad_full_scale;
  pad_sensor.resolution_bits = sensors.pad_resolution_bits;
  pad_sensor.activation_threshold = sensors.pad_threshold;
  pad_sensor.noise = sensors.pad_noise;
  pad_sensor.seed = static_cast<std::uint64_t>(sensors.noise_seed) + 2;
  return pad_sensor;
}

/// The controller's sample period: the gyro period, at least one coupling step, s.
double controller_period_of_case(const Case& the_case) {
  return std::max(the_case.run.dt_max, 1.0 / the_case.sensors.gyro_rate);
}

} // namespace

FrozenLiquid frozen_liquid_of_case(const Case& the_case, const mesher::CutCellGrid& grid,
                                   const std::vector<double>& liquid_fraction) {
  // The liquid alone (no gas), as the CFD plant holds its fluid, so that the model plants and the
  // CFD plant split I_sat alike (docs/equations.md, "The fluid's mass properties on the grid").
  return coupling::frozen_fluid(
      grid, vof::cell_masses(grid, the_case.fluid.liquid_density, 0.0, liquid_fraction));
}

Eigen::Matrix3d spacecraft_inertia_of_case(const Case& the_case) {
  if (the_case.spacecraft.inertia_includes_liquid) {
    return the_case.spacecraft.inertia;
  }
  const mesher::Tank tank = make_tank(the_case);
  const mesher::CutCellGrid grid = build_case_grid(the_case, tank);
  const std::vector<double> fraction =
      initial_liquid_fraction(initial_liquid(the_case, tank), tank, grid);
  return the_case.spacecraft.inertia + frozen_part_of_case(the_case, grid, fraction).inertia;
}

void check_simulation(const Case& the_case, const TableReader& read_table) {
  const mesher::Tank tank = make_tank(the_case);
  mesher::CutCellGrid grid = build_case_grid(the_case, tank);
  std::vector<double> fraction =
      initial_liquid_fraction(initial_liquid(the_case, tank), tank, grid);
  Eigen::Matrix3d inertia_sat;
  if (the_case.plant.kind == PlantKind::cfd) {
    // What plant_of_case checks before it builds the flow solver.
    const FrozenLiquid liquid = frozen_part_of_case(the_case, grid, fraction);
    inertia_sat = dry_body_of_case(the_case, liquid).inertia + liquid.inertia;
    if (the_case.pads.enabled) {
      pads_of_case(the_case, tank); // the pad strips fit their wall parts
    }
  } else {
    const PlantOfCase p = plant_of_case(the_case, tank, std::move(grid), std::move(fraction));
    inertia_sat = p.dry.inertia + p.liquid.inertia;
  }
  const double period = controller_period_of_case(the_case);
  config_of_case(the_case, period, read_table);
  controller_of_case(the_case, tank, inertia_sat, period, read_table);
}

CaseSimulation build_simulation(const Case& the_case, const TableReader& read_table) {
  const mesher::Tank tank = make_tank(the_case);
  mesher::CutCellGrid grid = build_case_grid(the_case, tank);
  std::vector<double> fraction =
      initial_liquid_fraction(initial_liquid(the_case, tank), tank, grid);
  PlantOfCase p = plant_of_case(the_case, tank, std::move(grid), std::move(fraction));
  const Eigen::Matrix3d inertia_sat = p.dry.inertia + p.liquid.inertia;

  CaseSimulation result;
  result.liquid = p.liquid;
  result.pad_names = std::move(p.pad_names);
  result.controller_period = controller_period_of_case(the_case);
  coupling::SimulationConfig config =
      config_of_case(the_case, result.controller_period, read_table);
  config.dry_body = p.loop_dry_body;
  std::vector<coupling::PadSensor> pad_sensors;
  if (!result.pad_names.empty()) {
    pad_sensors.emplace_back(pad_sensor_of_case(the_case.sensors));
  }
  std::unique_ptr<coupling::Controller> controller =
      controller_of_case(the_case, tank, inertia_sat, result.controller_period, read_table);
  result.simulation = std::make_unique<coupling::CoupledSimulation>(
      config, std::move(p.plant), std::move(controller),
      std::vector<coupling::Gyro>{coupling::Gyro(gyro_of_case(the_case.sensors))},
      std::vector<coupling::Accelerometer>{
          coupling::Accelerometer(accelerometer_of_case(the_case.sensors))},
      std::move(pad_sensors));
  return result;
}

} // namespace sloshkit::cli
