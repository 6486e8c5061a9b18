// `slosh run <case> [--output DIR] [--quiet] [--restart]`: runs the coupled spacecraft / slosh
// simulation of a case (plant.kind = "cfd", "emm", "pendulum" or "nonlinear_emm") and writes
//   resolved.toml          the case with defaults, program version and thread count
//   history.csv            one row per output.history_interval (columns: docs/coupling.md)
//   sensors/gyro.csv, sensors/accelerometer.csv   timestamped sensor samples
//   pads.csv, sensors/pads.csv   CFD plant with [pads]: each pad's mean wall pressure relative to
//                          its tare at the history instants, and the 12-bit pad sensor readings
//   summary.json           peak |F_s|, |Gamma_s|, |Gamma_rw| per axis, peak pad pressure (Pa and
//                          psi), momentum drift, wall time
//   vtk/fields_<n>.vti, vtk/interface_<n>.vtp, vtk/fields.pvd, vtk/interface.pvd
//                          CFD plant with output.vtk_interval > 0: the fluid fields and the PLIC
//                          interface every vtk_interval of simulated time (written during the run,
//                          each file atomically; the .pvd indexes are rewritten after each output)
// All files appear only once the run has finished (OutputFiles); a progress line with the ETA goes
// to stderr while it runs. With run.checkpoint_interval > 0 the coupled state is written to
// <output>/checkpoint.txt (sealed with the case hash and a checksum, checkpoint_file.hpp) at that
// interval of simulated time, and on SIGINT/SIGTERM; `--restart` continues from it, reproducing
// the uninterrupted run exactly (same case required).
//
// The frozen liquid (m_l, r_c0, J_l0 about O) is integrated from the case's initial liquid on its
// cut-cell grid. The dry body follows from [spacecraft]: with inertia_includes_liquid the given
// inertia is I_sat and I_d = I_sat - J_l0; without dry_com_offset the dry centre of mass is placed
// so that O is the wet centre of mass (m_d r_d + m_l r_c0 = 0). The CFD plant
// (coupling/cfd_plant.hpp) solves the case's tank grid ([grid], [tank]) from the initial liquid
// fraction of [initial] with the fluids of [fluid]; its frozen part is the whole fluid (liquid and
// gas) and replaces the liquid above; run.cfl is the flow solver's advective Courant limit,
// run.dt_max the coupling step (the flow solver sub-cycles within it).
#include "batch/case_status.hpp"
#include "case_pads.hpp"
#include "checkpoint_file.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "model_file.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/coupling/emm_plant.hpp"
#include "sloshkit/coupling/nonlinear_emm_plant.hpp"
#include "sloshkit/coupling/spring_mass_plant.hpp"
#include "sloshkit/vof_solver/pad_pressures.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vtk_output.hpp"
#include "stop_signals.hpp"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;
using coupling::FrozenLiquid;

struct RunOptions {
  std::string case_directory;
  std::string output;
  bool quiet = false;
  bool restart = false;
};

// ---------------------------------------------------------------------------------------------
// Tables (CSV); the model files (TOML) are read in model_file.cpp.

coupling::VectorTable read_table_file(const fs::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open " + what + " file " + file.string());
  }
  try {
    return coupling::read_vector_table_csv(in, file.string());
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

// ---------------------------------------------------------------------------------------------
// The spacecraft of the case.

/// The case's initial liquid frozen at rest: mass, centre and inertia about O, summed over the
/// cut cells (each cell's liquid as a point mass at the cell centre plus its own h^2/6 inertia).
FrozenLiquid frozen_liquid_of_case(const Case& the_case) {
  const mesher::Tank tank = make_tank(the_case);
  const mesher::CutCellGrid grid = build_case_grid(the_case, tank);
  const InitialLiquid liquid = initial_liquid(the_case, tank);
  const std::vector<double> fraction = initial_liquid_fraction(liquid, tank, grid);
  const double h = grid.spacing;
  const double rho = the_case.fluid.liquid_density;
  FrozenLiquid frozen;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t cell = grid.cell_index(i, j, k);
        const double m = rho * fraction[cell] * grid.open_volume_fraction[cell] * h * h * h;
        if (m == 0.0) {
          continue;
        }
        const Eigen::Vector3d r = grid.origin + h * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        frozen.mass += m;
        first_moment += m * r;
        frozen.inertia += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()) +
                          m * h * h / 6.0 * Eigen::Matrix3d::Identity();
      }
    }
  }
  if (frozen.mass > 0.0) {
    frozen.centre = first_moment / frozen.mass;
  }
  return frozen;
}

/// The dry structure from [spacecraft] and the frozen liquid (see the file comment).
coupling::DryBody dry_body_of_case(const Case& the_case, const FrozenLiquid& liquid) {
  const SpacecraftSpec& s = the_case.spacecraft;
  coupling::DryBody dry;
  dry.mass = s.mass;
  dry.inertia = s.inertia_includes_liquid ? Eigen::Matrix3d(s.inertia - liquid.inertia) : s.inertia;
  dry.centre_of_mass =
      s.dry_com_offset ? *s.dry_com_offset : Eigen::Vector3d(-liquid.mass / s.mass * liquid.centre);
  if (dry.inertia.eigenvalues().real().minCoeff() <= 0.0) {
    throw InputError(the_case.file.string() +
                     ": spacecraft.inertia minus the frozen liquid's inertia J_l0 is not positive "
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

constexpr double kPascalPerPsi = 6894.757293168;

/// The CFD plant of the case: the tank's cut-cell grid, the initial liquid fraction, the fluids,
/// and the pads of [pads] when enabled.
std::unique_ptr<coupling::CfdPlant> cfd_plant_of_case(const Case& the_case) {
  const mesher::Tank tank = make_tank(the_case);
  mesher::CutCellGrid grid = build_case_grid(the_case, tank);
  std::vector<double> fraction =
      initial_liquid_fraction(initial_liquid(the_case, tank), tank, grid);
  const FluidSpec& f = the_case.fluid;
  vof::Fluids fluids;
  fluids.liquid_density = f.liquid_density;
  fluids.gas_density = f.gas_density;
  fluids.liquid_viscosity = f.liquid_viscosity;
  fluids.gas_viscosity = f.gas_viscosity;
  fluids.surface_tension = f.surface_tension;
  fluids.contact_angle = f.contact_angle_deg * 3.14159265358979323846 / 180.0;
  vof::SolverOptions solver_options;
  solver_options.advective_cfl = the_case.run.cfl;
  // The pressure solve is the solver default: multigrid CG, with a flagged CHOLMOD fallback
  // (docs/pressure_poisson.md, "Robustness in the coupled run").
  try {
    std::optional<vof::PadSampler> pads;
    if (the_case.pads.enabled) {
      pads.emplace(grid, tank, pads_of_case(the_case, tank));
    }
    auto plant = std::make_unique<coupling::CfdPlant>(
        vof::FlowSolver(std::move(grid), fluids, solver_options), std::move(fraction));
    if (pads) {
      plant->set_pads(std::move(*pads));
    }
    return plant;
  } catch (const std::invalid_argument& e) {
    throw InputError(the_case.file.string() + ": " + e.what());
  }
}

coupling::PidGains gains_of_case(const ControllerSpec& c, const Eigen::Matrix3d& inertia) {
  const bool integral = c.kind == ControllerKind::pid || c.kind == ControllerKind::pid_slosh_comp;
  if (c.tuning == ControllerTuning::gains) {
    return {c.kp, c.kd, integral ? c.ki : Eigen::Vector3d(Eigen::Vector3d::Zero())};
  }
  return coupling::place_poles(inertia, c.natural_frequency, c.damping_ratio,
                               integral ? c.integral_pole_ratio : 0.0);
}

std::unique_ptr<coupling::Controller>
controller_of_case(const Case& the_case, const Eigen::Matrix3d& inertia, double controller_period) {
  const ExcitationSpec& e = the_case.excitation;
  switch (e.kind) {
  case ExcitationKind::none:
  case ExcitationKind::prescribed_rate:
    return std::make_unique<coupling::OpenLoopController>(
        [](double) { return Eigen::Vector3d(Eigen::Vector3d::Zero()); });
  case ExcitationKind::bang_stop_bang: {
    const Eigen::Vector3d mask = axis_mask(e.axes);
    coupling::BangStopBang slew;
    slew.torque = e.torque;
    slew.duration = e.t_dur.value_or(0.0);
    slew.dwell = e.t_dwell.value_or(0.0);
    slew.start_time = e.start;
    slew.axes = {mask.x() > 0.0, mask.y() > 0.0, mask.z() > 0.0};
    slew.validate();
    return std::make_unique<coupling::OpenLoopController>([slew](double t) { return slew.at(t); });
  }
  case ExcitationKind::table: {
    coupling::VectorTable rows = read_table_file(e.table_file, "excitation.table_file");
    try {
      const coupling::TorqueTable table(std::move(rows.times), std::move(rows.values));
      return std::make_unique<coupling::OpenLoopController>(
          [table](double t) { return table.at(t); });
    } catch (const std::invalid_argument& error) {
      throw InputError(e.table_file.string() + ": " + error.what());
    }
  }
  case ExcitationKind::closed_loop:
    break;
  }
  const ControllerSpec& c = the_case.controller;
  if (c.kind == ControllerKind::open_loop) {
    return std::make_unique<coupling::OpenLoopController>(
        [](double) { return Eigen::Vector3d(Eigen::Vector3d::Zero()); });
  }
  const coupling::PidGains gains = gains_of_case(c, inertia);
  const Eigen::Quaterniond target = coupling::from_rotation_vector(c.target_attitude);
  if (c.kind == ControllerKind::pid_slosh_comp) {
    if (c.governor) {
      throw InputError(the_case.file.string() +
                       ": controller.governor = true with controller.kind = \"pid_slosh_comp\" is "
                       "not available; use pd or pid with the governor");
    }
    return std::make_unique<coupling::SloshCompensatedController>(gains, target,
                                                                  read_emm_model(c.emm_model_file));
  }
  if (c.governor) {
    coupling::ReferenceGovernorParams p;
    p.torque_limit = c.governor_max_torque;
    p.sample_period = controller_period;
    p.inertia_diagonal = inertia.diagonal();
    if (the_case.spacecraft.wheel_model == WheelModel::ideal) {
      // A filter much faster than any attitude loop stands for the ideal wheel in the prediction.
      p.wheel_filter = {0.0, 1e4, 200.0, 1e4};
    }
    if (the_case.pads.enabled) {
      // The pad-pressure bound acts on the frozen-liquid proxy at the pad centres
      // (coupling/controller.hpp), with any plant.
      const mesher::Tank tank = make_tank(the_case);
      std::vector<Eigen::Vector3d> centres;
      for (const vof::PadPatch& pad : pads_of_case(the_case, tank)) {
        centres.push_back(vof::surface_position(tank, pad.centre));
      }
      p.pad_pressure_bound = c.governor_max_pad_pressure;
      p.pad_pressure_gains = coupling::frozen_liquid_pad_gains(centres, tank.spec().centre,
                                                               the_case.fluid.liquid_density);
    }
    return std::make_unique<coupling::ReferenceGovernor>(gains, target, p);
  }
  return std::make_unique<coupling::AttitudePidController>(gains, target);
}

// ---------------------------------------------------------------------------------------------

std::string format_seconds(double s) {
  char text[32];
  if (s < 60.0) {
    std::snprintf(text, sizeof text, "%.1f s", s);
  } else {
    std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(s / 60.0),
                  static_cast<int>(std::fmod(s, 60.0)));
  }
  return text;
}

// ---------------------------------------------------------------------------------------------
// The stepping loop's failures and stops.

/// Runs `simulation` to its end time, calling `progress` after each step. Anything the modules
/// throw while stepping is a failure of the computation (exit status 3), also a
/// std::invalid_argument from a solver limit: it is rethrown as std::runtime_error with the time.
/// SIGINT or SIGTERM: the state after the current step goes to `checkpoint_file`, and the run
/// stops with exit status 130 and says where the checkpoint is.
void run_to_end(coupling::CoupledSimulation& simulation, const fs::path& checkpoint_file,
                const std::string& case_hash,
                const std::function<void(const coupling::CoupledSimulation&)>& progress) {
  const StopSignals stop_signals;
  try {
    simulation.run([&](const coupling::CoupledSimulation& sim) {
      progress(sim);
      if (StopSignals::requested() != 0 && !sim.finished()) {
        write_checkpoint_file(checkpoint_file, case_hash, sim);
        char text[64];
        std::snprintf(text, sizeof text, " at t = %.6g s", sim.time());
        throw CLI::RuntimeError(std::string("\nslosh run: stopped by ") +
                                    (StopSignals::requested() == SIGINT ? "SIGINT" : "SIGTERM") +
                                    text + "; the state is in " + checkpoint_file.string() +
                                    " (continue with --restart)",
                                130);
      }
    });
  } catch (const std::invalid_argument& e) {
    char text[64];
    std::snprintf(text, sizeof text, "at t = %.6g s: ", simulation.time());
    throw std::runtime_error(text + std::string(e.what()));
  }
}

nlohmann::ordered_json vector_json(const Eigen::Vector3d& v) {
  return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}};
}

/// The flow steps of a CFD run for summary.json: count, dt, the limits that set it, time per step.
nlohmann::ordered_json flow_statistics_json(const coupling::FlowStepStatistics& s) {
  nlohmann::ordered_json bound_by;
  for (std::size_t limit = 0; limit < s.bound_by.size(); ++limit) {
    bound_by[vof::to_string(static_cast<vof::TimeStepLimit>(limit))] = s.bound_by[limit];
  }
  return {{"steps", s.steps},
          {"computed_steps", s.computed_steps},
          {"mean_dt_s", s.mean_dt()},
          {"min_dt_s", s.steps > 0 ? s.min_dt : 0.0},
          {"steps_bound_by", bound_by},
          {"seconds_per_computed_step",
           s.computed_steps > 0 ? s.solver_seconds / static_cast<double>(s.computed_steps) : 0.0}};
}

/// The same on the terminal: e.g. "flow steps 1600 (3200 computed), dt mean 5.00 ms, min 4.80 ms,
/// set by: caller maximum 96 %, advective CFL 4 %; 12.1 ms per computed step".
void print_flow_statistics(const coupling::FlowStepStatistics& s) {
  std::printf("  flow steps %ld (%ld computed), dt mean %.3g ms, min %.3g ms, set by:", s.steps,
              s.computed_steps, 1e3 * s.mean_dt(), s.steps > 0 ? 1e3 * s.min_dt : 0.0);
  const char* separator = " ";
  for (std::size_t limit = 0; limit < s.bound_by.size(); ++limit) {
    if (s.bound_by[limit] > 0) {
      std::printf("%s%s %.0f %%", separator, vof::to_string(static_cast<vof::TimeStepLimit>(limit)),
                  100.0 * static_cast<double>(s.bound_by[limit]) / static_cast<double>(s.steps));
      separator = ", ";
    }
  }
  std::printf("; %.3g ms per computed step\n",
              s.computed_steps > 0 ? 1e3 * s.solver_seconds / static_cast<double>(s.computed_steps)
                                   : 0.0);
}

void run_case(const RunOptions& options) {
  const Case the_case = load_case(options.case_directory);
  const ProgramInfo program = prepare_program(the_case);

  std::unique_ptr<coupling::SloshPlant> plant;
  if (the_case.plant.kind == PlantKind::cfd) {
    plant = cfd_plant_of_case(the_case);
  }
  const FrozenLiquid liquid = plant ? plant->frozen_liquid() : frozen_liquid_of_case(the_case);
  const coupling::DryBody dry = dry_body_of_case(the_case, liquid);

  coupling::SimulationConfig config;
  if (the_case.plant.kind == PlantKind::cfd) {
    config.dry_body = dry;
  } else if (the_case.plant.kind == PlantKind::emm) {
    plant = std::make_unique<coupling::EmmPlant>(read_emm_model(the_case.plant.model_file), liquid);
    config.dry_body = dry;
  } else if (the_case.plant.kind == PlantKind::nonlinear_emm) {
    try {
      plant = std::make_unique<coupling::NonlinearEmmPlant>(
          read_nonlinear_emm_model(the_case.plant.model_file));
    } catch (const std::invalid_argument& e) {
      throw InputError(the_case.plant.model_file.string() + ": " + e.what());
    }
    config.dry_body = add_rigid_liquid(dry, liquid, plant->frozen_liquid());
  } else {
    coupling::SpringMassParams p =
        read_pendulum_model(the_case.plant.model_file, the_case.tank.centre_from_cog);
    try {
      plant = std::make_unique<coupling::SpringMassPlant>(p);
    } catch (const std::invalid_argument& e) {
      throw InputError(the_case.plant.model_file.string() + ": " + e.what());
    }
    if (p.mass > liquid.mass) {
      throw InputError(the_case.plant.model_file.string() + ": mass " + std::to_string(p.mass) +
                       " kg exceeds the liquid mass " + std::to_string(liquid.mass) + " kg");
    }
    config.dry_body = add_rigid_liquid(dry, liquid, plant->frozen_liquid());
  }
  const Eigen::Matrix3d inertia_sat = dry.inertia + liquid.inertia;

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
  config.history_interval =
      std::max(1, static_cast<int>(std::lround(the_case.output.history_interval / dt)));

  const SensorsSpec& sensors = the_case.sensors;
  coupling::GyroParams gyro;
  gyro.rate = sensors.gyro_rate;
  gyro.angle_random_walk = sensors.gyro_angle_random_walk;
  gyro.bias_instability = sensors.gyro_rate_random_walk;
  gyro.seed = static_cast<std::uint64_t>(sensors.noise_seed);
  coupling::AccelerometerParams accelerometer;
  accelerometer.rate = sensors.accelerometer_rate;
  accelerometer.mounting_point = sensors.accelerometer_position;
  accelerometer.noise_density = sensors.accelerometer_noise / std::sqrt(sensors.accelerometer_rate);
  accelerometer.seed = static_cast<std::uint64_t>(sensors.noise_seed) + 1;
  // The controller runs at the gyro rate on the gyro's latest sample.
  const bool closed_loop = the_case.excitation.kind == ExcitationKind::closed_loop;
  const double controller_period = std::max(dt, 1.0 / sensors.gyro_rate);
  if (closed_loop) {
    config.control_gyro = 0;
    config.controller_period = controller_period;
  }
  if (the_case.excitation.kind == ExcitationKind::prescribed_rate) {
    coupling::VectorTable rows =
        read_table_file(the_case.excitation.table_file, "excitation.table_file");
    try {
      config.prescribed_rate.emplace(std::move(rows.times), std::move(rows.values));
    } catch (const std::invalid_argument& e) {
      throw InputError(the_case.excitation.table_file.string() + ": " + e.what());
    }
  }

  // Pads: names from the layout, in the plant's order; the LSS sensor reads them.
  std::vector<std::string> pad_names;
  std::vector<coupling::PadSensor> pad_sensors;
  if (!plant->pad_pressures().empty()) {
    for (const vof::PadPatch& pad : pads_of_case(the_case, make_tank(the_case))) {
      pad_names.push_back(pad.name);
    }
    coupling::PadSensorParams pad_sensor;
    pad_sensor.rate = sensors.pad_rate;
    pad_sensor.full_scale = sensors.pad_full_scale;
    pad_sensor.resolution_bits = sensors.pad_resolution_bits;
    pad_sensor.activation_threshold = sensors.pad_threshold;
    pad_sensor.noise = sensors.pad_noise;
    pad_sensor.seed = static_cast<std::uint64_t>(sensors.noise_seed) + 2;
    pad_sensors.emplace_back(pad_sensor);
  }

  coupling::CoupledSimulation simulation(
      config, std::move(plant), controller_of_case(the_case, inertia_sat, controller_period),
      {coupling::Gyro(gyro)}, {coupling::Accelerometer(accelerometer)}, std::move(pad_sensors));

  const fs::path directory = output_directory(the_case, options.output);
  const OutputLock output_lock(directory);
  const fs::path checkpoint_file = directory / "checkpoint.txt";
  const std::string case_hash = resolved_case_hash(the_case);
  if (options.restart) {
    read_checkpoint_file(checkpoint_file, case_hash, simulation);
  }
  const double interval = the_case.run.checkpoint_interval;
  double next_checkpoint =
      interval > 0.0 ? (std::floor(simulation.time() / interval + 1e-9) + 1.0) * interval : 0.0;

  // VTK fields of the CFD plant during the run (output.vtk_interval > 0), output 0 at the start.
  const auto* cfd = dynamic_cast<const coupling::CfdPlant*>(&simulation.plant());
  const double vtk_interval = cfd != nullptr ? the_case.output.vtk_interval : 0.0;
  const fs::path vtk_directory = directory / "vtk";
  std::vector<vof::PvdEntry> field_index;
  std::vector<vof::PvdEntry> interface_index;
  double next_vtk = 0.0;
  const auto write_vtk = [&](const coupling::CoupledSimulation& sim) {
    const std::string n = std::to_string(field_index.size());
    const mesher::CutCellGrid& grid = cfd->solver().grid();
    fs::create_directories(vtk_directory);
    write_file_atomically(vtk_directory / ("fields_" + n + ".vti"), [&](std::ostream& out) {
      vof::write_fields_vti(out, grid, cfd->state());
    });
    write_file_atomically(vtk_directory / ("interface_" + n + ".vtp"), [&](std::ostream& out) {
      vof::write_interface_vtp(out, grid, cfd->state().volume_fraction);
    });
    field_index.push_back({sim.time(), "fields_" + n + ".vti"});
    interface_index.push_back({sim.time(), "interface_" + n + ".vtp"});
    write_file_atomically(vtk_directory / "fields.pvd",
                          [&](std::ostream& out) { vof::write_pvd(out, field_index); });
    write_file_atomically(vtk_directory / "interface.pvd",
                          [&](std::ostream& out) { vof::write_pvd(out, interface_index); });
  };
  if (vtk_interval > 0.0) {
    next_vtk = (std::floor(simulation.time() / vtk_interval + 1e-9) + 1.0) * vtk_interval;
    write_vtk(simulation);
  }

  const double resumed_from = simulation.time();
  const auto start = std::chrono::steady_clock::now();
  double last_print = -1.0;
  run_to_end(simulation, checkpoint_file, case_hash, [&](const coupling::CoupledSimulation& sim) {
    if (interval > 0.0 && sim.time() >= next_checkpoint - 1e-9 * dt && !sim.finished()) {
      write_checkpoint_file(checkpoint_file, case_hash, sim);
      next_checkpoint += interval;
    }
    if (vtk_interval > 0.0 && sim.time() >= next_vtk - 1e-9 * dt) {
      write_vtk(sim);
      next_vtk += vtk_interval;
    }
    if (options.quiet) {
      return;
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (wall - last_print < 0.5 && !sim.finished()) {
      return;
    }
    last_print = wall;
    const double done = (sim.time() - config.start_time) / (config.end_time - config.start_time);
    // The rate of this invocation: after --restart, the simulated time since the checkpoint.
    const double simulated = sim.time() - resumed_from;
    const double eta = simulated > 0.0 ? wall * (config.end_time - sim.time()) / simulated : 0.0;
    std::fprintf(stderr, "\rslosh run: t = %.2f / %.2f s (%3.0f %%), wall %s, ETA %s    ",
                 sim.time(), config.end_time, 100.0 * done, format_seconds(wall).c_str(),
                 format_seconds(eta).c_str());
    std::fflush(stderr);
  });
  if (!options.quiet) {
    std::fprintf(stderr, "\n");
  }
  const coupling::SimulationSummary summary = simulation.summary();

  // out/ is replaced as a whole, keeping what this run and a batch wrote into it while it ran.
  OutputFiles files(directory, {"checkpoint.txt", "vtk", batch::kLogFile, batch::kStatusFile});
  stage_resolved_toml(files, the_case, program);
  files.stage("history.csv",
              [&](std::ostream& out) { coupling::write_history_csv(out, simulation.history()); });
  files.stage("sensors/gyro.csv", [&](std::ostream& out) {
    coupling::write_sensor_csv(out, simulation.gyros()[0].samples(), "omega", "rad/s");
  });
  files.stage("sensors/accelerometer.csv", [&](std::ostream& out) {
    coupling::write_sensor_csv(out, simulation.accelerometers()[0].samples(), "specific_force",
                               "m/s^2");
  });
  if (!pad_names.empty()) {
    files.stage("pads.csv", [&](std::ostream& out) {
      coupling::write_pad_csv(out, simulation.pad_history(), pad_names);
    });
    files.stage("sensors/pads.csv", [&](std::ostream& out) {
      coupling::write_pad_csv(out, simulation.pad_sensors()[0].samples(), pad_names);
    });
  }
  nlohmann::ordered_json json;
  json["program"] = {{"version", program.version},
                     {"git_version", program.git_version},
                     {"openmp_threads", program.openmp_threads}};
  json["case"] = the_case.file.string();
  json["plant"] = simulation.plant().name();
  json["time_step_s"] = dt;
  json["coupling_iterations"] = config.sub_iterations;
  json["steps"] = summary.steps;
  json["plant_steps"] = summary.plant_steps;
  json["final_time_s"] = summary.final_time;
  json["wall_time_s"] = summary.wall_time;
  json["peak_slosh_force_N"] = vector_json(summary.peak_slosh_force);
  json["peak_slosh_torque_Nm"] = vector_json(summary.peak_slosh_torque);
  json["peak_wheel_torque_Nm"] = vector_json(summary.peak_wheel_torque);
  json["angular_momentum_drift_relative"] = summary.peak_angular_momentum_drift;
  json["frozen_liquid"] = {{"mass_kg", liquid.mass},
                           {"centre_m", vector_json(liquid.centre)},
                           {"inertia_about_origin_kg_m2",
                            {{liquid.inertia(0, 0), liquid.inertia(0, 1), liquid.inertia(0, 2)},
                             {liquid.inertia(1, 0), liquid.inertia(1, 1), liquid.inertia(1, 2)},
                             {liquid.inertia(2, 0), liquid.inertia(2, 1), liquid.inertia(2, 2)}}}};
  if (pad_names.empty()) {
    json["pad_pressure"] = "not computed (pads need the CFD plant and pads.enabled = true)";
  } else {
    json["peak_pad_pressure_Pa"] = summary.peak_pad_pressure;
    json["peak_pad_pressure_psi"] = summary.peak_pad_pressure / kPascalPerPsi;
    json["pad_pressure"] = {
        {"pads", pad_names.size()},
        {"peak_Pa", summary.peak_pad_pressure},
        {"peak_psi", summary.peak_pad_pressure / kPascalPerPsi},
        {"peak_pad", summary.peak_pad >= 0 ? pad_names[static_cast<std::size_t>(summary.peak_pad)]
                                           : std::string("none")},
        {"peak_time_s", summary.peak_pad_time},
        {"definition", "max over pads and time of |mean wall pressure - tare|; tare: the reading "
                       "after the first step"}};
  }
  if (vtk_interval > 0.0) {
    json["vtk_outputs"] = field_index.size();
  }
  if (cfd != nullptr) {
    json["flow_solver"] = flow_statistics_json(cfd->flow_statistics());
  }
  files.stage("summary.json", [&](std::ostream& out) { out << json.dump(2) << "\n"; });
  files.commit();

  std::printf("slosh run: %s, plant %s, %ld steps of %g s in %s\n", the_case.file.string().c_str(),
              simulation.plant().name().c_str(), summary.steps, dt,
              format_seconds(summary.wall_time).c_str());
  std::printf("  peak |F_s|     x %.4e  y %.4e  z %.4e N\n", summary.peak_slosh_force.x(),
              summary.peak_slosh_force.y(), summary.peak_slosh_force.z());
  std::printf("  peak |Gamma_s| x %.4e  y %.4e  z %.4e N m\n", summary.peak_slosh_torque.x(),
              summary.peak_slosh_torque.y(), summary.peak_slosh_torque.z());
  std::printf("  peak |Gamma_rw| x %.4e  y %.4e  z %.4e N m\n", summary.peak_wheel_torque.x(),
              summary.peak_wheel_torque.y(), summary.peak_wheel_torque.z());
  if (!pad_names.empty()) {
    std::printf("  peak pad pressure %.4e Pa = %.4e psi (%s at t = %.2f s)\n",
                summary.peak_pad_pressure, summary.peak_pad_pressure / kPascalPerPsi,
                summary.peak_pad >= 0
                    ? pad_names[static_cast<std::size_t>(summary.peak_pad)].c_str()
                    : "none",
                summary.peak_pad_time);
  }
  if (cfd != nullptr) {
    print_flow_statistics(cfd->flow_statistics());
  }
  std::printf("  angular momentum drift %.3e (relative)\n", summary.peak_angular_momentum_drift);
  std::printf("  outputs in %s\n", directory.string().c_str());
}

} // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Run the coupled spacecraft / slosh simulation of a case (plant cfd, emm or pendulum)");
  command->add_option("case", options->case_directory, "case directory (holding case.toml)")
      ->required();
  command->add_option("--output", options->output, "output directory (default: output.directory)");
  command->add_flag("--quiet", options->quiet, "no progress line");
  command->add_flag(
      "--restart", options->restart,
      "continue from <output>/checkpoint.txt (written every run.checkpoint_interval)");
  command->callback([options] { run_case(*options); });
}

} // namespace sloshkit::cli
