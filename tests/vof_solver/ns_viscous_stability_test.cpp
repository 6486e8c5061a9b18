// The viscous time-step bound against the stability of the explicit viscous step itself, on the
// SPICEsat tank at 9 mm with the cases' small-cell closing (open fraction < 0.01 closed), so that
// cut faces of small staggered volume are left: liquid in one end, air in the other.
//
// compute_viscous_force returns max_f R_f, a bound on the spectral radius rho of the operator
// A = M^-1 C of u <- u + dt M^-1 C u (viscous_stress.hpp). The checks, from the operator alone (no
// advection, no projection):
//   1. rho <= max R: rho from power iteration on A (the matrix-vector product is
//      compute_viscous_force itself), whose Rayleigh quotient in the mass norm is a lower bound on
//      rho for the symmetric M^-1/2 C M^-1/2, so rho_est <= max R must hold to round-off (1e-12).
//   2. the step at dt = 2 / max R does not grow: the mass-norm energy sum M u^2 of a random field
//      after 400 steps is at most its start (times 1 + 1e-9 for round-off over the steps);
//   3. the bound is tight: the step at 1.5 x (2 / max R) grows the energy by more than 1e6 in the
//      same 400 steps. It grows as (3 rho / max R - 1)^(2 n), so this holds when
//      max R / rho < 1.5 by a margin; the conservative bound it replaces, 2 max_f D_f (D_f the
//      diagonal C_ff / M_f), is twice the eigenvalue of an isolated small face, and 1.5 x its dt
//      would still be stable there.

#include "mac_geometry.hpp"
#include "viscous_stress.hpp"

#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/tank.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace sloshkit::vof {
namespace {

using detail::FaceArray;

/// The explicit viscous operator of one fixed fluid state on the SPICEsat tank.
struct ViscousOperator {
  mesher::CutCellGrid grid;
  detail::MacGeometry mac;
  std::vector<double> viscosity;
  FaceArray edge_viscosity;
  FaceArray face_mass;
  FaceArray inverse_root_mass;

  explicit ViscousOperator(double spacing) {
    mesher::TankSpec spec;
    spec.inside_diameter = 0.09;
    spec.straight_length = 0.1295;
    spec.axis = mesher::TankAxis::x;
    grid = mesher::build_cut_cell_grid(mesher::Tank(spec), spacing);
    mesher::close_small_cells(grid, 0.01);
    mac = detail::make_mac_geometry(grid);
    Fluids fluids; // water and air
    std::vector<double> c(grid.cell_count(), 0.0);
    for (int k = 0; k < grid.cells.z(); ++k) {
      for (int j = 0; j < grid.cells.y(); ++j) {
        for (int i = 0; i < grid.cells.x(); ++i) {
          c[grid.cell_index(i, j, k)] = grid.cell_centre(i, j, k).x() < 0.0 ? 1.0 : 0.0;
        }
      }
    }
    std::vector<double> cell_mass;
    detail::compute_cell_masses(grid, c, fluids.liquid_density, fluids.gas_density, cell_mass);
    detail::compute_face_masses(grid, mac, cell_mass, face_mass);
    detail::compute_cell_viscosity(c, fluids, viscosity);
    std::vector<double> fluidity;
    detail::compute_edge_viscosity(grid, viscosity, fluidity, edge_viscosity);
    detail::compute_inverse_root_masses(face_mass, inverse_root_mass);
  }

  /// F = C u; returns max_f R_f.
  double apply(const FaceArray& u, FaceArray& force) const {
    return detail::compute_viscous_force(grid, mac, viscosity, edge_viscosity,
                                         WallCondition::no_slip, u, inverse_root_mass, force);
  }

  /// sum_f M_f a_f b_f.
  double mass_product(const FaceArray& a, const FaceArray& b) const {
    double sum = 0.0;
    for (std::size_t d = 0; d < 3; ++d) {
      for (std::size_t f = 0; f < a[d].size(); ++f) {
        sum += face_mass[d][f] * a[d][f] * b[d][f];
      }
    }
    return sum;
  }

  /// u <- u + dt M^-1 C u, `steps` times; returns the final over the initial mass-norm energy.
  double energy_growth(FaceArray u, double dt, int steps) const {
    const double start = mass_product(u, u);
    FaceArray force;
    for (int n = 0; n < steps; ++n) {
      apply(u, force);
      for (std::size_t d = 0; d < 3; ++d) {
        for (std::size_t f = 0; f < u[d].size(); ++f) {
          if (face_mass[d][f] > 0.0) {
            u[d][f] += dt * force[d][f] / face_mass[d][f];
          }
        }
      }
    }
    return mass_product(u, u) / start;
  }

  FaceArray random_field(unsigned seed) const {
    std::mt19937_64 generator(seed);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    FaceArray u;
    for (std::size_t d = 0; d < 3; ++d) {
      u[d].assign(grid.face_count(static_cast<int>(d)), 0.0);
      for (std::size_t f = 0; f < u[d].size(); ++f) {
        u[d][f] = mac.open[d][f] ? uniform(generator) : 0.0;
      }
    }
    return u;
  }

  /// The largest |lambda| of M^-1 C by power iteration: the mass-norm Rayleigh quotient
  /// -(u, C u) / (u, M u) of the last iterate (a lower bound on rho), 1/s.
  double spectral_radius_estimate(int iterations) const {
    FaceArray u = random_field(7);
    FaceArray force;
    double quotient = 0.0;
    for (int n = 0; n < iterations; ++n) {
      apply(u, force);
      double dot = 0.0;
      for (std::size_t d = 0; d < 3; ++d) {
        for (std::size_t f = 0; f < u[d].size(); ++f) {
          dot += u[d][f] * force[d][f];
        }
      }
      quotient = -dot / mass_product(u, u);
      // u <- M^-1 C u, normalised in the mass norm.
      for (std::size_t d = 0; d < 3; ++d) {
        for (std::size_t f = 0; f < u[d].size(); ++f) {
          u[d][f] = face_mass[d][f] > 0.0 ? force[d][f] / face_mass[d][f] : 0.0;
        }
      }
      const double norm = std::sqrt(mass_product(u, u));
      for (std::vector<double>& component : u) {
        for (double& value : component) {
          value /= norm;
        }
      }
    }
    return quotient;
  }
};

TEST(NsViscousStability, TheBoundIsTheStabilityLimitOfTheExplicitStep) {
  const ViscousOperator op(0.009);
  FaceArray force;
  const double largest_row_sum = op.apply(op.random_field(1), force);
  const double rho = op.spectral_radius_estimate(3000);
  const double dt_bound = 2.0 / largest_row_sum;
  std::printf("SPICEsat 9 mm: max R %.6e 1/s, power-iteration rho %.6e 1/s (max R / rho %.4f); "
              "dt bound 2 / max R = %.6e s\n",
              largest_row_sum, rho, largest_row_sum / rho, dt_bound);
  EXPECT_LE(rho, largest_row_sum * (1.0 + 1e-12));

  const int steps = 400;
  const double at_bound = op.energy_growth(op.random_field(2), dt_bound, steps);
  const double beyond = op.energy_growth(op.random_field(2), 1.5 * dt_bound, steps);
  std::printf("energy after %d steps / start: %.6e at dt = 2 / max R (limit 1 + 1e-9), %.6e at "
              "1.5 x that (must exceed 1e6)\n",
              steps, at_bound, beyond);
  EXPECT_LE(at_bound, 1.0 + 1e-9);
  EXPECT_GT(beyond, 1e6);
}

} // namespace
} // namespace sloshkit::vof
