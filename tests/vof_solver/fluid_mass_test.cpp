// The fluid's mass properties on the grid (sloshkit/vof_solver/fluid_mass.hpp) against closed
// forms, and the momentum of a rigidly moving fluid against them:
//  * a full box and a half-filled box on a box grid: the point masses at the cell centres are the
//    midpoint rule of the second moments, exact but for each cell's own inertia, so J_O is the
//    solid box's inertia about O less m h^2/6 per axis, to round-off;
//  * a full flat-ended cylinder and a half one (liquid on one side of a plane through the axis) on
//    the mesher's cut-cell grid: m, r_c and J about r_c of the solid cylinder and half cylinder,
//    with J_O + m h^2/6 I against the solid's inertia and a grid error bound computed from the cut
//    cells (in a full cell the point mass and its h^2/6 are exact; in a cut cell the liquid's
//    centroid lies within h/2 of the centre per axis);
//  * the fluid at rest in B turning at w on a cut-cell grid: FlowSolver::momenta carries the
//    rigid rotation of these point masses, m w x r_c and J_O w, so the slosh loads of a fluid at
//    rest are zero whatever the grid.
#include "sloshkit/mesher/cut_cell_builder.hpp"
#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/mesher/tank.hpp"
#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/fluid_mass.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sloshkit::vof {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kWater = 998.0; // kg/m^3

/// Inertia about O of a body of mass m with inertia j_centre about its centre of mass at c.
Eigen::Matrix3d about_origin(double m, const Eigen::Matrix3d& j_centre, const Eigen::Vector3d& c) {
  return j_centre + m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
}

/// Solid box of sides `sides` with its lower corner at `corner`: m, centre and inertia about O.
FluidMassProperties solid_box(double rho, const Eigen::Vector3d& corner,
                              const Eigen::Vector3d& sides) {
  FluidMassProperties box;
  box.mass = rho * sides.prod();
  box.centre = corner + 0.5 * sides;
  const Eigen::Vector3d s2 = sides.cwiseProduct(sides);
  const Eigen::Matrix3d j_centre =
      box.mass / 12.0 *
      Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal();
  box.inertia = about_origin(box.mass, j_centre, box.centre);
  return box;
}

// Round-off of sums over ~100 cells of terms up to m |r|^2, relative.
constexpr double kBoxRoundOff = 1e-13;

void expect_box(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                const FluidMassProperties& solid, const char* what) {
  const FluidMassProperties p = fluid_mass_properties(grid, cell_masses(grid, kWater, 0.0, c));
  const double h = grid.spacing;
  const Eigen::Matrix3d expected =
      solid.inertia - solid.mass * h * h / 6.0 * Eigen::Matrix3d::Identity();
  const double inertia_error = (p.inertia - expected).norm() / solid.inertia.norm();
  const double centre_error = (p.centre - solid.centre).norm() / solid.centre.norm();
  std::printf("%s: |m - m_box| / m_box %.2e, |r_c - r_box| / |r_box| %.2e, |J_O - (J_box - m h^2/6 "
              "I)| / |J_box| %.2e (tolerance %.0e); the h^2/6 term is %.2e of |J_box|\n",
              what, std::abs(p.mass - solid.mass) / solid.mass, centre_error, inertia_error,
              kBoxRoundOff, solid.mass * h * h / 6.0 * std::sqrt(3.0) / solid.inertia.norm());
  EXPECT_LT(std::abs(p.mass - solid.mass) / solid.mass, kBoxRoundOff);
  EXPECT_LT(centre_error, kBoxRoundOff);
  EXPECT_LT(inertia_error, kBoxRoundOff);
}

TEST(FluidMass, FullAndHalfFilledBoxAreTheSolidBoxLessTheCellsOwnInertia) {
  const double h = 0.01;
  const Eigen::Vector3i cells(6, 5, 4);
  const Eigen::Vector3d origin(0.05, 0.10, -0.03); // the box sits off O: the parallel-axis terms
  const mesher::CutCellGrid grid = mesher::make_box_grid(cells, h, origin);
  const Eigen::Vector3d sides = h * cells.cast<double>();
  expect_box(grid, std::vector<double>(grid.cell_count(), 1.0), solid_box(kWater, origin, sides),
             "full box");
  // Liquid in the lower half in z (k < 2 of 4), nothing above.
  std::vector<double> lower(grid.cell_count(), 0.0);
  for (std::size_t n = 0; n < lower.size() / 2; ++n) {
    lower[n] = 1.0;
  }
  expect_box(grid, lower,
             solid_box(kWater, origin, Eigen::Vector3d(sides.x(), sides.y(), 0.5 * sides.z())),
             "lower half of the box");
}

/// Per diagonal entry i, the bound on |J_ii + m_c h^2/6 - integral over the cell's liquid| summed
/// over the cut cells, about O: with r = x_c + s, |s_j| <= h/2, the part linear in s is at most
/// h sum_{j != i} |x_c,j| m_c, the quadratic part lies in [0, m_c h^2/2] against the m_c h^2/6
/// added, so at most m_c h^2/3 away. Full cells contribute nothing (exact).
Eigen::Vector3d cut_cell_inertia_bound(const mesher::CutCellGrid& grid,
                                       const std::vector<double>& mass) {
  const double h = grid.spacing;
  Eigen::Vector3d bound = Eigen::Vector3d::Zero();
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t c = grid.cell_index(i, j, k);
        if (mass[c] == 0.0 || grid.open_volume_fraction[c] == 1.0) {
          continue;
        }
        const Eigen::Vector3d x = grid.cell_centre(i, j, k).cwiseAbs();
        const Eigen::Vector3d linear(x.y() + x.z(), x.x() + x.z(), x.x() + x.y());
        bound += mass[c] * (h * linear + h * h / 3.0 * Eigen::Vector3d::Ones());
      }
    }
  }
  return bound;
}

/// The same for the centre of mass: a cut cell's liquid centroid is within h/2 of its centre per
/// axis, so |m r_c - sum m_c x_c| <= (h/2) sum_cut m_c per axis.
double cut_cell_mass(const mesher::CutCellGrid& grid, const std::vector<double>& mass) {
  double total = 0.0;
  for (std::size_t c = 0; c < mass.size(); ++c) {
    if (mass[c] > 0.0 && grid.open_volume_fraction[c] < 1.0) {
      total += mass[c];
    }
  }
  return total;
}

void expect_solid(const mesher::CutCellGrid& grid, const std::vector<double>& c, double mass,
                  const Eigen::Vector3d& centre, const Eigen::Matrix3d& j_centre,
                  const char* what) {
  const std::vector<double> m = cell_masses(grid, kWater, 0.0, c);
  const FluidMassProperties p = fluid_mass_properties(grid, m);
  const double h = grid.spacing;
  // The mesher integrates each cut cell's open volume to 1e-12 of the cell volume (adaptive
  // Gauss-Kronrod, docs/mesher.md), so the mass to 1e-12 of that of the cut cells, and the flat
  // ends and the plane z = 0 lie on cell faces: 1e-11 of the solid's mass, with the round-off.
  const double mass_error = std::abs(p.mass - mass) / mass;
  EXPECT_LT(mass_error, 1e-11);
  const double cut_mass = cut_cell_mass(grid, m);
  const double centre_bound = 0.5 * h * cut_mass / p.mass;
  const double centre_error = (p.centre - centre).cwiseAbs().maxCoeff();
  // Compared per unit mass, so that the mass error above does not enter twice.
  const Eigen::Matrix3d j_lattice = p.inertia + p.mass * h * h / 6.0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d j_solid = about_origin(mass, j_centre, centre);
  const Eigen::Vector3d bound = cut_cell_inertia_bound(grid, m) / p.mass;
  const Eigen::Vector3d signed_error = (j_lattice / p.mass - j_solid / mass).diagonal();
  const Eigen::Vector3d diagonal_error = signed_error.cwiseAbs();
  const double off_diagonal =
      (j_lattice - Eigen::Matrix3d(j_lattice.diagonal().asDiagonal())).cwiseAbs().maxCoeff() /
      p.mass;
  std::printf("%s: |m - m_solid| / m %.2e (tolerance 1e-11); |r_c - r_solid| %.2e m (bound %.2e "
              "m); (J_ii + m h^2/6 - J_solid,ii) / m = %.2e %.2e %.2e m^2 (bounds %.2e %.2e %.2e); "
              "h^2/6 = %.2e m^2; J_solid,ii / m = %.3e %.3e %.3e m^2; without the h^2/6 term "
              "(J_ii - J_solid,ii) / J_solid,ii = %.2e %.2e %.2e\n",
              what, mass_error, centre_error, centre_bound, signed_error.x(), signed_error.y(),
              signed_error.z(), bound.x(), bound.y(), bound.z(), h * h / 6.0, j_solid(0, 0) / mass,
              j_solid(1, 1) / mass, j_solid(2, 2) / mass,
              (signed_error.x() - h * h / 6.0) * mass / j_solid(0, 0),
              (signed_error.y() - h * h / 6.0) * mass / j_solid(1, 1),
              (signed_error.z() - h * h / 6.0) * mass / j_solid(2, 2));
  EXPECT_LE(centre_error, centre_bound);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(diagonal_error[i], bound[i]) << "axis " << i;
  }
  // The products of inertia vanish by symmetry about the planes y = 0 and x = 0: round-off of the
  // lattice's mirror-image cells, relative to the diagonal.
  EXPECT_LT(off_diagonal, 1e-12 * j_lattice.diagonal().maxCoeff() / p.mass);
}

TEST(FluidMass, FullAndHalfCylinderAreTheSolidCylinderAndHalfCylinder) {
  // A flat-ended cylinder along x centred at O: R = 45 mm, L = 120 mm, 3 mm cells; the grid has a
  // node at the centre, so the ends (x = +-20 h) and the plane z = 0 lie on cell faces.
  const double radius = 0.045;
  const double length = 0.12;
  mesher::TankSpec spec;
  spec.inside_diameter = 2.0 * radius;
  spec.straight_length = length;
  spec.lower_head = mesher::flat_head();
  spec.upper_head = mesher::flat_head();
  spec.axis = mesher::TankAxis::x;
  const mesher::CutCellGrid grid = mesher::build_cut_cell_grid(mesher::Tank(spec), 0.003);

  const double r2 = radius * radius;
  const double l2 = length * length;
  const double full_mass = kWater * kPi * r2 * length;
  expect_solid(grid, std::vector<double>(grid.cell_count(), 1.0), full_mass,
               Eigen::Vector3d::Zero(),
               full_mass * Eigen::Vector3d(r2 / 2.0, r2 / 4.0 + l2 / 12.0, r2 / 4.0 + l2 / 12.0)
                               .asDiagonal()
                               .toDenseMatrix(),
               "full cylinder");

  // The liquid below the plane z = 0 through the axis: a half cylinder, centroid at z = -4R/(3 pi),
  // inertia about the axis m R^2/2 and about the transverse axes m (R^2/4 + L^2/12) (each half
  // disc has half the disc's second moments), shifted to the centroid along z.
  std::vector<double> below(grid.cell_count(), 0.0);
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        if (grid.cell_centre(i, j, k).z() < 0.0) {
          below[grid.cell_index(i, j, k)] = 1.0;
        }
      }
    }
  }
  const double half_mass = 0.5 * full_mass;
  const double zc = -4.0 * radius / (3.0 * kPi);
  const Eigen::Vector3d about_axis(r2 / 2.0, r2 / 4.0 + l2 / 12.0, r2 / 4.0 + l2 / 12.0);
  const Eigen::Vector3d shift(zc * zc, zc * zc, 0.0); // parallel axis along z: J_xx, J_yy
  expect_solid(grid, below, half_mass, Eigen::Vector3d(0.0, 0.0, zc),
               half_mass * Eigen::Vector3d(about_axis - shift).asDiagonal().toDenseMatrix(),
               "half cylinder (z < 0)");
}

TEST(FluidMass, RigidRotationIsThatOfThePointMassesOnACutCellGrid) {
  // A flat-ended cylinder tank 0.15 m off O, as the SPICEsat tank is, 6 mm cells, half full (the
  // liquid below z = 0), at rest in B turning at w.
  mesher::TankSpec spec;
  spec.inside_diameter = 0.09;
  spec.straight_length = 0.12;
  spec.lower_head = mesher::flat_head();
  spec.upper_head = mesher::flat_head();
  spec.axis = mesher::TankAxis::x;
  spec.centre = Eigen::Vector3d(0.0, 0.15, 0.0);
  const mesher::CutCellGrid grid = mesher::build_cut_cell_grid(mesher::Tank(spec), 0.006);
  std::vector<double> lower(grid.cell_count(), 0.0);
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        lower[grid.cell_index(i, j, k)] = grid.cell_centre(i, j, k).z() < 0.0 ? 1.0 : 0.0;
      }
    }
  }
  const FlowSolver solver(grid, Fluids{});
  const FluidState state = solver.make_state(lower);
  const std::vector<double> mass = solver.cell_masses(state);
  const FluidMassProperties p = fluid_mass_properties(grid, mass);
  const Eigen::Vector3d w(0.3, -0.2, 0.5); // rad/s
  const FluidMomenta momenta = solver.momenta(state, mass, w);
  // Round-off of the sums: the slosh loads of a fluid at rest (the total less the frozen fluid's,
  // which is this m, r_c, J_O) vanish. Summed over the face masses and the wall cells instead,
  // the rigid part falls 1.4e-2 short of J_O w and of m w x r_c here (measured; docs/equations.md).
  const double angular_error = (momenta.angular - p.inertia * w).norm() / (p.inertia * w).norm();
  const Eigen::Vector3d linear = w.cross(p.mass * p.centre);
  const double linear_error = (momenta.linear - linear).norm() / linear.norm();
  std::printf("fluid at rest turning at w on a cut-cell grid: |L_O - J_O w| / |J_O w| %.2e, "
              "|P - w x m r_c| / |P| %.2e (tolerance 1e-13)\n",
              angular_error, linear_error);
  EXPECT_LT(angular_error, 1e-13);
  EXPECT_LT(linear_error, 1e-13);
  EXPECT_EQ(momenta.kinetic_energy, 0.0);
  // The mass properties the momenta carry (the CFD plant's frozen fluid) are these, bit for bit:
  // the same sums over the same cells.
  EXPECT_EQ(momenta.mass_properties.mass, p.mass);
  EXPECT_EQ(momenta.mass_properties.centre, p.centre);
  EXPECT_EQ(momenta.mass_properties.inertia, p.inertia);
}

} // namespace
} // namespace sloshkit::vof
