// The grid-convergence table of the CFD slosh loads (bench/grid_convergence.sh runs the cases):
// per grid, coarse to fine, the peak |F_s| and |Gamma_s| after 5 s, the noise ratio (RMS above
// 5 Hz over RMS below, identify/spectrum.hpp) of F_s,y, F_s,z and Gamma_s,x, the relative RMS
// difference of the histories low-passed at 2 Hz (identify/low_pass.hpp) to the next finer grid,
// the observed order of those differences, and the wall time of the run.
//
// For grids h_1 > h_2 > h_3 with differences e_12 = |f_1 - f_2| and e_23 = |f_2 - f_3| of a
// quantity converging as f_h = f + C h^p, e_12 / e_23 = (h_1^p - h_2^p) / (h_2^p - h_3^p), solved
// for p by bisection (Roache, Verification and Validation in Computational Science and
// Engineering, 1998, sec. 5.4, for unequal refinement ratios).
//
//   grid_convergence_table 6=STUDY/h6/out/history.csv 4.5=... 3=...

#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/low_pass.hpp"
#include "sloshkit/identify/spectrum.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace identify = sloshkit::identify;

constexpr double kPeakAfter = 5.0;     // s: the start-up of the slew left out of the peaks
constexpr double kNoiseCutoff = 5.0;   // Hz: above every slosh mode of the tank (about 0.3 Hz)
constexpr double kCompareCutoff = 2.0; // Hz: the band the models are fitted in

struct Grid {
  double cell_size_mm = 0.0;
  identify::Dataset history;
  double wall_time = NAN;
  long flow_steps = 0;
};

Grid read_grid(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos) {
    throw std::invalid_argument("expected CELL_SIZE_MM=HISTORY.csv, got " + argument);
  }
  Grid grid;
  grid.cell_size_mm = std::stod(argument.substr(0, equals));
  const fs::path path = argument.substr(equals + 1);
  std::ifstream in(path);
  if (!in) {
    throw std::invalid_argument("cannot open " + path.string());
  }
  grid.history = identify::read_history_csv(in, path.string());
  std::ifstream summary_file(path.parent_path() / "summary.json");
  if (summary_file) {
    const nlohmann::json summary = nlohmann::json::parse(summary_file);
    grid.wall_time = summary.at("wall_time_s").get<double>();
    grid.flow_steps = summary.at("flow_solver").at("steps").get<long>();
  }
  return grid;
}

Eigen::VectorXd after(const Grid& grid, const std::string& column, double from) {
  const Eigen::VectorXd t = grid.history.column("time");
  const Eigen::VectorXd x = grid.history.column(column);
  Eigen::Index first = 0;
  while (first < t.size() && t(first) < from) {
    ++first;
  }
  return x.tail(t.size() - first);
}

double peak_magnitude_after(const Grid& grid, const std::string& stem) {
  const Eigen::VectorXd x = after(grid, stem + "_x", kPeakAfter);
  const Eigen::VectorXd y = after(grid, stem + "_y", kPeakAfter);
  const Eigen::VectorXd z = after(grid, stem + "_z", kPeakAfter);
  return (x.array().square() + y.array().square() + z.array().square()).sqrt().maxCoeff();
}

double noise_ratio(const Grid& grid, const std::string& column, double dt) {
  identify::SpectrumOptions options;
  options.cutoff_frequency = kNoiseCutoff;
  return identify::amplitude_spectrum(after(grid, column, kPeakAfter), dt, options).noise_ratio();
}

// The columns low-passed at 2 Hz over the common samples of two histories (same clock).
double relative_rms_difference(const Grid& coarse, const Grid& fine,
                               const std::vector<std::string>& columns, double dt) {
  const Eigen::Index n = std::min(coarse.history.samples(), fine.history.samples());
  double difference = 0.0, reference = 0.0;
  for (const std::string& column : columns) {
    const Eigen::VectorXd a =
        identify::zero_phase_low_pass(coarse.history.column(column).head(n), dt, kCompareCutoff);
    const Eigen::VectorXd b =
        identify::zero_phase_low_pass(fine.history.column(column).head(n), dt, kCompareCutoff);
    difference += (a - b).squaredNorm();
    reference += b.squaredNorm();
  }
  return std::sqrt(difference / reference);
}

std::optional<double> observed_order(double h1, double h2, double h3, double e12, double e23) {
  auto residual = [&](double p) {
    return (std::pow(h1, p) - std::pow(h2, p)) / (std::pow(h2, p) - std::pow(h3, p)) - e12 / e23;
  };
  double low = 0.01, high = 8.0;
  if (!(residual(low) * residual(high) < 0.0)) {
    return std::nullopt; // not converging (or faster than 8th order)
  }
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double middle = 0.5 * (low + high);
    (residual(low) * residual(middle) <= 0.0 ? high : low) = middle;
  }
  return 0.5 * (low + high);
}

void print_table(const std::vector<Grid>& grids) {
  const double dt = identify::uniform_time_step(grids.front().history.column("time"),
                                                grids.front().history.source);
  const std::vector<std::string> torque{"gamma_s_x", "gamma_s_y", "gamma_s_z"};
  const std::vector<std::string> force{"force_s_x", "force_s_y", "force_s_z"};
  std::vector<double> torque_x_difference, torque_difference, force_difference;
  for (std::size_t g = 0; g + 1 < grids.size(); ++g) {
    torque_x_difference.push_back(
        relative_rms_difference(grids[g], grids[g + 1], {"gamma_s_x"}, dt));
    torque_difference.push_back(relative_rms_difference(grids[g], grids[g + 1], torque, dt));
    force_difference.push_back(relative_rms_difference(grids[g], grids[g + 1], force, dt));
  }
  std::printf("| h [mm] | wall [s] | flow steps | peak abs F_s after 5 s [N] | peak abs Gamma_s "
              "[N m] | noise ratio F_s,y / F_s,z / Gamma_s,x | to the next grid, < 2 Hz: "
              "Gamma_s,x / Gamma_s / F_s |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const Grid& grid = grids[g];
    std::string differences = "-";
    if (g + 1 < grids.size()) {
      char text[96];
      std::snprintf(text, sizeof text, "%.1f %% / %.1f %% / %.1f %%",
                    100.0 * torque_x_difference[g], 100.0 * torque_difference[g],
                    100.0 * force_difference[g]);
      differences = text;
    }
    std::printf("| %g | %.0f | %ld | %.3e | %.3e | %.3f / %.3f / %.3f | %s |\n", grid.cell_size_mm,
                grid.wall_time, grid.flow_steps, peak_magnitude_after(grid, "force_s"),
                peak_magnitude_after(grid, "gamma_s"), noise_ratio(grid, "force_s_y", dt),
                noise_ratio(grid, "force_s_z", dt), noise_ratio(grid, "gamma_s_x", dt),
                differences.c_str());
  }
  for (std::size_t g = 0; g + 2 < grids.size(); ++g) {
    const double h1 = grids[g].cell_size_mm, h2 = grids[g + 1].cell_size_mm,
                 h3 = grids[g + 2].cell_size_mm;
    auto order = [&](const std::vector<double>& e) {
      const std::optional<double> p = observed_order(h1, h2, h3, e[g], e[g + 1]);
      return p ? std::to_string(*p).substr(0, 4) : std::string("none (not converging)");
    };
    std::printf("observed order, h = %g, %g, %g mm: Gamma_s,x %s, Gamma_s %s, F_s %s\n", h1, h2, h3,
                order(torque_x_difference).c_str(), order(torque_difference).c_str(),
                order(force_difference).c_str());
  }
}

} // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 3) {
      std::fprintf(stderr, "usage: grid_convergence_table MM=HISTORY.csv MM=HISTORY.csv ...\n");
      return 2;
    }
    std::vector<Grid> grids;
    for (int i = 1; i < argc; ++i) {
      grids.push_back(read_grid(argv[i]));
    }
    print_table(grids);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "grid_convergence_table: %s\n", e.what());
    return 2;
  }
  return 0;
}
