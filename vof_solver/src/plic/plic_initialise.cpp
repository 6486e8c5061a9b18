// Volume fractions of a region given by a signed distance phi (liquid where phi < 0), by recursive
// sub-cell integration:
//   c = (1/h^3) integral over the cell of H(-phi) dV.
// A box of edge s whose centre is farther than sqrt(3)/2 s from the interface (|phi| >= that, phi
// a distance) is entirely on one side. Otherwise it is split into eight; at the last level the
// region is replaced by the half space of the tangent plane phi(x0) + grad phi . (x - x0) < 0,
// whose volume in the box is exact (plic_plane.cpp): the leaf error is O(s^4 / R) per leaf for a
// surface of curvature radius R, O(s^2 / (R h)) relative to the cell, and zero for planes.

#include "sloshkit/vof_solver/plic.hpp"

#include <cmath>
#include <stdexcept>

namespace sloshkit::vof {
namespace {

constexpr double half_diagonal_factor = 0.8660254037844387; // sqrt(3) / 2

double liquid_fraction_in_box(const std::function<double(const Eigen::Vector3d&)>& phi,
                              const Eigen::Vector3d& centre, double size, int levels) {
  const double distance = phi(centre);
  const double reach = half_diagonal_factor * size;
  if (distance >= reach) {
    return 0.0;
  }
  if (distance <= -reach) {
    return 1.0;
  }
  if (levels > 0) {
    double sum = 0.0;
    for (int child = 0; child < 8; ++child) {
      const Eigen::Vector3d offset((child & 1) ? 0.25 : -0.25, (child & 2) ? 0.25 : -0.25,
                                   (child & 4) ? 0.25 : -0.25);
      sum += liquid_fraction_in_box(phi, centre + size * offset, 0.5 * size, levels - 1);
    }
    return 0.125 * sum;
  }
  // Tangent plane: central differences of phi for its gradient.
  const double step = 1e-4 * size;
  Eigen::Vector3d gradient;
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3d e = step * Eigen::Vector3d::Unit(d);
    gradient[d] = (phi(centre + e) - phi(centre - e)) / (2.0 * step);
  }
  if (!(gradient.lpNorm<1>() > 0.0)) {
    return distance < 0.0 ? 1.0 : 0.0;
  }
  // In box coordinates eta in [0,1]^3, x = centre + size (eta - 1/2):
  // phi ~ distance + size grad . (eta - 1/2) <= 0  <=>  grad . eta <= grad . 1/2 - distance / size
  return plane_volume(gradient, 0.5 * gradient.sum() - distance / size);
}

} // namespace

std::vector<double>
volume_fraction_from_level_set(const mesher::CutCellGrid& grid,
                               const std::function<double(const Eigen::Vector3d&)>& signed_distance,
                               int subdivision_levels) {
  if (subdivision_levels < 0 || subdivision_levels > 12) {
    throw std::invalid_argument(
        "volume_fraction_from_level_set: subdivision_levels must be in [0, 12]");
  }
  if (!signed_distance) {
    throw std::invalid_argument("volume_fraction_from_level_set: signed_distance is empty");
  }
  std::vector<double> c(grid.cell_count(), 0.0);
  const int nx = grid.cells.x(), ny = grid.cells.y(), nz = grid.cells.z();
#pragma omp parallel for collapse(2) schedule(dynamic, 4)
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = grid.cell_index(i, j, k);
        if (grid.open_volume_fraction[n] > 0.0) {
          c[n] = liquid_fraction_in_box(signed_distance, grid.cell_centre(i, j, k), grid.spacing,
                                        subdivision_levels);
        }
      }
    }
  }
  return c;
}

} // namespace sloshkit::vof
