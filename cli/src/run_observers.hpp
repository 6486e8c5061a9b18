#pragma once
// What `slosh run` does after each coupled step, each a small observer called with the
// simulation: the checkpoint every run.checkpoint_interval, the CFD plant's VTK fields every
// output.vtk_interval, and the progress line with the ETA on stderr.

#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/coupled_simulation.hpp"
#include "sloshkit/vof_solver/vtk_output.hpp"

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sloshkit::cli {

/// "12.3 s" below a minute, else "4 min 05 s".
std::string format_seconds(double seconds);

/// Instants at a fixed interval of simulated time, the first after the time `now` it starts from
/// (a restart continues the cadence of the uninterrupted run). `due` accepts an instant up to 1e-9
/// of a coupling step early, so that round-off in the sum of the steps does not skip one.
class Cadence {
 public:
  /// interval <= 0: never due.
  Cadence(double interval, double now, double time_step);
  bool active() const { return interval_ > 0.0; }
  /// True when `time` has reached the next instant, which then moves on by one interval.
  bool due(double time);

 private:
  double interval_;
  double tolerance_;
  double next_ = 0.0;
};

/// Calls `write` (the sealed checkpoint of checkpoint_file.hpp and the streamed files' marks) at
/// the cadence, not after the last step.
class CheckpointObserver {
 public:
  CheckpointObserver(std::function<void(const coupling::CoupledSimulation&)> write,
                     Cadence cadence);
  void operator()(const coupling::CoupledSimulation& simulation);

 private:
  std::function<void(const coupling::CoupledSimulation&)> write_;
  Cadence cadence_;
};

/// The CFD plant's fields (.vti) and PLIC interface (.vtp) into `directory` at the cadence, each
/// file atomically, the .pvd indexes rewritten after each output; output 0 when constructed.
class VtkObserver {
 public:
  VtkObserver(const coupling::CfdPlant& plant, std::filesystem::path directory, Cadence cadence,
              const coupling::CoupledSimulation& simulation);
  void operator()(const coupling::CoupledSimulation& simulation);
  std::size_t outputs() const { return field_index_.size(); }

 private:
  void write(double time);

  const coupling::CfdPlant& plant_;
  std::filesystem::path directory_;
  Cadence cadence_;
  std::vector<vof::PvdEntry> field_index_;
  std::vector<vof::PvdEntry> interface_index_;
};

/// "slosh run: t = ... / ... s (.. %), wall ..., ETA ..." on stderr, at most every 0.5 s of wall
/// time and after the last step; the ETA from the rate of this invocation (after a restart, the
/// simulated time since the checkpoint).
class ProgressLine {
 public:
  explicit ProgressLine(const coupling::CoupledSimulation& simulation);
  void operator()(const coupling::CoupledSimulation& simulation);
  /// Ends the line.
  void finish() const;

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double resumed_from_;
  double last_print_ = -1.0;
};

} // namespace sloshkit::cli
