#pragma once
// Helpers of the VOF advection tests: discretely solenoidal face velocities from a vector
// potential, shape-error measures, and the liquid's centroid and mean velocity.
//
// Face velocity from A (u = curl A): by Stokes the volume flux through a face is the circulation of
// A around its four edges. Every edge integral (4-point Gauss-Legendre, deterministic) is shared by
// the faces around it with opposite orientations, so the discrete divergence of each cell vanishes
// to round-off whatever the quadrature error.

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace sloshkit::vof::test {

using VectorPotential = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

/// Integral of A_d along the grid edge from node p (m) to p + h e_d.
inline double edge_integral(const VectorPotential& potential, const Eigen::Vector3d& p, int d,
                            double h) {
  static const double nodes[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
  static const double weights[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                    0.3478548451374538};
  double sum = 0.0;
  for (int q = 0; q < 4; ++q) {
    Eigen::Vector3d x = p;
    x[d] += 0.5 * h * (1.0 + nodes[q]);
    sum += weights[q] * potential(x)[d];
  }
  return 0.5 * h * sum;
}

/// Normal face velocities u_d = (circulation of A around the face) / h^2 on every face.
inline std::array<std::vector<double>, 3>
face_velocity_from_potential(const mesher::CutCellGrid& grid, const VectorPotential& potential) {
  std::array<std::vector<double>, 3> u;
  const double h = grid.spacing;
  for (int d = 0; d < 3; ++d) {
    const int t1 = (d + 1) % 3, t2 = (d + 2) % 3; // e_t1 x e_t2 = e_d
    const Eigen::Vector3i n = grid.face_extent(d);
    std::vector<double>& ud = u[static_cast<std::size_t>(d)];
    ud.assign(grid.face_count(d), 0.0);
    for (int k = 0; k < n.z(); ++k) {
      for (int j = 0; j < n.y(); ++j) {
        for (int i = 0; i < n.x(); ++i) {
          const Eigen::Vector3d p0 = grid.origin + h * Eigen::Vector3d(i, j, k);
          const Eigen::Vector3d p_t1 = p0 + h * Eigen::Vector3d::Unit(t1);
          const Eigen::Vector3d p_t2 = p0 + h * Eigen::Vector3d::Unit(t2);
          const double circulation =
              edge_integral(potential, p0, t1, h) + edge_integral(potential, p_t1, t2, h) -
              edge_integral(potential, p_t2, t1, h) - edge_integral(potential, p0, t2, h);
          ud[grid.face_index(d, i, j, k)] = circulation / (h * h);
        }
      }
    }
  }
  return u;
}

inline std::array<std::vector<double>, 3> scaled(const std::array<std::vector<double>, 3>& u,
                                                 double factor) {
  std::array<std::vector<double>, 3> out = u;
  for (auto& component : out) {
    for (double& value : component) {
      value *= factor;
    }
  }
  return out;
}

/// L1 shape error sum |c - c_exact| a_v h^3, m^3.
inline double l1_error(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                       const std::vector<double>& c_exact) {
  double sum = 0.0;
  for (std::size_t n = 0; n < c.size(); ++n) {
    sum += std::abs(c[n] - c_exact[n]) * grid.open_volume_fraction[n];
  }
  return sum * grid.cell_volume();
}

/// Interface area of c: the sum of its PLIC polygon areas (the polygon is in cell-local units),
/// m^2.
inline double interface_area(const mesher::CutCellGrid& grid, const std::vector<double>& c) {
  const std::vector<InterfacePlane> planes = reconstruct_interface(grid, c);
  double area = 0.0;
  for (const InterfacePlane& plane : planes) {
    if (plane.normal.isZero()) {
      continue;
    }
    const std::vector<Eigen::Vector3d> polygon = plane_polygon(plane);
    for (std::size_t v = 1; v + 1 < polygon.size(); ++v) {
      area += 0.5 * (polygon[v] - polygon[0]).cross(polygon[v + 1] - polygon[0]).norm();
    }
  }
  return area * grid.spacing * grid.spacing;
}

using PointField = std::function<Eigen::Vector3d(const Eigen::Vector3d&)>;

/// The liquid average of `field`, sum over cells of (liquid volume) f / (liquid volume), m^3
/// weights. Uncut interfacial cells are split into 2^3 sub-boxes weighted by the liquid fraction
/// of their PLIC plane in each (exact liquid volume per cell, the field at the sub-box centres);
/// pure and cut cells take f at the cell centre. With f(x) = x it is the liquid's centroid, with
/// the velocity field the rate of that centroid (Reynolds transport: d/dt int x dV = int u dV).
inline Eigen::Vector3d liquid_average(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                      const PointField& field) {
  const std::vector<InterfacePlane> planes = reconstruct_interface(grid, c);
  const double h = grid.spacing;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double volume = 0.0;
  for (int k = 0; k < grid.cells.z(); ++k) {
    for (int j = 0; j < grid.cells.y(); ++j) {
      for (int i = 0; i < grid.cells.x(); ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        const double liquid = c[n] * grid.open_volume_fraction[n];
        if (!(liquid > 0.0)) {
          continue;
        }
        volume += liquid;
        if (planes[n].normal.isZero() || grid.open_volume_fraction[n] < 1.0) {
          sum += liquid * field(grid.cell_centre(i, j, k));
          continue;
        }
        const Eigen::Vector3d lower = grid.origin + h * Eigen::Vector3d(i, j, k);
        for (int s = 0; s < 8; ++s) {
          const Eigen::Vector3d sub(0.5 * (s & 1), 0.5 * ((s >> 1) & 1), 0.5 * ((s >> 2) & 1));
          const double fraction =
              box_liquid_fraction(planes[n], sub, Eigen::Vector3d::Constant(0.5));
          sum += 0.125 * fraction * field(lower + h * (sub + Eigen::Vector3d::Constant(0.25)));
        }
      }
    }
  }
  return sum / volume;
}

inline Eigen::Vector3d liquid_centroid(const mesher::CutCellGrid& grid,
                                       const std::vector<double>& c) {
  return liquid_average(grid, c, [](const Eigen::Vector3d& x) { return x; });
}

/// Observed order of convergence between errors at spacings h and h/2.
inline double observed_order(double coarse_error, double fine_error) {
  return std::log(coarse_error / fine_error) / std::log(2.0);
}

} // namespace sloshkit::vof::test
