#pragma once
// Static contact angle on the walls of the cut-cell grid (box faces and embedded cut walls).
//
// With n the unit interface normal out of the liquid and n_w the unit wall normal out of the fluid,
// a contact angle theta measured through the liquid means at the contact line
//
//   n . n_w = -cos(theta)                                                            (1)
//
// (theta -> 0: a film, n = -n_w; theta = 90 deg: the interface meets the wall at a right angle).
// In an interfacial cell whose PLIC plane meets the wall (a "contact cell") the normal is rotated
// about the contact line to satisfy (1) (Afkhami & Bussmann 2008, Int. J. Numer. Meth. Fluids
// 57:453, sec. 3, there for walls on grid faces; on embedded boundaries as in Tavares, Josserand,
// Limare, Lopez-Herrera & Popinet 2024, "A coupled VOF/embedded boundary method to model two-phase
// flows on arbitrary solid surfaces", and Basilisk src/contact-embed.h):
//
//   n_theta = -cos(theta) n_w + sin(theta) t / |t|,   t = n - (n . n_w) n_w.                (2)
//
// The contact plane n_theta . xi = alpha(n_theta, c) extended through the wall gives the ghost
// volume fractions and ghost heights that the height-function curvature reads across the wall, so
// the curvature near the contact line is that of an interface meeting the wall at theta (the
// ghost heights of Afkhami & Bussmann 2008, eq. 9-10). See docs/contact_angle.md for the limits.

#include "sloshkit/mesher/cut_cell_grid.hpp"
#include "sloshkit/vof_solver/plic.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace sloshkit::vof {

/// Unit wall normal (out of the fluid) of open cell (i,j,k): the cut-wall normal if the cell is
/// cut, else the sum of the directions towards its closed face neighbours and the domain boundary;
/// nullopt if the cell touches no wall.
std::optional<Eigen::Vector3d> cell_wall_normal(const mesher::CutCellGrid& grid, int i, int j,
                                                int k);

/// Eq. (2): `normal` (out of the liquid, any norm) rotated about the contact line to make the angle
/// `contact_angle` (rad, in [0, pi]) with the wall of unit normal `wall_normal`; unit L1 norm.
/// A normal parallel to the wall normal (interface parallel to the wall) is returned unchanged.
Eigen::Vector3d impose_contact_angle(const Eigen::Vector3d& normal,
                                     const Eigen::Vector3d& wall_normal, double contact_angle);

/// The contact cells of c and their PLIC planes with the imposed angle.
struct ContactCells {
  std::vector<std::int32_t>
      plane_index;                    ///< per cell: index into `planes`, -1 if not a contact cell
  std::vector<InterfacePlane> planes; ///< cell-local planes with normal n_theta (unit L1 norm)
  std::vector<Eigen::Vector3d> wall_normals; ///< per plane: unit wall normal, out of the fluid
  std::vector<Eigen::Vector3d> wall_points;  ///< per plane: a wall point, cell-local coordinates

  /// The contact plane of cell n, or null.
  const InterfacePlane* plane(std::size_t n) const {
    const std::int32_t p = plane_index[n];
    return p < 0 ? nullptr : &planes[static_cast<std::size_t>(p)];
  }
};

/// Finds the contact cells: interfacial open cells touching a wall whose MYC plane crosses the wall
/// plane inside the cell's footprint. contact_angle in [0, pi] (rad), else std::invalid_argument.
ContactCells find_contact_cells(const mesher::CutCellGrid& grid, const std::vector<double>& c,
                                double contact_angle);

/// Ghost volume fraction of the cell at integer offset `offset` from a contact cell with plane
/// `plane`: the fraction of that cube below the extended contact plane.
double ghost_volume_fraction(const InterfacePlane& plane, const Eigen::Vector3i& offset);

/// Where the contact line lies from the centre column of a contact cell, per tangential
/// direction t1 = (d+1)%3, t2 = (d+2)%3 of a height direction d: moving from the interface point
/// of the column (height `centre_height`, cell units from the cell centre along d) along the
/// contact plane in +t, the signed distance (cells) to the wall plane; NaN where that path runs
/// parallel to the wall.
std::array<double, 2> contact_line_offsets(const ContactCells& contact, std::size_t cell, int d,
                                           double centre_height);

/// Ghost heights of a contact cell (Afkhami & Bussmann 2008, eq. 9-10, generalised to the 3x3
/// block): each missing edge entry o = +-1 along t of `heights` (index (o1 + 1) + 3 (o2 + 1),
/// positions along the height direction in cell units) comes from the quadratic through the
/// opposite height H(-o), the centre H(0) and the slope slope_t = -n_t / n_d of the contact normal
/// at the contact line x_cl = offset_t (second order; with the wall half a cell away, x_cl = 1/2,
/// this is Afkhami & Bussmann's ghost height); without the opposite height or a contact line on
/// that side, H(o) = H(0) + slope_t o. Corners are then moved along the contact plane from an edge
/// (or the centre): H(o) = H(q) + slope_1 (o1 - q1) + slope_2 (o2 - q2). Returns false (heights
/// unchanged) if the centre entry is missing.
bool extrapolate_ghost_heights(std::array<std::optional<double>, 9>& heights,
                               const std::array<double, 2>& slope,
                               const std::array<double, 2>& offset);

/// PLIC planes of all cells as reconstruct_interface(), with the contact planes in contact cells.
std::vector<InterfacePlane> reconstruct_interface(const mesher::CutCellGrid& grid,
                                                  const std::vector<double>& c,
                                                  double contact_angle);

} // namespace sloshkit::vof
