#pragma once
// Measurements of the contact-angle tests: a least-squares sphere through the PLIC polygon
// centroids (algebraic fit |x|^2 = 2 x . centre + (R^2 - |centre|^2), area-weighted), and the
// relaxation loop with its kinetic-energy history.

#include "sloshkit/vof_solver/contact_angle.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <utility>
#include <vector>

namespace sloshkit::vof::test {

struct SphereFit {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(); ///< m
  double radius = 0.0;                              ///< m
  double max_deviation = 0.0; ///< max | |x - centre| - radius | over the points, m
  int points = 0;
};

/// Sphere through the centroids of the PLIC polygons (contact planes in contact cells) of the
/// interfacial cells for which `use_cell(i, j, k)` is true.
inline SphereFit fit_sphere_to_interface(const mesher::CutCellGrid& grid,
                                         const std::vector<double>& c, double contact_angle,
                                         const std::function<bool(int, int, int)>& use_cell) {
  const std::vector<InterfacePlane> planes = reconstruct_interface(grid, c, contact_angle);
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (planes[n].normal.lpNorm<1>() == 0.0 || !use_cell(i, j, k)) {
          continue;
        }
        const std::vector<Eigen::Vector3d> polygon = plane_polygon(planes[n]);
        if (polygon.size() < 3) {
          continue;
        }
        double area = 0.0;
        for (std::size_t t = 1; t + 1 < polygon.size(); ++t) {
          area += 0.5 * (polygon[t] - polygon[0]).cross(polygon[t + 1] - polygon[0]).norm();
        }
        const Eigen::Vector3d lower = grid.origin + grid.spacing * Eigen::Vector3d(i, j, k);
        points.push_back(lower + grid.spacing * polygon_centroid(polygon));
        weights.push_back(area);
      }
    }
  }
  SphereFit fit;
  fit.points = static_cast<int>(points.size());
  if (points.size() < 4) {
    return fit;
  }
  Eigen::MatrixXd design(static_cast<Eigen::Index>(points.size()), 4);
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(points.size()));
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double w = std::sqrt(weights[p]);
    const Eigen::Index row = static_cast<Eigen::Index>(p);
    design.row(row) << 2.0 * w * points[p].x(), 2.0 * w * points[p].y(), 2.0 * w * points[p].z(), w;
    rhs[row] = w * points[p].squaredNorm();
  }
  const Eigen::Vector4d solution = design.colPivHouseholderQr().solve(rhs);
  fit.centre = solution.head<3>();
  fit.radius = std::sqrt(solution[3] + fit.centre.squaredNorm());
  for (const Eigen::Vector3d& x : points) {
    fit.max_deviation = std::max(fit.max_deviation, std::abs((x - fit.centre).norm() - fit.radius));
  }
  return fit;
}

struct Relaxation {
  int steps = 0;
  double kinetic_energy_peak = 0.0;       ///< J
  double kinetic_energy_end = 0.0;        ///< J, at the last step
  double max_velocity_end = 0.0;          ///< m/s
  double volume_drift = 0.0;              ///< max |V - V0| / V0 over the run
  bool settled = false;                   ///< the Settling criterion was met before end_time
  double kinetic_energy_window_max = 0.0; ///< J, max over the last Settling::window of the run
  PhaseTimes seconds;                     ///< summed over the steps
};

/// When a relaxation counts as at rest: the kinetic energy has stayed below `energy_bound` for
/// `window` (at least one period of the slowest mode, so that an oscillation passing through a
/// kinetic-energy zero does not count).
struct Settling {
  double energy_bound = 0.0; ///< J
  double window = 0.0;       ///< s
};

/// Runs `solver` in zero g from `state` to end_time, or, with `settling`, until the liquid is at
/// rest by that criterion (Relaxation::settled tells which ended the run).
inline Relaxation relax(FlowSolver& solver, FluidState& state, double end_time,
                        const Settling* settling = nullptr) {
  Relaxation out;
  const double volume0 = solver.liquid_volume(state);
  const FrameMotion zero_g;
  double quiet_since = state.time;
  std::deque<std::pair<double, double>> recent; // (time, kinetic energy) within the window
  while (state.time < end_time * (1.0 - 1e-12)) {
    const StepReport report = solver.step(state, zero_g, end_time - state.time);
    ++out.steps;
    out.kinetic_energy_peak = std::max(out.kinetic_energy_peak, report.kinetic_energy);
    out.kinetic_energy_end = report.kinetic_energy;
    out.max_velocity_end = report.max_velocity;
    out.seconds.vof += report.seconds.vof;
    out.seconds.momentum += report.seconds.momentum;
    out.seconds.poisson += report.seconds.poisson;
    out.seconds.properties += report.seconds.properties;
    out.seconds.total += report.seconds.total;
    out.volume_drift =
        std::max(out.volume_drift, std::abs(report.liquid_volume - volume0) / volume0);
    if (settling == nullptr) {
      continue;
    }
    recent.emplace_back(state.time, report.kinetic_energy);
    while (recent.front().first < state.time - settling->window) {
      recent.pop_front();
    }
    if (report.kinetic_energy >= settling->energy_bound) {
      quiet_since = state.time;
    } else if (state.time - quiet_since >= settling->window) {
      out.settled = true;
      break;
    }
  }
  for (const auto& sample : recent) {
    out.kinetic_energy_window_max = std::max(out.kinetic_energy_window_max, sample.second);
  }
  return out;
}

} // namespace sloshkit::vof::test
