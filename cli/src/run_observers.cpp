// The observers of `slosh run` (run_observers.hpp).
#include "run_observers.hpp"

#include "sloshkit/cli/output_files.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace sloshkit::cli {

namespace fs = std::filesystem;

std::string format_seconds(double seconds) {
  char text[32];
  if (seconds < 60.0) {
    std::snprintf(text, sizeof text, "%.1f s", seconds);
  } else {
    std::snprintf(text, sizeof text, "%d min %02d s", static_cast<int>(seconds / 60.0),
                  static_cast<int>(std::fmod(seconds, 60.0)));
  }
  return text;
}

Cadence::Cadence(double interval, double now, double time_step)
    : interval_(interval), tolerance_(1e-9 * time_step) {
  if (interval_ > 0.0) {
    next_ = (std::floor(now / interval_ + 1e-9) + 1.0) * interval_;
  }
}

bool Cadence::due(double time) {
  if (!(interval_ > 0.0) || time < next_ - tolerance_) {
    return false;
  }
  next_ += interval_;
  return true;
}

CheckpointObserver::CheckpointObserver(
    std::function<void(const coupling::CoupledSimulation&)> write, Cadence cadence)
    : write_(std::move(write)), cadence_(cadence) {}

void CheckpointObserver::operator()(const coupling::CoupledSimulation& simulation) {
  if (!simulation.finished() && cadence_.due(simulation.time())) {
    write_(simulation);
  }
}

VtkObserver::VtkObserver(const coupling::CfdPlant& plant, fs::path directory, Cadence cadence,
                         const coupling::CoupledSimulation& simulation)
    : plant_(plant), directory_(std::move(directory)), cadence_(cadence) {
  write(simulation.time());
}

void VtkObserver::operator()(const coupling::CoupledSimulation& simulation) {
  if (cadence_.due(simulation.time())) {
    write(simulation.time());
  }
}

void VtkObserver::write(double time) {
  const std::string n = std::to_string(field_index_.size());
  const mesher::CutCellGrid& grid = plant_.solver().grid();
  fs::create_directories(directory_);
  write_file_atomically(directory_ / ("fields_" + n + ".vti"), [&](std::ostream& out) {
    vof::write_fields_vti(out, grid, plant_.state());
  });
  write_file_atomically(directory_ / ("interface_" + n + ".vtp"), [&](std::ostream& out) {
    vof::write_interface_vtp(out, grid, plant_.state().volume_fraction);
  });
  field_index_.push_back({time, "fields_" + n + ".vti"});
  interface_index_.push_back({time, "interface_" + n + ".vtp"});
  write_file_atomically(directory_ / "fields.pvd",
                        [&](std::ostream& out) { vof::write_pvd(out, field_index_); });
  write_file_atomically(directory_ / "interface.pvd",
                        [&](std::ostream& out) { vof::write_pvd(out, interface_index_); });
}

ProgressLine::ProgressLine(const coupling::CoupledSimulation& simulation)
    : resumed_from_(simulation.time()) {}

void ProgressLine::operator()(const coupling::CoupledSimulation& sim) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (wall - last_print_ < 0.5 && !sim.finished()) {
    return;
  }
  last_print_ = wall;
  const coupling::SimulationConfig& config = sim.config();
  const double done = (sim.time() - config.start_time) / (config.end_time - config.start_time);
  const double simulated = sim.time() - resumed_from_;
  const double eta = simulated > 0.0 ? wall * (config.end_time - sim.time()) / simulated : 0.0;
  std::fprintf(stderr, "\rslosh run: t = %.2f / %.2f s (%3.0f %%), wall %s, ETA %s    ", sim.time(),
               config.end_time, 100.0 * done, format_seconds(wall).c_str(),
               format_seconds(eta).c_str());
  std::fflush(stderr);
}

void ProgressLine::finish() const {
  std::fprintf(stderr, "\n");
}

} // namespace sloshkit::cli
