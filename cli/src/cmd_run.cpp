// `slosh run <case> [--output DIR] [--quiet] [--restart]`: runs the coupled spacecraft / slosh
// simulation of a case (plant.kind = "cfd", "emm", "pendulum", "nonlinear_emm" or "narx") and
// writes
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
// All files appear only once the run has finished (OutputFiles); the history, sensor and pad files
// are streamed into <output>/.partial/ while it runs (record_streams.hpp) and published with the
// others, so the run's memory does not grow with its length. A progress line with the ETA goes to
// stderr while it runs. With run.checkpoint_interval > 0 the coupled state is written to
// <output>/checkpoint.txt (sealed with the case hash and a checksum, checkpoint_file.hpp) at that
// interval of simulated time, and on SIGINT/SIGTERM; `--restart` continues from it, reproducing
// the uninterrupted run exactly (same case required).
//
// run_case is the driver: build the case's simulation (case_simulation.hpp), restore the
// checkpoint with --restart (and cut the streamed files back to it), step it to the end with the
// observers of run_observers.hpp, streaming the records after each step, write the outputs and
// print the summary.
#include "batch/case_status.hpp"
#include "case_simulation.hpp"
#include "checkpoint_file.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "record_streams.hpp"
#include "run_observers.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "stop_signals.hpp"

#include <nlohmann/json.hpp>

#include <csignal>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string case_directory;
  std::string output;
  bool quiet = false;
  bool restart = false;
};

constexpr double kPascalPerPsi = 6894.757293168;

// ---------------------------------------------------------------------------------------------
// The stepping loop's failures and stops.

/// Runs `simulation` to its end time, calling `progress` after each step. Anything the modules
/// throw while stepping is a failure of the computation (exit status 3), also a
/// std::invalid_argument from a solver limit: it is rethrown as std::runtime_error with the time.
/// SIGINT or SIGTERM: `checkpoint` writes the state after the current step to `checkpoint_file`,
/// and the run stops with exit status 130 and says where the checkpoint is.
void run_to_end(coupling::CoupledSimulation& simulation, const fs::path& checkpoint_file,
                const std::function<void(const coupling::CoupledSimulation&)>& checkpoint,
                const std::function<void(const coupling::CoupledSimulation&)>& progress) {
  const StopSignals stop_signals;
  try {
    simulation.run([&](const coupling::CoupledSimulation& sim) {
      progress(sim);
      if (StopSignals::requested() != 0 && !sim.finished()) {
        checkpoint(sim);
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

/// summary.json: the program, the run's counts and peaks, the frozen liquid, the pads and the flow
/// solver's statistics.
nlohmann::ordered_json summary_json(const Case& the_case, const ProgramInfo& program,
                                    const CaseSimulation& built, std::size_t vtk_outputs) {
  const coupling::CoupledSimulation& simulation = *built.simulation;
  const coupling::SimulationSummary summary = simulation.summary();
  const coupling::FrozenLiquid& liquid = built.liquid;
  const std::vector<std::string>& pad_names = built.pad_names;
  nlohmann::ordered_json json;
  json["program"] = {{"version", program.version},
                     {"git_version", program.git_version},
                     {"openmp_threads", program.openmp_threads}};
  json["case"] = the_case.file.string();
  json["plant"] = simulation.plant().name();
  json["time_step_s"] = simulation.config().time_step;
  json["coupling_iterations"] = simulation.config().sub_iterations;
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
  if (vtk_outputs > 0) {
    json["vtk_outputs"] = vtk_outputs;
  }
  if (const auto* cfd = dynamic_cast<const coupling::CfdPlant*>(&simulation.plant())) {
    json["flow_solver"] = flow_statistics_json(cfd->flow_statistics());
  }
  return json;
}

/// Replaces `directory` with the run's outputs, the streamed record files among them, keeping
/// what this run and a batch wrote into it while it ran.
void write_outputs(const fs::path& directory, const Case& the_case, const ProgramInfo& program,
                   const CaseSimulation& built, RecordStreams& streams, std::size_t vtk_outputs) {
  OutputFiles files(directory, {"checkpoint.txt", "vtk", batch::kLogFile, batch::kStatusFile});
  stage_resolved_toml(files, the_case, program);
  streams.stage(files);
  const nlohmann::ordered_json json = summary_json(the_case, program, built, vtk_outputs);
  files.stage("summary.json", [&](std::ostream& out) { out << json.dump(2) << "\n"; });
  files.commit();
}

void print_summary(const Case& the_case, const CaseSimulation& built, const fs::path& directory) {
  const coupling::CoupledSimulation& simulation = *built.simulation;
  const coupling::SimulationSummary summary = simulation.summary();
  std::printf("slosh run: %s, plant %s, %ld steps of %g s in %s\n", the_case.file.string().c_str(),
              simulation.plant().name().c_str(), summary.steps, simulation.config().time_step,
              format_seconds(summary.wall_time).c_str());
  std::printf("  peak |F_s|     x %.4e  y %.4e  z %.4e N\n", summary.peak_slosh_force.x(),
              summary.peak_slosh_force.y(), summary.peak_slosh_force.z());
  std::printf("  peak |Gamma_s| x %.4e  y %.4e  z %.4e N m\n", summary.peak_slosh_torque.x(),
              summary.peak_slosh_torque.y(), summary.peak_slosh_torque.z());
  std::printf("  peak |Gamma_rw| x %.4e  y %.4e  z %.4e N m\n", summary.peak_wheel_torque.x(),
              summary.peak_wheel_torque.y(), summary.peak_wheel_torque.z());
  if (!built.pad_names.empty()) {
    std::printf("  peak pad pressure %.4e Pa = %.4e psi (%s at t = %.2f s)\n",
                summary.peak_pad_pressure, summary.peak_pad_pressure / kPascalPerPsi,
                summary.peak_pad >= 0
                    ? built.pad_names[static_cast<std::size_t>(summary.peak_pad)].c_str()
                    : "none",
                summary.peak_pad_time);
  }
  if (const auto* cfd = dynamic_cast<const coupling::CfdPlant*>(&simulation.plant())) {
    print_flow_statistics(cfd->flow_statistics());
  }
  std::printf("  angular momentum drift %.3e (relative)\n", summary.peak_angular_momentum_drift);
  std::printf("  outputs in %s\n", directory.string().c_str());
}

void run_case(const RunOptions& options) {
  const Case the_case = load_case(options.case_directory);
  const ProgramInfo program = prepare_program(the_case);
  CaseSimulation built = build_simulation(the_case, read_table_file);
  coupling::CoupledSimulation& simulation = *built.simulation;

  const fs::path directory = output_directory(the_case, options.output);
  const OutputLock output_lock(directory);
  const fs::path checkpoint_file = directory / "checkpoint.txt";
  const std::string case_hash = resolved_case_hash(the_case);
  RecordStreams streams(directory, built);
  if (options.restart) {
    streams.resume(read_checkpoint_file(checkpoint_file, case_hash, simulation));
  } else {
    streams.start();
  }
  // The records go to their files after every step, so the simulation holds at most one step's.
  const auto stream_records = [&] { streams.append(simulation.take_records()); };
  const auto write_checkpoint = [&](const coupling::CoupledSimulation& sim) {
    stream_records();
    write_checkpoint_file(checkpoint_file, case_hash, sim, streams.flush());
  };

  const double dt = the_case.run.dt_max;
  CheckpointObserver checkpoints(write_checkpoint,
                                 Cadence(the_case.run.checkpoint_interval, simulation.time(), dt));
  std::optional<VtkObserver> vtk;
  const auto* cfd = dynamic_cast<const coupling::CfdPlant*>(&simulation.plant());
  if (cfd != nullptr && the_case.output.vtk_interval > 0.0) {
    vtk.emplace(*cfd, directory / "vtk",
                Cadence(the_case.output.vtk_interval, simulation.time(), dt), simulation);
  }
  ProgressLine progress(simulation);
  run_to_end(simulation, checkpoint_file, write_checkpoint,
             [&](const coupling::CoupledSimulation& sim) {
               stream_records();
               checkpoints(sim);
               if (vtk) {
                 (*vtk)(sim);
               }
               if (!options.quiet) {
                 progress(sim);
               }
             });
  if (!options.quiet) {
    progress.finish();
  }
  stream_records(); // the final state's row, recorded after the last step

  write_outputs(directory, the_case, program, built, streams, vtk ? vtk->outputs() : 0);
  print_summary(the_case, built, directory);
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
