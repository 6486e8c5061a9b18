#pragma once
// Zero-g relaxation harness of the energy-budget tests: the tank (SPICEsat torispherical, a
// flat-headed cylinder of the same size, or a box) with liquid at both ends and a gas slab across
// the middle, run with surface tension and a contact angle while the total energy
// E = K + sigma (A_lg - cos(theta) A_wet) (interface_energy.hpp) and where the fastest face sits
// are recorded.

#include "ns_test_grids.hpp"

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/fill.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/contact_angle.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/height_function.hpp"
#include "sloshkit/vof_solver/interface_energy.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace sloshkit::vof::test {

inline double env_or(const char* name, double fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::atof(value) : fallback;
}
inline std::string env_or(const char* name, const std::string& fallback) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : fallback;
}

struct ZeroGCase {
  std::string shape = "spicesat"; ///< spicesat | cylinder (flat heads) | box
  double spacing = 6e-3;          ///< m
  double fill = 0.7;
  double surface_tension = 0.0728;   ///< N/m
  double contact_angle_deg = 40.0;   ///< deg, in the liquid
  double small_cell_threshold = 0.0; ///< close_small_cells below this open fraction (0: none)
  WallCondition wall = WallCondition::no_slip;
  double small_cell_merge_fraction = 0.0; ///< SolverOptions::small_cell_merge_fraction
};

/// The case's grid and initial c.
struct ZeroGSetup {
  mesher::CutCellGrid grid;
  std::vector<double> c;
};

inline ZeroGSetup make_zero_g_setup(const ZeroGCase& spec) {
  ZeroGSetup out;
  if (spec.shape == "box") {
    // 16 x 9 x 9 cells of a 160 x 90 x 90 mm box at 10 mm, liquid at both x ends.
    const Eigen::Vector3i cells(static_cast<int>(std::lround(0.16 / spec.spacing)),
                                static_cast<int>(std::lround(0.09 / spec.spacing)),
                                static_cast<int>(std::lround(0.09 / spec.spacing)));
    out.grid = mesher::make_box_grid(cells, spec.spacing);
    const double length = cells.x() * spec.spacing;
    const double gas = (1.0 - spec.fill) * length;
    out.c.assign(out.grid.cell_count(), 0.0);
    for (int k = 0; k < cells.z(); ++k) {
      for (int j = 0; j < cells.y(); ++j) {
        for (int i = 0; i < cells.x(); ++i) {
          const double x0 = i * spec.spacing, x1 = x0 + spec.spacing;
          const double g0 = 0.5 * (length - gas), g1 = 0.5 * (length + gas);
          const double gas_part = std::max(0.0, std::min(x1, g1) - std::max(x0, g0));
          out.c[out.grid.cell_index(i, j, k)] = std::clamp(1.0 - gas_part / spec.spacing, 0.0, 1.0);
        }
      }
    }
    return out;
  }
  mesher::TankSpec tank_spec;
  tank_spec.inside_diameter = 0.09;
  tank_spec.straight_length = 0.1295;
  tank_spec.axis = mesher::TankAxis::x;
  if (spec.shape == "cylinder") {
    tank_spec.straight_length = 0.16;
    tank_spec.lower_head = mesher::flat_head();
    tank_spec.upper_head = mesher::flat_head();
  }
  const mesher::Tank tank(tank_spec);
  out.grid = mesher::build_cut_cell_grid(tank, spec.spacing);
  if (spec.small_cell_threshold > 0.0) {
    mesher::close_small_cells(out.grid, spec.small_cell_threshold);
  }
  out.c =
      mesher::initial_liquid_fraction(tank, out.grid, mesher::both_ends_liquid(tank, spec.fill));
  return out;
}

/// Where the fastest face velocity sits.
struct FastestFace {
  double speed = 0.0;   ///< |u_f|, m/s
  int axis = 0;         ///< face normal
  Eigen::Vector3i cell; ///< the cell on the upper side
  double c_left = 0.0, c_right = 0.0;
  double open_left = 0.0, open_right = 0.0, aperture = 0.0;
  bool contact = false;    ///< either side a contact cell
  double liquid_max = 0.0; ///< the largest |u_f| on faces with both sides c > 0.5
};

inline FastestFace fastest_face(const mesher::CutCellGrid& grid, const FluidState& state,
                                const ContactCells& contact) {
  FastestFace out;
  for_each_interior_face(grid, [&](int e, const Eigen::Vector3i& right,
                                   const Eigen::Vector3i& /*left*/, std::size_t f, std::size_t l,
                                   std::size_t r) {
    const auto ue = static_cast<std::size_t>(e);
    const double u = std::abs(state.face_velocity[ue][f]);
    if (state.volume_fraction[l] > 0.5 && state.volume_fraction[r] > 0.5) {
      out.liquid_max = std::max(out.liquid_max, u);
    }
    if (u > out.speed) {
      out.speed = u;
      out.axis = e;
      out.cell = right;
      out.c_left = state.volume_fraction[l];
      out.c_right = state.volume_fraction[r];
      out.open_left = grid.open_volume_fraction[l];
      out.open_right = grid.open_volume_fraction[r];
      out.aperture = grid.open_area_fraction[ue][f];
      out.contact = contact.plane_index[l] >= 0 || contact.plane_index[r] >= 0;
    }
  });
  return out;
}

/// The capillary power sum_f M_f a_sigma,f u_f of a state (the step's own formula,
/// surface_tension.hpp, recomputed from c and u after the step), split by where the face is: next
/// to a contact cell, next to another cell touching a wall, or in the interior. W.
struct CapillaryPowerSplit {
  double contact = 0.0;
  double wall = 0.0;
  double interior = 0.0;
  /// The same force's power in the projection's inner product, sum_f a_f h^3 rho_f a_f u_f (in
  /// which a gradient force does no work on a divergence-free u); differs from the sum of the
  /// three above only in cut cells, where M_f != rho_f a_f h^3.
  double projection_norm = 0.0;
};

inline CapillaryPowerSplit capillary_power_split(const mesher::CutCellGrid& grid,
                                                 const Fluids& fluids, const FluidState& state) {
  CapillaryPowerSplit out;
  const std::vector<double>& c = state.volume_fraction;
  const CurvatureField kappa = curvature(grid, c, fluids.contact_angle);
  const ContactCells contact = find_contact_cells(grid, c, fluids.contact_angle);
  auto mass = [&](std::size_t n) {
    return (fluids.gas_density + (fluids.liquid_density - fluids.gas_density) * c[n]) *
           grid.open_volume_fraction[n] * grid.cell_volume();
  };
  auto has = [&](std::size_t n) { return kappa.method[n] != CurvatureMethod::none; };
  for_each_interior_face(grid, [&](int e, const Eigen::Vector3i& right, const Eigen::Vector3i& left,
                                   std::size_t f, std::size_t l, std::size_t r) {
    const auto ue = static_cast<std::size_t>(e);
    if (!(grid.open_area_fraction[ue][f] > 0.0) || !(grid.open_volume_fraction[l] > 0.0) ||
        !(grid.open_volume_fraction[r] > 0.0) || c[r] == c[l]) {
      return;
    }
    const double kappa_f = has(l) && has(r) ? 0.5 * (kappa.curvature[l] + kappa.curvature[r])
                           : has(l)         ? kappa.curvature[l]
                           : has(r)         ? kappa.curvature[r]
                                            : 0.0;
    const double beta = 1.0 / (fluids.gas_density +
                               0.5 * (fluids.liquid_density - fluids.gas_density) * (c[l] + c[r]));
    const double acceleration =
        fluids.surface_tension / grid.spacing * kappa_f * (c[r] - c[l]) * beta;
    const double power = 0.5 * (mass(l) + mass(r)) * acceleration * state.face_velocity[ue][f];
    out.projection_norm += grid.open_area_fraction[ue][f] * grid.cell_volume() / beta *
                           acceleration * state.face_velocity[ue][f];
    if (contact.plane_index[l] >= 0 || contact.plane_index[r] >= 0) {
      out.contact += power;
    } else if (cell_wall_normal(grid, left.x(), left.y(), left.z()) ||
               cell_wall_normal(grid, right.x(), right.y(), right.z())) {
      out.wall += power;
    } else {
      out.interior += power;
    }
  });
  return out;
}

/// Volume fraction of the liquid held in face-connected pieces (cells with c > 1e-3) smaller than
/// 1 % of the liquid volume ("flotsam").
inline double flotsam_fraction(const mesher::CutCellGrid& grid, const std::vector<double>& c) {
  std::vector<int> label(grid.cell_count(), -1);
  std::vector<double> piece_volume;
  double total = 0.0;
  std::vector<Eigen::Vector3i> stack;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t start = grid.cell_index(i, j, k);
        if (label[start] >= 0 || !(c[start] > 1e-3)) {
          continue;
        }
        const int id = static_cast<int>(piece_volume.size());
        piece_volume.push_back(0.0);
        label[start] = id;
        stack.assign(1, Eigen::Vector3i(i, j, k));
        while (!stack.empty()) {
          const Eigen::Vector3i p = stack.back();
          stack.pop_back();
          const std::size_t n = grid.cell_index(p.x(), p.y(), p.z());
          const double v = c[n] * grid.open_volume_fraction[n] * grid.cell_volume();
          piece_volume[static_cast<std::size_t>(id)] += v;
          total += v;
          for (int d = 0; d < 3; ++d) {
            for (const int side : {-1, 1}) {
              Eigen::Vector3i q = p;
              q[d] += side;
              if ((q.array() < 0).any() || (q.array() >= grid.cells.array()).any()) {
                continue;
              }
              const std::size_t m = grid.cell_index(q.x(), q.y(), q.z());
              if (label[m] < 0 && c[m] > 1e-3) {
                label[m] = id;
                stack.push_back(q);
              }
            }
          }
        }
      }
    }
  }
  double small = 0.0;
  for (const double v : piece_volume) {
    if (v < 0.01 * total) {
      small += v;
    }
  }
  return total > 0.0 ? small / total : 0.0;
}

/// One sample of the energy budget.
struct EnergySample {
  double time = 0.0;            ///< s
  double kinetic = 0.0;         ///< K, J
  double surface = 0.0;         ///< E_sigma, J
  double capillary_work = 0.0;  ///< cumulative capillary work on the flow, J
  double viscous_work = 0.0;    ///< cumulative viscous work (<= 0), J
  double max_velocity = 0.0;    ///< m/s, all faces
  double liquid_velocity = 0.0; ///< m/s, faces with c > 0.5 on both sides
  FastestFace fastest;
};

struct ZeroGRun {
  ZeroGSetup setup;
  InterfaceEnergy initial;
  std::vector<EnergySample> samples;
  double volume_drift = 0.0; ///< max |V/V0 - 1|
  double flotsam = 0.0;      ///< of the final state
  int steps = 0;
  double wall_seconds = 0.0;
  std::array<int, 5> limit_count{};
};

/// Relaxes the case in zero g to end_time, sampling the energy budget every `sample_interval`
/// (and printing each sample if `print`).
inline ZeroGRun run_zero_g(const ZeroGCase& spec, double end_time, double sample_interval,
                           bool print) {
  ZeroGRun out;
  out.setup = make_zero_g_setup(spec);
  const mesher::CutCellGrid& grid = out.setup.grid;
  Fluids fluids;
  fluids.surface_tension = spec.surface_tension;
  fluids.contact_angle = spec.contact_angle_deg * 3.14159265358979323846 / 180.0;
  SolverOptions options;
  options.wall = spec.wall;
  options.small_cell_merge_fraction = spec.small_cell_merge_fraction;
  FlowSolver solver(grid, fluids, options);
  FluidState state = solver.make_state(out.setup.c);
  const double volume0 = solver.liquid_volume(state);
  out.initial =
      interface_energy(grid, state.volume_fraction, fluids.surface_tension, fluids.contact_angle);
  const FrameMotion zero_g;
  const auto start = std::chrono::steady_clock::now();
  double capillary_work = 0.0, viscous_work = 0.0, next = sample_interval;
  const bool split = std::getenv("ST_ZG_SPLIT") != nullptr;
  CapillaryPowerSplit work_split;
  while (state.time < end_time * (1.0 - 1e-12)) {
    const StepReport r = solver.step(state, zero_g, end_time - state.time);
    ++out.steps;
    ++out.limit_count[static_cast<std::size_t>(r.active_limit)];
    capillary_work += r.capillary_work;
    viscous_work += r.viscous_work;
    if (split) {
      const CapillaryPowerSplit power = capillary_power_split(grid, fluids, state);
      work_split.contact += r.dt * power.contact;
      work_split.wall += r.dt * power.wall;
      work_split.interior += r.dt * power.interior;
      work_split.projection_norm += r.dt * power.projection_norm;
    }
    out.volume_drift = std::max(out.volume_drift, std::abs(r.liquid_volume / volume0 - 1.0));
    if (state.time >= next * (1.0 - 1e-9) || state.time >= end_time * (1.0 - 1e-12)) {
      next += sample_interval;
      EnergySample sample;
      sample.time = state.time;
      sample.kinetic = r.kinetic_energy;
      sample.surface = interface_energy(grid, state.volume_fraction, fluids.surface_tension,
                                        fluids.contact_angle)
                           .surface_energy;
      sample.capillary_work = capillary_work;
      sample.viscous_work = viscous_work;
      sample.max_velocity = r.max_velocity;
      sample.fastest = fastest_face(
          grid, state, find_contact_cells(grid, state.volume_fraction, fluids.contact_angle));
      sample.liquid_velocity = sample.fastest.liquid_max;
      out.samples.push_back(sample);
      if (print) {
        const FastestFace& f = sample.fastest;
        std::printf("  t %6.3f s  dt %.2e (%s)  K %.3e  E-E0 %+.3e  W_sigma %.3e  -dE_sigma "
                    "%+.3e  W_visc %.2e  max|u| %.3f m/s (axis %d, c %.2f/%.2f, open %.2f/%.2f, "
                    "contact %d), liquid %.3f m/s\n",
                    sample.time, r.dt, to_string(r.active_limit), sample.kinetic,
                    sample.kinetic + sample.surface - out.initial.surface_energy,
                    sample.capillary_work, out.initial.surface_energy - sample.surface,
                    sample.viscous_work, sample.max_velocity, f.axis, f.c_left, f.c_right,
                    f.open_left, f.open_right, f.contact ? 1 : 0, sample.liquid_velocity);
        if (split) {
          std::printf("    W_sigma split: contact cells %.3e, other wall cells %.3e, interior %.3e "
                      "J; in the projection norm %.3e J\n",
                      work_split.contact, work_split.wall, work_split.interior,
                      work_split.projection_norm);
        }
        std::fflush(stdout);
      }
    }
  }
  out.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.flotsam = flotsam_fraction(grid, state.volume_fraction);
  return out;
}

} // namespace sloshkit::vof::test
