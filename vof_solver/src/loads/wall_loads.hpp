#pragma once
// Loads of the fluid on the tank walls during one step (internal).
//
// Pressure: per cell c with a wall, F_c = p_c A_c + rho_c a(x_c) o W_c (component-wise), with
//   A_c = -h^2 sum_d (a_d,+ - a_d,-) e_d     the area vector int n dA of the wall part of the cell
//                                           (closure of its open faces; n out of the fluid),
//   W_c,d = a_v h^3 - (h^3/2)(a_d,- + a_d,+) the first moment int (x - x_c)_d n_d dA of that wall,
// i.e. int p n dA over the wall with p carried from the centre with the cell's hydrostatic
// gradient. Summed over the cells this makes the load at rest exactly the weight of the fluid, for
// any cut geometry, because the face density of the projection is the mean of the two cells (the
// open-face terms cancel pairwise); for box grids it is also exactly the pressure impulse the
// projection puts on the momentum unknowns. Moments: about O with the arm at the grid's
// wall_centroid (the centre of the closed face for walls on grid faces). wall_area * wall_normal is
// not used for the force: on a curved patch it exceeds |int n dA|. Viscous: -(sum over open faces
// of the viscous force on the fluid); interior stresses cancel pairwise, so this is the wall shear
// (-tau n A) of the staircase walls, moments about O likewise. Wall layer: momentum handed to the
// wall half cells by the consistent transport, divided by dt. Contact line: by the surface
// divergence theorem the resultant of sigma kappa n over an interface S is sigma times the line
// integral of S's conormal along its boundary (Brackbill, Kothe & Zemach 1992, sec. II), so the
// capillary force on the fluid sums to a pull that only the contact line, where S ends on the
// wall, can exert; the tank receives its opposite. In zero g at rest it cancels the capillary
// pressure on the walls (2 pi R sigma cos(theta) along the axis of a cylinder with one meniscus).

#include "mac_geometry.hpp"
#include "momentum_transport.hpp"
#include "step_diagnostics.hpp"

#include "sloshkit/vof_solver/flow_solver.hpp"
#include "sloshkit/vof_solver/frame_motion.hpp"

#include <array>
#include <vector>

namespace sloshkit::vof::detail {

/// An open cell with a wall part: its A_c and W_c (above), m^2 and m^3, and its centre, m.
struct WallCell {
  std::size_t cell = 0;
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d carried_volume = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};

/// The wall cells of a grid in (k, j, i) order; slab k holds cells [slab_begin[k],
/// slab_begin[k + 1]). Geometry only, so found once per grid (most cells have no wall part).
struct WallCells {
  std::vector<WallCell> cells;
  std::vector<std::size_t> slab_begin;
};

WallCells find_wall_cells(const mesher::CutCellGrid& grid);

/// Where component d of a wall cell's load (and of the momentum its wall carries, fluid_mass.hpp)
/// acts: the centroid of the cut wall in a cut cell; for walls on grid faces (box grids, no wall
/// area), the centre of the closed face normal to d, or the cell centre if none is closed.
inline Eigen::Vector3d wall_moment_arm(const mesher::CutCellGrid& grid, const WallCell& wall,
                                       int d) {
  if (grid.wall_area[wall.cell] > 0.0) {
    return grid.wall_centroid[wall.cell];
  }
  const double h = grid.spacing;
  Eigen::Vector3d arm = wall.centre;
  arm[d] += wall.area_vector[d] > 0.0 ? 0.5 * h : (wall.area_vector[d] < 0.0 ? -0.5 * h : 0.0);
  return arm;
}

WallLoads compute_wall_loads(const mesher::CutCellGrid& grid, const MacGeometry& mac,
                             const WallCells& walls, const std::vector<double>& pressure,
                             const std::vector<double>& cell_mass, const FrameMotion& frame,
                             const FaceArray& viscous_force, const WallExchange& wall_exchange,
                             double dt);

/// The open faces on which the projection's pressure weight M_f beta_f / h can differ from the
/// face area a_f h^2 of the wall integral: faces of cut cells (open fraction below 1) and partly
/// open faces; per direction, in index order. Geometry only, found once per grid.
using CutFaces = std::array<std::vector<OpenFace>, 3>;

CutFaces find_cut_faces(const mesher::CutCellGrid& grid, const MacGeometry& mac);

/// sum over the cut faces of (M_f beta_f / h - a_f h^2)(p_R - p_L) e_f, N: the part of the
/// pressure force on the fluid's momentum unknowns that the wall integral does not carry. On a
/// full face the projection's weight is exactly h^3 (M_f the mean of the two cell masses, 1/beta_f
/// the mean of their densities); on a cut face it is not, and the fluid then loses to the walls
/// what their pressure integral does not show (docs/vof_solver.md, "Wall loads"). Summed in face
/// order: the same bits with any thread count.
Eigen::Vector3d cut_face_pressure_excess(const mesher::CutCellGrid& grid, const CutFaces& faces,
                                         const FaceArray& face_mass, const FaceArray& beta,
                                         const std::vector<double>& pressure);

/// Adds the contact-line pull to `loads` (force, moment and their totals), given the resultant of
/// the capillary force on the fluid (step_diagnostics.hpp, face_resultant).
void add_contact_line_load(const ForceAndMoment& capillary_on_fluid, WallLoads& loads);

} // namespace sloshkit::vof::detail
