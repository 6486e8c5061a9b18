// Benchmark of the two-phase flow step (not a test): the SPICEsat tank (ASME F&D heads, D = 90 mm,
// straight length 129.5 mm, axis x), 70 % water settled under g = 9.81 m/s^2 along -z, then
// sloshing under a 1-g lateral acceleration (a_O = 9.81 m/s^2 along +y). Prints ms per step split
// by phase (VOF, momentum, Poisson), the median step, Poisson iterations, the active dt limit and
// cells x steps per second, for each spacing and thread count.
//
// With --zero-g: the SPICEsat case in orbit instead, zero g, 70 % water in
// the "both ends" state (gas slab across the middle), sigma = 0.0728 N/m, contact angle 40 deg,
// starting from rest: the capillary force, the curvature and the contact-angle model are in the
// step.
//
// Usage: vof_step_bench [--zero-g] [spacings in mm, default 3,1.5] [threads, default 1,2]
//        [steps, default 100] [small_cell_merge_fraction, default the solver's]

#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/plic.hpp"
#include "sloshkit/vof_solver/vof_advection.hpp"
#include "spicesat_bench_case.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<double> parse_list(const char* text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    values.push_back(std::stod(item));
  }
  return values;
}

// FNV-1a hash of the bits of the state: equal hashes for 1 and 2 threads (and before/after a
// refactoring) show bit-identical results.
std::uint64_t state_hash(const sloshkit::vof::FluidState& state) {
  std::uint64_t hash = 1469598103934665603ULL;
  auto add = [&hash](const std::vector<double>& values) {
    for (double value : values) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &value, sizeof bits);
      hash = (hash ^ bits) * 1099511628211ULL;
    }
  };
  add(state.volume_fraction);
  add(state.pressure);
  for (const std::vector<double>& u : state.face_velocity) {
    add(u);
  }
  return hash;
}

constexpr const char* kUsage =
    "usage: vof_step_bench [--zero-g] [spacings in mm, default 3,1.5] [threads, default 1,2] "
    "[steps, default 100] [small_cell_merge_fraction, default the solver's]\n";

int run(int argc, char** argv) {
  using namespace sloshkit;
  std::vector<const char*> positional;
  bool zero_g = false;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--zero-g") == 0) {
      zero_g = true;
    } else if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
      std::printf("%s", kUsage);
      return 0;
    } else if (argv[a][0] == '-' && argv[a][1] == '-') {
      throw std::invalid_argument(std::string("unknown option ") + argv[a]);
    } else {
      positional.push_back(argv[a]);
    }
  }
  const auto arg = [&positional](std::size_t n) {
    return n < positional.size() ? positional[n] : nullptr;
  };
  const std::vector<double> spacings = parse_list(arg(0) != nullptr ? arg(0) : "3,1.5");
  const std::vector<double> threads = parse_list(arg(1) != nullptr ? arg(1) : "1,2");
  const int steps = arg(2) != nullptr ? std::atoi(arg(2)) : 100;
  vof::SolverOptions options;
  if (arg(3) != nullptr) {
    options.small_cell_merge_fraction = std::atof(arg(3));
  }
  vof::Fluids fluids; // water and air at 20 C
  vof::FrameMotion frame;
  if (zero_g) {
    fluids.surface_tension = 0.0728;
    fluids.contact_angle = 40.0 * 3.14159265358979323846 / 180.0;
  } else {
    frame.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
    frame.origin_acceleration = Eigen::Vector3d(0.0, -9.81, 0.0); // liquid pushed toward +y
  }

  std::printf(
      "spacing_mm,cells,open_cells,threads,steps,ms_per_step,median_ms,vof_ms,momentum_ms,"
      "poisson_ms,other_ms,poisson_iterations,cells_steps_per_s,mean_dt_ms,state_hash,limit\n");
  for (double spacing_mm : spacings) {
    const mesher::CutCellGrid grid = sloshkit::bench::spicesat_bench_grid(1e-3 * spacing_mm);
    std::size_t open_cells = 0;
    for (double v : grid.open_volume_fraction) {
      open_cells += v > 0.0 ? 1 : 0;
    }
    const std::vector<double> c = zero_g ? sloshkit::bench::both_ends_fill(grid, 0.7)
                                         : sloshkit::bench::settled_fill(grid, 0.7);
    for (double thread_count : threads) {
      omp_set_num_threads(static_cast<int>(thread_count));
      vof::FlowSolver solver(grid, fluids, options);
      vof::FluidState state = solver.make_state(c);
      for (int n = 0; n < 5; ++n) {
        solver.step(state, frame, 0.005); // warm-up: the slosh gets going
      }
      vof::PhaseTimes sum;
      double dt_sum = 0.0;
      long iterations = 0;
      std::map<std::string, int> limits;
      std::vector<double> step_seconds;
      const auto start = std::chrono::steady_clock::now();
      for (int n = 0; n < steps; ++n) {
        const vof::StepReport report = solver.step(state, frame, 0.005);
        sum.vof += report.seconds.vof;
        sum.momentum += report.seconds.momentum;
        sum.poisson += report.seconds.poisson;
        sum.properties += report.seconds.properties;
        step_seconds.push_back(report.seconds.total);
        dt_sum += report.dt;
        iterations += report.poisson_iterations;
        limits[vof::to_string(report.active_limit)] += 1;
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // The median step: on a shared virtual machine a few steps that lose the core for
      // milliseconds move the mean, not the median.
      std::sort(step_seconds.begin(), step_seconds.end());
      const double median = steps > 0
                                ? 0.5 * (step_seconds[static_cast<std::size_t>((steps - 1) / 2)] +
                                         step_seconds[static_cast<std::size_t>(steps / 2)])
                                : 0.0;
      std::string limit_text;
      for (const auto& [name, count] : limits) {
        limit_text += name + " x" + std::to_string(count) + " ";
      }
      std::printf("%.2f,%zu,%zu,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.1f,%.3e,%.3f,%016llx,%s\n",
                  spacing_mm, grid.cell_count(), open_cells, static_cast<int>(thread_count), steps,
                  1e3 * wall / steps, 1e3 * median, 1e3 * sum.vof / steps,
                  1e3 * sum.momentum / steps, 1e3 * sum.poisson / steps,
                  1e3 * sum.properties / steps, static_cast<double>(iterations) / steps,
                  static_cast<double>(grid.cell_count()) * steps / wall, 1e3 * dt_sum / steps,
                  static_cast<unsigned long long>(state_hash(state)), limit_text.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::invalid_argument& e) { // std::stod / stoi on a malformed list
    std::fprintf(stderr, "vof_step_bench: bad argument (%s)\n%s", e.what(), kUsage);
    return 2;
  }
}
