// The CFD slosh plant (cfd_plant.hpp): sub-cycled FlowSolver steps under linearly interpolated
// frame motion, time-averaged wall loads turned into slosh loads with loads_from_total (DESIGN.md,
// "Frames and equations"), and the fluid's mass properties and momentum from the cells and faces:
//   m = sum m_c,  r_c = sum m_c r_c / m,  J = sum m_c (|r|^2 I - r r^T)  (cell centres, about O),
//   P = w x (m r_c) + sum_f M_f u_f e_d,  L_O = J w + sum_f M_f r_f x (u_f e_d),
// with the solver's masses m_c = (rho_g + (rho_l - rho_g) c) a_v h^3 and M_f = (m_L + m_R) / 2.
#include "sloshkit/coupling/cfd_plant.hpp"
#include "sloshkit/coupling/checkpoint_io.hpp"
#include "sloshkit/vof_solver/checkpoint.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace sloshkit::coupling {

namespace {

std::vector<double> cell_masses(const mesher::CutCellGrid& grid, const vof::Fluids& fluids,
                                const std::vector<double>& c) {
  std::vector<double> mass(grid.cell_count(), 0.0);
  const double cell_volume = grid.cell_volume();
  for (std::size_t n = 0; n < mass.size(); ++n) {
    mass[n] = (fluids.gas_density + (fluids.liquid_density - fluids.gas_density) * c[n]) *
              grid.open_volume_fraction[n] * cell_volume;
  }
  return mass;
}

Eigen::Vector3d cell_centre(const mesher::CutCellGrid& grid, int i, int j, int k) {
  return grid.origin + grid.spacing * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
}

FrozenLiquid mass_properties(const mesher::CutCellGrid& grid, const std::vector<double>& mass) {
  FrozenLiquid f;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const double m = mass[grid.cell_index(i, j, k)];
        const Eigen::Vector3d r = cell_centre(grid, i, j, k);
        f.mass += m;
        first_moment += m * r;
        f.inertia += m * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
      }
    }
  }
  if (f.mass > 0.0) {
    f.centre = first_moment / f.mass;
  }
  return f;
}

std::string to_hex(const std::string& bytes) {
  static const char digits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * bytes.size());
  for (char ch : bytes) {
    const auto b = static_cast<unsigned char>(ch);
    hex.push_back(digits[b >> 4U]);
    hex.push_back(digits[b & 15U]);
  }
  return hex;
}

int hex_value(char ch) {
  if (ch >= '0' && ch <= '9') {
    return ch - '0';
  }
  if (ch >= 'a' && ch <= 'f') {
    return ch - 'a' + 10;
  }
  throw std::runtime_error("CFD plant checkpoint: invalid hex digit in the fluid state");
}

std::string from_hex(const std::string& hex) {
  if (hex.size() % 2 != 0) {
    throw std::runtime_error("CFD plant checkpoint: odd length of the hex-encoded fluid state");
  }
  std::string bytes(hex.size() / 2, '\0');
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    bytes[n] = static_cast<char>(16 * hex_value(hex[2 * n]) + hex_value(hex[2 * n + 1]));
  }
  return bytes;
}

} // namespace

CfdPlant::CfdPlant(vof::FlowSolver solver, std::vector<double> initial_volume_fraction)
    : solver_(std::move(solver)) {
  if (initial_volume_fraction.size() != solver_.grid().cell_count()) {
    throw std::invalid_argument("CFD plant: the initial volume fraction has " +
                                std::to_string(initial_volume_fraction.size()) +
                                " values, the grid has " +
                                std::to_string(solver_.grid().cell_count()) + " cells");
  }
  accepted_ = solver_.make_state(std::move(initial_volume_fraction));
  trial_ = accepted_;
  frozen_ = mass_properties(
      solver_.grid(), cell_masses(solver_.grid(), solver_.fluids(), accepted_.volume_fraction));
  initial_volume_ = solver_.liquid_volume(accepted_);
  if (!(initial_volume_ > 0.0)) {
    throw std::invalid_argument("CFD plant: the initial state holds no liquid");
  }
}

SloshLoads CfdPlant::start(const vof::FrameMotion& motion) {
  motion_ = motion;
  trial_motion_ = motion;
  // The pressure responds at once to w' and a_O (added mass), so the initial loads are those of a
  // flow step short enough to leave the fluid where it is (1e-9 s moves it by ~1e-9 |u| m); the
  // step is not committed.
  vof::FluidState probe = accepted_;
  const vof::StepReport report = solver_.step(probe, motion, 1e-9);
  return loads_from_total(frozen_, motion, report.wall_loads.force,
                          report.wall_loads.moment_about_origin);
}

SloshLoads CfdPlant::trial_step(const vof::FrameMotion& start, const vof::FrameMotion& end,
                                double dt) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument("CFD plant: the coupling step must be > 0 s, got " +
                                std::to_string(dt));
  }
  trial_ = accepted_;
  SloshLoads mean;
  double t = 0.0;
  trial_substeps_ = 0;
  // The last sub-step ends exactly at dt: the solver takes dt_max = dt - t when no limit is
  // tighter; a remainder below 1e-12 dt is round-off of the sum of sub-steps.
  while (dt - t > 1e-12 * dt) {
    const vof::FrameMotion motion = interpolate(start, end, t / dt);
    const vof::StepReport report = solver_.step(trial_, motion, dt - t);
    const SloshLoads loads = loads_from_total(frozen_, motion, report.wall_loads.force,
                                              report.wall_loads.moment_about_origin);
    const double w = report.dt / dt;
    mean.force += w * loads.force;
    mean.moment_about_origin += w * loads.moment_about_origin;
    mean.slosh_force += w * loads.slosh_force;
    mean.slosh_torque += w * loads.slosh_torque;
    t += report.dt;
    ++trial_substeps_;
  }
  trial_motion_ = end;
  return mean;
}

void CfdPlant::accept() {
  std::swap(accepted_, trial_);
  trial_ = accepted_;
  motion_ = trial_motion_;
  total_substeps_ += trial_substeps_;
}

LiquidDiagnostics CfdPlant::diagnostics() const {
  const mesher::CutCellGrid& grid = solver_.grid();
  const std::vector<double> mass = cell_masses(grid, solver_.fluids(), accepted_.volume_fraction);
  const FrozenLiquid now = mass_properties(grid, mass);
  const Eigen::Vector3d& w = motion_.angular_velocity;
  const double h = grid.spacing;
  LiquidDiagnostics d;
  d.centre_of_mass = now.centre;
  d.volume_error = (solver_.liquid_volume(accepted_) - initial_volume_) / initial_volume_;
  d.has_momentum = true;
  // Momentum as the solver carries it: component d of the absolute velocity (w x r + u) on each
  // open face with the face mass, plus the wall-carried part of each cell (the open volume its
  // faces' control volumes leave out), rigid with the tank, with the moment arm of wall_loads.cpp.
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  double kinetic = 0.0;
  for (int e = 0; e < 3; ++e) {
    const auto ue = static_cast<std::size_t>(e);
    const Eigen::Vector3i n = grid.face_extent(e);
    const Eigen::Vector3i step = Eigen::Vector3i::Unit(e);
    const std::vector<double>& u = accepted_.face_velocity[ue];
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const Eigen::Vector3i right(i, j, k);
          if (right[e] == 0 || right[e] == grid.cells[e]) {
            continue; // domain-boundary face: a wall, no velocity
          }
          const Eigen::Vector3i left = right - step;
          const std::size_t f = grid.face_index(e, i, j, k);
          const std::size_t cl = grid.cell_index(left.x(), left.y(), left.z());
          const std::size_t cr = grid.cell_index(i, j, k);
          if (!(grid.open_area_fraction[ue][f] > 0.0 && grid.open_volume_fraction[cl] > 0.0 &&
                grid.open_volume_fraction[cr] > 0.0)) {
            continue;
          }
          const double face_mass = 0.5 * (mass[cl] + mass[cr]);
          Eigen::Vector3d r = cell_centre(grid, i, j, k);
          r[e] -= 0.5 * h;
          const double uf = u[f];
          const Eigen::Vector3d p = face_mass * (w.cross(r)[e] + uf) * Eigen::Vector3d::Unit(e);
          momentum += p;
          angular += r.cross(p);
          kinetic += 0.5 * face_mass * uf * uf;
        }
      }
    }
  }
  const double cell_volume = grid.cell_volume();
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        const double open_volume = grid.open_volume_fraction[c];
        if (!(open_volume > 0.0)) {
          continue;
        }
        const Eigen::Vector3d xc = cell_centre(grid, i, j, k);
        const Eigen::Vector3d rigid = w.cross(xc);
        for (int e = 0; e < 3; ++e) {
          const auto ue = static_cast<std::size_t>(e);
          const Eigen::Vector3i up = Eigen::Vector3i(i, j, k) + Eigen::Vector3i::Unit(e);
          const double lower = grid.open_area_fraction[ue][grid.face_index(e, i, j, k)];
          const double upper =
              grid.open_area_fraction[ue][grid.face_index(e, up.x(), up.y(), up.z())];
          const double carried = open_volume * cell_volume - 0.5 * cell_volume * (lower + upper);
          if (carried == 0.0) {
            continue;
          }
          const double area = upper - lower;
          Eigen::Vector3d arm = xc;
          if (grid.wall_area[c] > 0.0) {
            arm = grid.wall_centroid[c];
          } else {
            arm[e] += area < 0.0 ? 0.5 * h : (area > 0.0 ? -0.5 * h : 0.0);
          }
          const Eigen::Vector3d p =
              mass[c] * carried / (open_volume * cell_volume) * rigid[e] * Eigen::Vector3d::Unit(e);
          momentum += p;
          angular += arm.cross(p);
        }
      }
    }
  }
  d.kinetic_energy = kinetic;
  d.linear_momentum = momentum;
  d.angular_momentum = angular;
  return d;
}

std::vector<double> CfdPlant::pad_pressures() const {
  return pads_ ? pads_->mean_pressures(accepted_, solver_.fluids(), motion_)
               : std::vector<double>{};
}

void CfdPlant::write_state(std::ostream& out) const {
  std::ostringstream fluid;
  vof::write_checkpoint(fluid, solver_.grid(), accepted_);
  checkpoint::put(out, std::string("cfd"));
  checkpoint::put(out, motion_);
  checkpoint::put(out, static_cast<long>(total_substeps_));
  checkpoint::put(out, to_hex(fluid.str()));
}

void CfdPlant::read_state(std::istream& in) {
  checkpoint::expect(in, "cfd");
  motion_ = checkpoint::get_motion(in);
  total_substeps_ = checkpoint::get_long(in);
  std::string hex;
  if (!(in >> hex)) {
    throw std::runtime_error("CFD plant checkpoint: the fluid state is missing");
  }
  std::istringstream fluid(from_hex(hex));
  accepted_ = vof::read_checkpoint(fluid, solver_.grid());
  trial_ = accepted_;
  trial_motion_ = motion_;
}

} // namespace sloshkit::coupling
